/* The mutant pipeline's steps, over the fitting, sweep and statistics libraries. */
#include "pipeline/pipeline.h"

#include "io/atomic.h"
#include "runio/paramfile.h"
#include "io/table.h"
#include "kin/analysis.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* The measured table: every column present, numbers or NA. */
static int read_measured(const char *path, lr_measured_rings *mr, lr_error *err)
{
  static const char *const cols[] = {"mode", "v_um_per_h", "tau_min", "elongation"};
  lr_table *t;
  size_t col[4];
  int st = lr_table_read(path, &t, err);
  if (st)
    return st;
  for (int k = 0; k < 4; k++)
    if (lr_table_column(t, cols[k], &col[k], err)) {
      lr_table_free(t);
      return LR_EINVAL;
    }
  size_t n = lr_table_nrows(t);
  mr->n = n;
  mr->mode = calloc(n + 1, sizeof *mr->mode);
  mr->v = malloc((n + 1) * sizeof *mr->v);
  mr->tau = malloc((n + 1) * sizeof *mr->tau);
  mr->elongation = malloc((n + 1) * sizeof *mr->elongation);
  if (!mr->mode || !mr->v || !mr->tau || !mr->elongation)
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  double *out[] = {NULL, mr->v, mr->tau, mr->elongation};
  for (size_t i = 0; i < n && !st; i++) {
    const char *m = lr_table_cell(t, i, col[0]);
    if (strcmp(m, "ODR") && strcmp(m, "SDR") && strcmp(m, "oscillating") && strcmp(m, "unstable"))
      st = lr_error_set(err, LR_EINVAL, "%s:%zu: column 'mode': '%s' is not ODR, SDR, oscillating or unstable",
                        path, lr_table_line(t, i), m);
    snprintf(mr->mode[i], sizeof mr->mode[i], "%s", m);
    for (int k = 1; k < 4 && !st; k++) {
      const char *s = lr_table_cell(t, i, col[k]);
      if (!strcmp(s, "NA") || !strcmp(s, "NaN") || !strcmp(s, "nan"))
        out[k][i] = NAN;
      else
        st = lr_table_number(t, i, col[k], &out[k][i], err);
    }
  }
  lr_table_free(t);
  return st;
}

int lr_pipeline_prepare(const char *mutant_path, lr_pipeline *pl, lr_error *err)
{
  memset(pl, 0, sizeof *pl);
  int st = lr_mutant_read(mutant_path, &pl->m, err);
  if (st)
    return st;
  lr_params_default(&pl->base);
  if (pl->m.base[0] && (st = lr_paramfile_read(pl->m.base, &pl->base, err)))
    return st;
  lr_ring_columns c = {NULL, "r_in_um", "r_out_um", "v_um_per_h", NULL, NULL};
  if ((st = lr_ring_points_read(pl->m.single_ring, &c, &pl->rings, err)))
    return st;
  if (pl->m.double_ring[0] && (st = read_measured(pl->m.double_ring, &pl->measured, err)))
    return st;
  pl->fit_options = (lr_ringfit_options){0.80, LR_CI_PROFILE, 2000, 1};
  if ((st = lr_ringfit_v1(pl->rings.r, pl->rings.v, NULL, pl->rings.n, &pl->fit_options, &pl->fit, err))) {
    char msg[LR_ERRLEN];
    snprintf(msg, sizeof msg, "%s", err->msg);
    return lr_error_set(err, st, "%s: the V1 fit failed: %s", pl->m.single_ring, msg);
  }
  pl->mutant = pl->base;
  pl->mutant.v_a_um_per_h = pl->fit.p[0].estimate;
  pl->mutant.mu_a_per_h = pl->fit.p[1].estimate;
  pl->mutant.t_end_h = pl->m.t_end_h;
  pl->base.t_end_h = pl->m.t_end_h;
  if ((st = lr_params_check(&pl->mutant, err))) {
    char msg[LR_ERRLEN];
    snprintf(msg, sizeof msg, "%s", err->msg);
    return lr_error_set(err, st, "%s: the mutant's parameters: %s", mutant_path, msg);
  }
  return LR_OK;
}

void lr_pipeline_free(lr_pipeline *pl)
{
  lr_ring_points_free(&pl->rings);
  free(pl->measured.mode), free(pl->measured.v), free(pl->measured.tau), free(pl->measured.elongation);
  memset(&pl->measured, 0, sizeof pl->measured);
}

/* DIR/name, written whole by write(fp, pl). */
static int write_file(const char *dir, const char *name, const lr_pipeline *pl,
                      void (*write)(FILE *, const lr_pipeline *), lr_error *err)
{
  char path[4200];
  lr_atomic a;
  snprintf(path, sizeof path, "%s/%s", dir, name);
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  write(a.fp, pl);
  return lr_atomic_commit(&a, err);
}

static void write_fit(FILE *fp, const lr_pipeline *pl) { lr_ringfit_print(fp, &pl->fit, &pl->fit_options); }

static void write_mutant_set(FILE *fp, const lr_pipeline *pl)
{
  fprintf(fp, "# %s: the parameter set %s with v_a and mu_a from the V1 fit of %s (rheo-pipeline)\n",
          pl->m.name, pl->m.base[0] ? pl->m.base : "of the built-in defaults", pl->m.single_ring);
  lr_paramfile_write(fp, &pl->mutant);
}

static void write_sweep(FILE *fp, const lr_pipeline *pl, int mutant)
{
  fprintf(fp, "# rheo-pipeline: %s's double rings: %s\n[sweep]\n", pl->m.name,
          mutant ? "the simulated set mutant.ini" : "its base set, with the same seeds");
  if (mutant)
    fputs("base = mutant.ini\n", fp);
  else if (pl->m.base[0]) {
    char *abs = realpath(pl->m.base, NULL);
    fprintf(fp, "base = %s\n", abs ? abs : pl->m.base);
    free(abs);
  }
  fprintf(fp, "replicates = %d\nseed = %lu\n[set]\nt_end_h = %.17g\n", pl->m.replicates, pl->m.seed,
          pl->m.t_end_h);
}

static void write_sweep_mutant(FILE *fp, const lr_pipeline *pl) { write_sweep(fp, pl, 1); }
static void write_sweep_base(FILE *fp, const lr_pipeline *pl) { write_sweep(fp, pl, 0); }

int lr_pipeline_write_inputs(const lr_pipeline *pl, const char *dir, lr_error *err)
{
  char band[4200];
  snprintf(band, sizeof band, "%s/fit-band.tsv", dir);
  if (write_file(dir, "fit.tsv", pl, write_fit, err) ||
      lr_ringfit_write_band(band, &pl->fit, &pl->rings, 0, NAN, NAN, 101, pl->fit_options.level, err) ||
      write_file(dir, "mutant.ini", pl, write_mutant_set, err) ||
      write_file(dir, "sweep-mutant.ini", pl, write_sweep_mutant, err) ||
      write_file(dir, "sweep-base.ini", pl, write_sweep_base, err))
    return LR_EIO;
  return LR_OK;
}

static int stable(const char *mode) { return !strcmp(mode, "ODR") || !strcmp(mode, "SDR"); }

/* Quantity q of the stable runs of res into x; the count. */
static size_t stable_values(const lr_sweep_result *res, int n, int q, double *x)
{
  size_t m = 0;
  for (int r = 0; r < n; r++)
    if (res[r].ok && stable(res[r].mode))
      x[m++] = res[r].summary[q];
  return m;
}

/* ODR runs and stable runs. */
static void odr_share(const lr_sweep_result *res, int n, size_t *k, size_t *m)
{
  *k = *m = 0;
  for (int r = 0; r < n; r++)
    if (res[r].ok && stable(res[r].mode))
      ++*m, *k += !strcmp(res[r].mode, "ODR");
}

int lr_pipeline_compare(const lr_pipeline *pl, const lr_sweep_result *mutant, int nmutant,
                        const lr_sweep_result *base, int nbase, lr_comparison *rows, lr_error *err)
{
  static const char *const sim_q[] = {"v_mean", "tau_min", "tau_r2", "elongation"};
  static const char *const label[] = {"velocity_um_per_h", "tau_min", "tau_r2", "elongation"};
  char ga[80], gb[80], ge[80];
  snprintf(ga, sizeof ga, "sim %s", pl->m.name);
  snprintf(gb, sizeof gb, "sim %s", pl->m.base[0] ? "base" : "WT");
  snprintf(ge, sizeof ge, "exp %s", pl->m.name);
  size_t nx = (size_t)(nmutant > nbase ? nmutant : nbase) + pl->measured.n + 1;
  double *x = malloc(2 * nx * sizeof *x), *y = x + nx;
  if (!x)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  int nrows = 0;
  size_t k1, n1, k2, n2;
  for (int q = 0; q < 4; q++) {
    int col = lr_analysis_summary_column(sim_q[q]);
    size_t na = stable_values(mutant, nmutant, col, x), nb = stable_values(base, nbase, col, y);
    lr_comparison_samples(&rows[nrows++], label[q], ga, x, na, gb, y, nb);
  }
  odr_share(mutant, nmutant, &k1, &n1);
  odr_share(base, nbase, &k2, &n2);
  lr_comparison_counts(&rows[nrows++], "ODR_share", ga, k1, n1, gb, k2, n2);
  const lr_measured_rings *mr = &pl->measured;
  if (mr->n) {
    const double *meas[] = {mr->v, mr->tau, NULL, mr->elongation};
    for (int q = 0; q < 4; q++) {
      if (!meas[q])
        continue;
      size_t na = stable_values(mutant, nmutant, lr_analysis_summary_column(sim_q[q]), x), nb = 0;
      for (size_t i = 0; i < mr->n; i++)
        if (stable(mr->mode[i]))
          y[nb++] = meas[q][i];
      lr_comparison_samples(&rows[nrows++], label[q], ga, x, na, ge, y, nb);
    }
    k2 = n2 = 0;
    for (size_t i = 0; i < mr->n; i++)
      if (stable(mr->mode[i]))
        n2++, k2 += !strcmp(mr->mode[i], "ODR");
    lr_comparison_counts(&rows[nrows++], "ODR_share", ga, k1, n1, ge, k2, n2);
  }
  free(x);
  return lr_comparison_adjust(rows, (size_t)nrows, err) ? -1 : nrows;
}
