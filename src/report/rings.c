/* Ring speeds from the runs' kinematics, fitted by the fitting library. */
#include "report/rings.h"

#include "fit/ringfit.h"
#include "io/atomic.h"
#include "io/format.h"
#include "runio/h5setup.h"
#include "runio/paramfile.h"
#include "io/table.h"
#include "kin/analysis.h"
#include "report/plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>


/* The runs' rings of one sweep: rms radius and speed of each ring of each finished run that
   rotates steadily (the sign of its mean angular velocity in >= 80% of the window's frames, the
   mode rule's), and the activity the runs were given (the first run's /parameters). */
typedef struct {
  size_t n, cap;
  double *r, *v;
  double va, mua;
} ring_points;

static int add(ring_points *p, double r, double v)
{
  if (p->n == p->cap) {
    size_t cap = p->cap ? 2 * p->cap : 64;
    double *nr = realloc(p->r, cap * sizeof *nr);
    if (!nr)
      return LR_ENOMEM;
    p->r = nr;
    double *nv = realloc(p->v, cap * sizeof *nv);
    if (!nv)
      return LR_ENOMEM;
    p->v = nv, p->cap = cap;
  }
  p->r[p->n] = r, p->v[p->n++] = v;
  return LR_OK;
}

/* A double attribute of /parameters; NaN when absent. */
static double parameter(const char *path, const char *key)
{
  double x = NAN;
  lr_h5_setup();
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f >= 0 && lr_h5_attr(f, "/parameters", key, H5T_NATIVE_DOUBLE, &x))
    x = NAN;
  if (f >= 0)
    H5Fclose(f);
  return x;
}

static int read_rings(const lr_group_source *g, ring_points *p, lr_error *err)
{
  char path[4200];
  lr_table *t;
  size_t cid, cs;
  memset(p, 0, sizeof *p);
  p->va = p->mua = NAN;
  snprintf(path, sizeof path, "%s/summary.tsv", g->sweepdir);
  int st = lr_table_read(path, &t, err);
  if (st)
    return st;
  if (lr_table_column(t, "run_id", &cid, err) || lr_table_column(t, "status", &cs, err)) {
    lr_table_free(t);
    return LR_EINVAL;
  }
  for (size_t row = 0; row < lr_table_nrows(t) && !st; row++) {
    if (strcmp(lr_table_cell(t, row, cs), "ok"))
      continue;
    snprintf(path, sizeof path, "%s/runs/%s.h5", g->sweepdir, lr_table_cell(t, row, cid));
    lr_run run;
    lr_analysis a;
    lr_analysis_options o = LR_ANALYSIS_PAPER;
    if ((st = lr_run_read(path, &run, err)))
      break;
    st = lr_analysis_run(&run, &o, &a, err);
    for (int k = 0; k < a.nrings && !st; k++)
      if (a.rings[6 * k + 5] >= 0.8 && add(p, a.rings[6 * k + 2], a.rings[6 * k + 4])) /* steady rotation */
        st = lr_error_set(err, LR_ENOMEM, "out of memory");
    lr_analysis_free(&a), lr_run_free(&run);
    if (isnan(p->va))
      p->va = parameter(path, "v_a_um_per_h"), p->mua = parameter(path, "mu_a_per_h");
  }
  lr_table_free(t);
  if (!st && p->n < 3)
    st = lr_error_set(err, LR_EINVAL, "%s: %zu rings in its finished runs, too few to fit V1", g->sweepdir, p->n);
  return st;
}

int lr_rings_write(const lr_group_source *g, int ng, const char *out, lr_error *err)
{
  char path[4200];
  ring_points p[LR_GROUPS_MAX];
  lr_ringfit fit[LR_GROUPS_MAX];
  lr_ringfit_options fo = {0.80, LR_CI_PROFILE, 2000, 1};
  int st = ng < 1 || ng > LR_GROUPS_MAX ? lr_error_set(err, LR_EINVAL, "need 1 to %d groups", LR_GROUPS_MAX) : 0;
  int nread = 0;
  for (; nread < ng && !st; nread++)
    if (!(st = read_rings(&g[nread], &p[nread], err)) &&
        (st = lr_ringfit_v1(p[nread].r, p[nread].v, NULL, p[nread].n, &fo, &fit[nread], err))) {
      char msg[LR_ERRLEN];
      snprintf(msg, sizeof msg, "%s", err->msg);
      st = lr_error_set(err, st, "%s: the V1 fit failed: %s", g[nread].sweepdir, msg);
    }
  lr_atomic a;
  snprintf(path, sizeof path, "%s/rings-fit.tsv", out);
  if (!st && !(st = lr_atomic_open(&a, path, err))) {
    fputs("group\tparam\testimate\tse\tci_low\tci_high\tlevel\tmethod\tinput\n", a.fp);
    for (int k = 0; k < ng; k++)
      for (size_t j = 0; j < fit[k].np; j++) {
        const lr_ringfit_param *q = &fit[k].p[j];
        fprintf(a.fp, "%s\t%s", g[k].name, q->name);
        lr_fprint_fields(a.fp, (double[6]){q->estimate, q->se, q->ci_low, q->ci_high, fo.level, 0}, 5);
        fprintf(a.fp, "\t%s", lr_ringfit_ci_method_name(fo.method));
        lr_fprint_fields(a.fp, j == 0 ? &p[k].va : &p[k].mua, 1);
        fputc('\n', a.fp);
      }
    st = lr_atomic_commit(&a, err);
  }
  char *data = NULL, script[8192], titles[1024] = "";
  size_t len = 0;
  FILE *d = st ? NULL : open_memstream(&data, &len);
  if (!st && !d)
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  for (int k = 0; k < ng && d; k++) {
    double r1 = 0;
    fprintf(d, "%s# %s: r_um v_um_per_h of each ring\n", k ? "\n\n" : "", g[k].name);
    for (size_t i = 0; i < p[k].n; i++)
      fprintf(d, "%.8g %.8g\n", p[k].r[i], p[k].v[i]), r1 = fmax(r1, p[k].r[i]);
    fprintf(d, "\n\n# %s: r_um fit low high (80%% confidence band)\n", g[k].name);
    for (int i = 0; i <= 100; i++) {
      double r = 1.15 * r1 * (0.02 + 0.98 * i / 100.0), y[5];
      lr_ringfit_band(&fit[k], r, 0, fo.level, &y[0], &y[1], &y[2], &y[3], &y[4]);
      fprintf(d, "%.8g %.8g %.8g %.8g\n", r, y[0], y[1], y[2]);
    }
    size_t used = strlen(titles);
    snprintf(titles + used, sizeof titles - used, "%s%s", k ? " " : "", g[k].name);
  }
  if (d) {
    fclose(d);
    snprintf(script, sizeof script,
             "# ring speed against rms radius in simulated single-ring assays (concentric rings), the\n"
             "# fitted V1 and its 80%% confidence band, per parameter set\n"
             "set terminal pngcairo size 720,520 font ',11'\nset output 'v1-bands.png'\n"
             "titles = '%s'\nn = %d\nset xlabel 'rms ring radius r (um)'\nset ylabel 'ring speed V (um/h)'\n"
             "set key bottom right noenhanced\nset yrange [0:*]\nset xrange [0:*]\nset grid\n"
             "plot for [i=0:n-1] 'v1-bands.dat' index 2*i+1 using 1:3:4 with filledcurves fs transparent solid 0.25 "
             "lc i+1 notitle, \\\n     for [i=0:n-1] '' index 2*i+1 using 1:2 with lines lw 2 lc i+1 "
             "title word(titles, i+1).' V1 fit', \\\n     for [i=0:n-1] '' index 2*i using 1:2 with points pt 7 ps 0.6 "
             "lc i+1 title word(titles, i+1).' rings'\n",
             titles, ng);
    st = lr_plot_write(out, "v1-bands", data, script, err);
  }
  free(data);
  for (int k = 0; k < nread; k++)
    free(p[k].r), free(p[k].v);
  return st;
}
