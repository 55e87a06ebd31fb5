/* The calibration's steps over the fitting, sweep and statistics libraries. */
#include "calib/calibrate.h"

#include "io/atomic.h"
#include "io/format.h"
#include "runio/paramfile.h"
#include "kin/analysis.h"
#include "stats/describe.h"
#include "stats/fraction.h"
#include "stats/ttest.h"
#include "sweep/sweeplocal.h"

#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>

enum { MISSING_Z2 = 100 }; /* a target the ensemble lacks (no SDR run, ...) counts as z = 10 */

/* Past a limit the distance grows by this times value / max, more than any z^2 sum of a
   feasible candidate the search meets, so a feasible one always ranks first. */
static const double LIMIT_PENALTY = 1e4;

int lr_calibrate_prepare(const char *path, const char *dir, int jobs, const char *version, int quiet,
                         lr_calibrator *k, lr_error *err)
{
  memset(k, 0, sizeof *k);
  int st = lr_calibration_read(path, &k->cal, err);
  if (st)
    return st;
  snprintf(k->dir, sizeof k->dir, "%s", dir);
  k->jobs = jobs, k->version = version, k->quiet = quiet, k->best_distance = INFINITY;
  lr_params_default(&k->base);
  if (k->cal.base[0] && (st = lr_paramfile_read(k->cal.base, &k->base, err)))
    return st;
  k->base.t_end_h = k->cal.t_end_h;
  if (!k->cal.single_ring[0])
    return lr_params_check(&k->base, err);
  lr_ring_columns c = {NULL, "r_in_um", "r_out_um", "v_um_per_h", NULL, NULL};
  lr_ringfit_options fo = {0.80, LR_CI_PROFILE, 2000, 1};
  if ((st = lr_ring_points_read(k->cal.single_ring, &c, &k->rings, err)))
    return st;
  if ((st = lr_ringfit_v1(k->rings.r, k->rings.v, NULL, k->rings.n, &fo, &k->fit, err))) {
    char msg[LR_ERRLEN];
    snprintf(msg, sizeof msg, "%s", err->msg);
    return lr_error_set(err, st, "%s: the V1 fit failed: %s", k->cal.single_ring, msg);
  }
  k->fitted = 1;
  k->base.v_a_um_per_h = k->fit.p[0].estimate, k->base.mu_a_per_h = k->fit.p[1].estimate;
  return lr_params_check(&k->base, err);
}

void lr_calibrate_free(lr_calibrator *k)
{
  lr_ring_points_free(&k->rings);
  if (k->history)
    fclose(k->history);
  k->history = NULL;
}

/* The candidate's sweep file: the base set with every key that differs from the defaults, step
   1's activity, t_end_h and the candidate's values, all under [set]. */
static int write_sweep(const lr_calibrator *k, const double *x, unsigned long seed, const char *path, lr_error *err)
{
  lr_atomic a;
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  fprintf(a.fp, "# rheo-calibrate: a candidate of %s\n[sweep]\n", k->cal.path);
  if (k->cal.base[0]) {
    char *abs = realpath(k->cal.base, NULL);
    fprintf(a.fp, "base = %s\n", abs ? abs : k->cal.base);
    free(abs);
  }
  fprintf(a.fp, "replicates = %d\nseed = %lu\n[set]\nt_end_h = %.17g\n", k->cal.replicates, seed, k->cal.t_end_h);
  if (k->fitted)
    fprintf(a.fp, "v_a_um_per_h = %.17g\nmu_a_per_h = %.17g\n", k->base.v_a_um_per_h, k->base.mu_a_per_h);
  for (int j = 0; j < k->cal.nparams; j++)
    fprintf(a.fp, "%s = %.17g\n", k->cal.param[j].key, x[j]);
  return lr_atomic_commit(&a, err);
}

static int stable(const char *mode)
{
  return strcmp(mode, "oscillating") && strcmp(mode, "unstable") && strcmp(mode, "-");
}

/* The ensemble's statistic of target t, against it. */
static void score(const lr_target *t, const lr_sweep_result *res, int n, lr_target_result *out)
{
  int col = lr_analysis_summary_column(t->column);
  double *x = malloc(((size_t)n + 1) * sizeof *x);
  size_t m = 0, odr = 0;
  for (int r = 0; r < n && x; r++) {
    if (!res[r].ok || !stable(res[r].mode))
      continue;
    if (t->kind == LR_TARGET_SHARE) {
      if (!strcmp(res[r].mode, "ODR") || !strcmp(res[r].mode, "SDR"))
        m++, odr += !strcmp(res[r].mode, "ODR");
    } else if ((!t->mode[0] || !strcmp(res[r].mode, t->mode)) && col >= 0 &&
               isfinite(res[r].summary[col]))
      x[m++] = res[r].summary[col];
  }
  out->z = out->p = NAN;
  if (t->kind == LR_TARGET_SHARE) {
    double f = m ? (double)odr / m : NAN;
    out->mean = f, out->sd = m ? sqrt(f * (1 - f) / m) : NAN, out->n = (double)m;
    double se = sqrt(t->mean * (1 - t->mean) / t->n + (m ? f * (1 - f) / m : 0));
    lr_fraction_comparison fc;
    unsigned long kt = (unsigned long)floor(t->mean * t->n + 0.5);
    if (m) {
      out->z = (f - t->mean) / (se > 0 ? se : 1 / (2.0 * (t->n + m)));
      if (!lr_fraction_compare(odr, m, kt, (unsigned long)t->n, 0.95, &fc, NULL))
        out->p = fc.p_fisher;
    }
  } else {
    out->mean = m ? lr_describe_mean(x, m) : NAN, out->sd = lr_describe_sd(x, m), out->n = (double)m;
    if (m >= 2) {
      double se = sqrt(t->sd * t->sd / t->n + out->sd * out->sd / m);
      out->z = (out->mean - t->mean) / (se > 0 ? se : 1e-12);
      lr_summary a = {out->mean, out->sd, (double)m}, b = {t->mean, t->sd, t->n};
      lr_ttest_result tt;
      if (t->n >= 2 && !lr_ttest_summary(&a, &b, LR_TTEST_WELCH, 0.95, &tt, NULL))
        out->p = tt.p;
    }
  }
  free(x);
}

/* Limit l's value: the share of the n runs that failed, the share of the finished runs whose
   column is past max (runs_share), or the median over them (NaN when none has it). */
static double limit_value(const lr_calib_limit *l, const lr_sweep_result *res, int n)
{
  if (l->share) {
    int failed = 0;
    for (int r = 0; r < n; r++)
      failed += !res[r].ok;
    return n ? (double)failed / n : NAN;
  }
  int col = lr_analysis_summary_column(l->column); /* -1: dt_lambda */
  double *x = malloc(((size_t)n + 1) * sizeof *x), med = NAN;
  size_t m = 0;
  for (int r = 0; r < n && x; r++) {
    double v = !res[r].ok ? NAN : col >= 0 ? res[r].summary[col] : res[r].dt_lambda;
    if (isfinite(v))
      x[m++] = v;
  }
  if (m && l->runs_share > 0) {
    size_t past = 0;
    for (size_t i = 0; i < m; i++)
      past += x[i] > l->max;
    med = (double)past / (double)m;
  } else if (m)
    med = lr_describe_median_inplace(x, m);
  free(x);
  return med;
}

const char *lr_calib_limit_label(const lr_calib_limit *l)
{
  return l->share ? "share" : l->runs_share > 0 ? "past" : "median";
}

double lr_calib_limit_bound(const lr_calib_limit *l) { return l->runs_share > 0 ? l->runs_share : l->max; }

void lr_calib_limit_describe(const lr_calib_limit *l, char *buf, size_t len)
{
  if (l->runs_share > 0)
    snprintf(buf, len, "%s <= %g in all but %g of the runs", l->column, l->max, l->runs_share);
  else
    snprintf(buf, len, "%s <= %g", l->column, l->max);
}

int lr_calibrate_evaluate(lr_calibrator *k, const double *x, unsigned long seed, double *distance,
                          lr_target_result *res, double *limit_values, lr_error *err)
{
  char path[4300], out[4300];
  int e = k->nevals++;
  snprintf(path, sizeof path, "%s/evals/e%03d.ini", k->dir, e);
  snprintf(out, sizeof out, "%s/evals/e%03d", k->dir, e);
  lr_sweep *sw = malloc(sizeof *sw);
  if (!sw)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  int st = lr_mkdir_p(out, err) || write_sweep(k, x, seed, path, err) ? LR_EIO : lr_sweep_read(path, sw, err);
  sw->reanalyse = 1; /* a finished run analysed otherwise (an older rheo-kin) is analysed again */
  int n = st ? 0 : lr_sweep_nruns(sw), failed;
  lr_sweep_result *r = st ? NULL : calloc((size_t)n, sizeof *r);
  if (!st && !r)
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  if (!st && !(st = lr_sweep_execute(sw, out, k->jobs, k->version, NULL, NULL, r, &failed, err))) {
    *distance = 0;
    for (int t = 0; t < k->cal.ntargets; t++) {
      score(&k->cal.target[t], r, n, &res[t]);
      *distance += isfinite(res[t].z) ? res[t].z * res[t].z : MISSING_Z2;
    }
    for (int l = 0; l < k->cal.nlimits; l++) {
      limit_values[l] = limit_value(&k->cal.limit[l], r, n);
      double bound = lr_calib_limit_bound(&k->cal.limit[l]); /* > 0 (calibfile) */
      if (limit_values[l] > bound)
        *distance += LIMIT_PENALTY * limit_values[l] / bound;
    }
  }
  free(r), free(sw);
  return st;
}

/* NLopt's objective over the parameters scaled to [0, 1]. */
static double objective(unsigned n, const double *u, double *grad, void *data)
{
  lr_calibrator *k = data;
  double x[LR_CALIB_MAXPARAMS], d = INFINITY, med[LR_CALIB_MAXLIMITS];
  lr_target_result res[LR_CALIB_MAXTARGETS];
  (void)grad;
  for (unsigned j = 0; j < n; j++)
    x[j] = k->cal.param[j].low + u[j] * (k->cal.param[j].high - k->cal.param[j].low);
  if (k->error.msg[0] || lr_calibrate_evaluate(k, x, k->cal.seed, &d, res, med, &k->error)) {
    if (!k->error.msg[0])
      snprintf(k->error.msg, sizeof k->error.msg, "an evaluation failed");
    nlopt_force_stop(k->search);
    return HUGE_VAL;
  }
  if (d < k->best_distance) {
    k->best_distance = d;
    memcpy(k->best, x, n * sizeof *x);
    memcpy(k->best_result, res, (size_t)k->cal.ntargets * sizeof *res);
    memcpy(k->best_limit_value, med, (size_t)k->cal.nlimits * sizeof *med);
  }
  const lr_calib_limit *past = NULL;
  for (int l = 0; l < k->cal.nlimits && !past; l++)
    past = med[l] > lr_calib_limit_bound(&k->cal.limit[l]) ? &k->cal.limit[l] : NULL;
  if (k->history) {
    fprintf(k->history, "%d", k->nevals - 1);
    lr_fprint_fields(k->history, x, (int)n);
    lr_fprint_fields(k->history, &d, 1);
    for (int t = 0; t < k->cal.ntargets; t++)
      lr_fprint_fields(k->history, &res[t].mean, 1);
    lr_fprint_fields(k->history, med, k->cal.nlimits);
    fputc('\n', k->history);
    fflush(k->history);
  }
  if (!k->quiet)
    fprintf(stderr, "rheo-calibrate: evaluation %d of at most %d: distance %.4g (best %.4g)%s%s%s\n", k->nevals,
            k->cal.evaluations, d, k->best_distance, past ? ", past the limit on " : "", past ? past->column : "",
            past ? (past->share || past->runs_share > 0 ? " (share of its runs)" : " (median over its runs)") : "");
  return d;
}

int lr_calibrate_search(lr_calibrator *k, lr_error *err)
{
  int n = k->cal.nparams;
  char path[4300];
  snprintf(path, sizeof path, "%s/history.tsv", k->dir);
  if (lr_mkdir_p(k->dir, err))
    return LR_EIO;
  if (!(k->history = fopen(path, "w")))
    return lr_error_set(err, LR_EIO, "%s: cannot write", path);
  fputs("evaluation", k->history);
  for (int j = 0; j < n; j++)
    fprintf(k->history, "\t%s", k->cal.param[j].key);
  fputs("\tdistance", k->history);
  for (int t = 0; t < k->cal.ntargets; t++)
    fprintf(k->history, "\tsim_%s", k->cal.target[t].name);
  for (int l = 0; l < k->cal.nlimits; l++)
    fprintf(k->history, "\t%s_%s", lr_calib_limit_label(&k->cal.limit[l]), k->cal.limit[l].column);
  fputc('\n', k->history);
  double u[LR_CALIB_MAXPARAMS], lo[LR_CALIB_MAXPARAMS], hi[LR_CALIB_MAXPARAMS], step[LR_CALIB_MAXPARAMS], f;
  for (int j = 0; j < n; j++) {
    const lr_calib_param *q = &k->cal.param[j];
    u[j] = (q->start - q->low) / (q->high - q->low), lo[j] = 0, hi[j] = 1, step[j] = 0.25;
  }
  nlopt_opt opt = nlopt_create(NLOPT_LN_COBYLA, (unsigned)n);
  if (!opt)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  nlopt_set_lower_bounds(opt, lo);
  nlopt_set_upper_bounds(opt, hi);
  nlopt_set_min_objective(opt, objective, k);
  nlopt_set_maxeval(opt, k->cal.evaluations);
  nlopt_set_xtol_abs1(opt, 0.01); /* 1% of each range */
  nlopt_set_initial_step(opt, step);
  k->search = opt;
  nlopt_result r = nlopt_optimize(opt, u, &f);
  k->search = NULL;
  nlopt_destroy(opt);
  k->nsearch = k->nevals;
  fclose(k->history);
  k->history = NULL;
  if (k->error.msg[0])
    return lr_error_set(err, LR_EIO, "%s", k->error.msg);
  if (r < 0 && !isfinite(k->best_distance))
    return lr_error_set(err, LR_EINVAL, "the search failed: %s", nlopt_result_to_string(r));
  return LR_OK;
}

static const char *verdict(double p) { return isnan(p) ? "no test" : p < 0.05 ? "differs (p < 0.05)" : "consistent"; }

int lr_calibrate_report(lr_calibrator *k, lr_error *err)
{
  char path[4300];
  lr_atomic a;
  lr_params best = k->base;
  for (int j = 0; j < k->cal.nparams; j++) {
    char v[64];
    snprintf(v, sizeof v, "%.15g", k->best[j]);
    if (lr_paramfile_set_key(k->cal.param[j].key, v, &best, err))
      return LR_EINVAL;
  }
  snprintf(path, sizeof path, "%s/best.ini", k->dir);
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  fprintf(a.fp, "# rheo-calibrate %s: the best of %d evaluations (distance %.4g over %d targets)\n", k->cal.path,
          k->nsearch, k->best_distance, k->cal.ntargets);
  for (int l = 0; l < k->cal.nlimits; l++) {
    const lr_calib_limit *lim = &k->cal.limit[l];
    double v = k->best_limit_value[l];
    char what[128];
    lr_calib_limit_describe(lim, what, sizeof what);
    fprintf(a.fp, "# limit %s: %s %.6g over its runs (%s)\n", what, lr_calib_limit_label(lim), v,
            v > lr_calib_limit_bound(lim) ? "past it: no candidate kept every limit" : "kept");
  }
  lr_paramfile_write(a.fp, &best);
  if (lr_atomic_commit(&a, err))
    return LR_EIO;
  snprintf(path, sizeof path, "%s/targets.tsv", k->dir);
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  fputs("target\ttarget_mean\ttarget_sd\ttarget_n\tsim_mean\tsim_sd\tsim_n\tz\ttest\tp\tverdict\n", a.fp);
  for (int t = 0; t < k->cal.ntargets; t++) {
    const lr_target *g = &k->cal.target[t];
    const lr_target_result *r = &k->best_result[t];
    fputs(g->name, a.fp);
    lr_fprint_fields(a.fp, (double[7]){g->mean, g->sd, g->n, r->mean, r->sd, r->n, r->z}, 7);
    fprintf(a.fp, "\t%s\t", g->kind == LR_TARGET_SHARE ? "fisher" : "welch");
    lr_fprint_num(a.fp, r->p);
    fprintf(a.fp, "\t%s\n", verdict(r->p));
  }
  if (lr_atomic_commit(&a, err))
    return LR_EIO;
  /* the neighbours: best +- 10% of each range, within the bounds */
  snprintf(path, sizeof path, "%s/neighbours.tsv", k->dir);
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  fputs("parameter\tvalue\tdistance\tdelta_distance\n", a.fp);
  int st = LR_OK;
  double base_d = k->best_distance;
  for (int j = 0; j < k->cal.nparams && !st; j++)
    for (int s = -1; s <= 1 && !st; s += 2) {
      const lr_calib_param *q = &k->cal.param[j];
      double x[LR_CALIB_MAXPARAMS], d, med[LR_CALIB_MAXLIMITS];
      lr_target_result res[LR_CALIB_MAXTARGETS];
      memcpy(x, k->best, sizeof x);
      x[j] = fmin(q->high, fmax(q->low, x[j] + s * 0.1 * (q->high - q->low)));
      if (x[j] == k->best[j])
        continue;
      if ((st = lr_calibrate_evaluate(k, x, k->cal.seed, &d, res, med, err)))
        break;
      fprintf(a.fp, "%s", q->key);
      lr_fprint_fields(a.fp, (double[3]){x[j], d, d - base_d}, 3);
      fputc('\n', a.fp);
    }
  /* the best again on the next block of seeds: how far the distance moves by chance alone */
  if (!st) {
    unsigned long next = k->cal.seed + (unsigned long)k->cal.replicates;
    double d, med[LR_CALIB_MAXLIMITS];
    lr_target_result res[LR_CALIB_MAXTARGETS];
    if (!(st = lr_calibrate_evaluate(k, k->best, next, &d, res, med, err))) {
      fputs("seed", a.fp);
      lr_fprint_fields(a.fp, (double[3]){(double)next, d, d - base_d}, 3);
      fputc('\n', a.fp);
    }
  }
  if (st) {
    lr_atomic_abort(&a);
    return st;
  }
  return lr_atomic_commit(&a, err);
}
