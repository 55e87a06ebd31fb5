/* Sweep tables, from the runs' results through the statistics library. */
#include "sweep/sweeptable.h"

#include "io/atomic.h"
#include "io/format.h"
#include "stats/describe.h"
#include "stats/fraction.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

int lr_sweep_write_summary(const lr_sweep *sw, const lr_sweep_result *res, const char *path, lr_error *err)
{
  lr_atomic a;
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  fputs("run_id\tpoint\treplicate\tseed", a.fp);
  for (int k = 0; k < sw->naxes; k++)
    fprintf(a.fp, "\t%s", sw->axis[k].key);
  fputs("\tstatus", a.fp);
  for (int k = 0; k < LR_ANALYSIS_NSUMMARY; k++)
    fprintf(a.fp, "\t%s", lr_analysis_summary_names[k]);
  fputs("\tdt_lambda\n", a.fp);
  int idx[LR_SWEEP_MAXKEYS];
  for (int r = 0; r < lr_sweep_nruns(sw); r++) {
    char id[32];
    lr_sweep_run_id(sw, r, id, sizeof id);
    lr_sweep_point_index(sw, r / sw->replicates, idx);
    fprintf(a.fp, "%s\t%d\t%d\t%lu", id, r / sw->replicates, r % sw->replicates, lr_sweep_seed(sw, r));
    for (int k = 0; k < sw->naxes; k++)
      fprintf(a.fp, "\t%s", sw->axis[k].values[idx[k]]);
    fprintf(a.fp, "\t%s\t%s", res[r].ok ? "ok" : res[r].error, res[r].mode);
    lr_fprint_fields(a.fp, res[r].summary + 1, LR_ANALYSIS_NSUMMARY - 1);
    lr_fprint_fields(a.fp, &res[r].dt_lambda, 1);
    fputc('\n', a.fp);
  }
  return lr_atomic_commit(&a, err);
}

static const char *const modes[] = {"ODR", "SDR", "oscillating", "unstable"};
enum { NMODES = 4 };
/* summary columns (lr_analysis_summary_names) described per point */
static const char *const quantities[] = {"v_mean",     "tau_min", "tau_r2",
                                         "elongation", "n_t1",    "rearrangement_share"};
enum { NQ = 6 };

/* mean, sd and n of the finite values of column q over the point's runs of mode (NULL: all). */
static void describe(const lr_sweep_result *res, int n, int q, const char *mode, double *x, FILE *fp)
{
  size_t m = 0;
  for (int r = 0; r < n; r++)
    if (res[r].ok && (!mode || !strcmp(res[r].mode, mode)) && isfinite(res[r].summary[q]))
      x[m++] = res[r].summary[q];
  lr_fprint_fields(fp, (double[3]){m ? lr_describe_mean(x, m) : NAN, lr_describe_sd(x, m), (double)m}, 3);
}

int lr_sweep_write_points(const lr_sweep *sw, const lr_sweep_result *res, const char *path, lr_error *err)
{
  double *x = malloc((size_t)sw->replicates * sizeof *x);
  lr_atomic a;
  if (!x)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  if (lr_atomic_open(&a, path, err)) {
    free(x);
    return LR_EIO;
  }
  fputs("point", a.fp);
  for (int k = 0; k < sw->naxes; k++)
    fprintf(a.fp, "\t%s", sw->axis[k].key);
  fputs("\tn_runs\tn_failed\tn_ok\tn_past_limit", a.fp);
  for (int m = 0; m < NMODES; m++)
    fprintf(a.fp, "\tn_%s\tfrac_%s\tfrac_%s_sd\tfrac_%s_low\tfrac_%s_high", modes[m], modes[m], modes[m],
            modes[m], modes[m]);
  for (int q = 0; q < NQ; q++) {
    fprintf(a.fp, "\t%s_mean\t%s_sd\t%s_n", quantities[q], quantities[q], quantities[q]);
    for (int m = 0; m < 2; m++)
      fprintf(a.fp, "\t%s_%s_mean\t%s_%s_sd\t%s_%s_n", quantities[q], modes[m], quantities[q], modes[m],
              quantities[q], modes[m]);
  }
  fputc('\n', a.fp);
  int idx[LR_SWEEP_MAXKEYS], n = sw->replicates;
  for (int pt = 0; pt < sw->npoints; pt++) {
    const lr_sweep_result *pr = res + (size_t)pt * n;
    lr_sweep_point_index(sw, pt, idx);
    int ok = 0, past = 0;
    for (int r = 0; r < n; r++)
      ok += pr[r].ok, past += lr_sweep_past_limit(&pr[r]);
    fprintf(a.fp, "%d", pt);
    for (int k = 0; k < sw->naxes; k++)
      fprintf(a.fp, "\t%s", sw->axis[k].values[idx[k]]);
    fprintf(a.fp, "\t%d\t%d\t%d\t%d", n, n - ok, ok, past);
    for (int m = 0; m < NMODES; m++) {
      unsigned long k = 0;
      for (int r = 0; r < n; r++)
        k += pr[r].ok && !strcmp(pr[r].mode, modes[m]);
      lr_fraction_result f = {0};
      double v[4] = {NAN, NAN, NAN, NAN};
      if (ok > 0 && lr_fraction(k, (unsigned long)ok, 0.95, 0.5, &f, NULL) == LR_OK)
        v[0] = f.fraction, v[1] = f.sd, v[2] = f.wilson_low, v[3] = f.wilson_high;
      fprintf(a.fp, "\t%lu", k);
      lr_fprint_fields(a.fp, v, 4);
    }
    for (int q = 0; q < NQ; q++) {
      int c = lr_analysis_summary_column(quantities[q]);
      describe(pr, n, c, NULL, x, a.fp);
      for (int m = 0; m < 2; m++)
        describe(pr, n, c, modes[m], x, a.fp);
    }
    fputc('\n', a.fp);
  }
  free(x);
  return lr_atomic_commit(&a, err);
}

/* A shell word in single quotes. */
static void quoted(FILE *fp, const char *s)
{
  fputc('\'', fp);
  for (; *s; s++)
    if (*s == '\'')
      fputs("'\\''", fp);
    else
      fputc(*s, fp);
  fputc('\'', fp);
}

int lr_sweep_write_commands(const lr_sweep *sw, const char *dir, const char *path, lr_error *err)
{
  lr_atomic a;
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  fprintf(a.fp, "#!/bin/sh\n# Each run of the sweep %s alone: rheo-sim gives the bits of %s/runs/ID.h5\n"
                "# (here written to ID.h5 in the working directory), rheo-kin its /analysis.\n", sw->path, dir);
  int idx[LR_SWEEP_MAXKEYS];
  char kin[256];
  lr_analysis_option_args(&sw->kin, kin, sizeof kin);
  char *base = sw->base[0] ? realpath(sw->base, NULL) : NULL; /* the commands run anywhere */
  for (int r = 0; r < lr_sweep_nruns(sw); r++) {
    char id[32];
    lr_sweep_run_id(sw, r, id, sizeof id);
    lr_sweep_point_index(sw, r / sw->replicates, idx);
    fputs("rheo-sim ", a.fp);
    if (sw->base[0]) {
      quoted(a.fp, base ? base : sw->base);
      fputc(' ', a.fp);
    }
    for (int k = 0; k < sw->nfixed; k++)
      fprintf(a.fp, "--set %s=%s ", sw->fixed_key[k], sw->fixed_value[k]);
    for (int k = 0; k < sw->naxes; k++)
      fprintf(a.fp, "--set %s=%s ", sw->axis[k].key, sw->axis[k].values[idx[k]]);
    fprintf(a.fp, "--seed %lu --quiet -o %s.h5 && rheo-kin %s.h5 --write-h5%s >/dev/null\n", lr_sweep_seed(sw, r), id,
            id, kin);
  }
  free(base);
  return lr_atomic_commit(&a, err);
}
