/* Trend figures from points.tsv: the points grouped by the second key, sorted by the first. */
#include "report/trend.h"

#include "io/table.h"
#include "report/plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* points.tsv columns of each plotted series: mean and sd */
static const char *const series[][2] = {
    {"v_mean_mean", "v_mean_sd"},         {"v_mean_ODR_mean", "v_mean_ODR_sd"}, {"v_mean_SDR_mean", "v_mean_SDR_sd"},
    {"tau_min_mean", "tau_min_sd"},       {"tau_min_ODR_mean", "tau_min_ODR_sd"},
    {"tau_min_SDR_mean", "tau_min_SDR_sd"}, {"tau_r2_mean", "tau_r2_sd"}, {"elongation_mean", "elongation_sd"},
    {"n_t1_mean", "n_t1_sd"},             {"frac_SDR", "frac_SDR_sd"}, {"frac_oscillating", "frac_oscillating_sd"},
    {"frac_unstable", "frac_unstable_sd"}};
enum { NS = 12 };

typedef struct {
  double x;
  size_t row;
} point;

static int by_x(const void *a, const void *b)
{
  double d = ((const point *)a)->x - ((const point *)b)->x;
  return (d > 0) - (d < 0);
}

size_t lr_trend_groups(const lr_table *t, const size_t *cby, const char **groups)
{
  size_t ng = 0;
  for (size_t r = 0, n = lr_table_nrows(t); r < n; r++) {
    const char *g = cby ? lr_table_cell(t, r, *cby) : "";
    size_t k = 0;
    while (k < ng && strcmp(groups[k], g))
      k++;
    if (k == ng)
      groups[ng++] = g;
  }
  return ng;
}

int lr_trend_in_range(const lr_trend_options *o, double x) { return !o->ranged || (x >= o->lo && x <= o->hi); }

const char *lr_trend_sweep_name(const char *sweepdir)
{
  const char *slash = strrchr(sweepdir, '/');
  return slash && slash[1] ? slash + 1 : sweepdir;
}

/* The data: one block per value of o->by (in order of appearance), rows sorted by x. */
static int write_data(const lr_table *t, const lr_trend_options *o, size_t cx, const size_t *cby, const size_t *cs,
                      FILE *fp, char *titles, size_t tlen, int *nblocks, size_t *npoints, lr_error *err)
{
  size_t n = lr_table_nrows(t), ng = 0;
  *npoints = 0;
  point *p = malloc((n + 1) * sizeof *p);
  const char **groups = calloc(n + 1, sizeof *groups);
  int st = !p || !groups ? lr_error_set(err, LR_ENOMEM, "out of memory") : LR_OK;
  if (!st)
    ng = lr_trend_groups(t, cby, groups);
  fprintf(fp, "# %s%s, then mean and sd of:", o->inverse ? "1/" : "", o->x);
  for (int s = 0; s < NS; s++)
    fprintf(fp, " %s", series[s][0]);
  fputs("\n", fp);
  titles[0] = '\0';
  for (size_t k = 0; k < ng && !st; k++) {
    size_t m = 0;
    for (size_t r = 0; r < n && !st; r++) {
      if (cby && strcmp(lr_table_cell(t, r, *cby), groups[k]))
        continue;
      double x;
      if ((st = lr_table_number(t, r, cx, &x, err)))
        break;
      if (lr_trend_in_range(o, x))
        p[m++] = (point){o->inverse ? 1 / x : x, r};
    }
    *npoints += m;
    qsort(p, m, sizeof *p, by_x);
    fprintf(fp, "%s# %s = %s\n", k ? "\n\n" : "", o->by ? o->by : "", groups[k]);
    for (size_t i = 0; i < m; i++) {
      fprintf(fp, "%.10g", p[i].x);
      for (int s = 0; s < 2 * NS; s++) {
        const char *c = lr_table_cell(t, p[i].row, cs[s]);
        fprintf(fp, " %s", c[0] ? c : "NaN");
      }
      fputc('\n', fp);
    }
    size_t used = strlen(titles);
    if (o->by)
      snprintf(titles + used, tlen - used, "%s%s=%s", k ? " " : "", o->by, groups[k]);
    else
      snprintf(titles + used, tlen - used, "stable_runs");
  }
  *nblocks = (int)ng;
  free(p), free(groups);
  return st;
}

int lr_trend_write(const char *sweepdir, const lr_trend_options *o, const char *out, char *name, size_t len,
                   lr_error *err)
{
  char path[4200], titles[4096];
  snprintf(path, sizeof path, "%s/points.tsv", sweepdir);
  lr_table *t;
  int st = lr_table_read(path, &t, err), nblocks = 0;
  size_t npoints = 0;
  if (st)
    return st;
  size_t cx, cby, cs[2 * NS];
  if (lr_table_column(t, o->x, &cx, err) || (o->by && lr_table_column(t, o->by, &cby, err))) {
    lr_table_free(t);
    return LR_EINVAL;
  }
  for (int s = 0; s < NS; s++)
    if (lr_table_column(t, series[s][0], &cs[2 * s], err) || lr_table_column(t, series[s][1], &cs[2 * s + 1], err)) {
      lr_table_free(t);
      return LR_EINVAL;
    }
  int used = snprintf(name, len, "trend-%s%s%s", o->x, o->by ? "-by-" : "", o->by ? o->by : "");
  if (o->ranged && used >= 0 && (size_t)used < len)
    snprintf(name + used, len - (size_t)used, "-%g-%g", o->lo, o->hi);
  char *data = NULL;
  size_t dlen = 0;
  FILE *fp = open_memstream(&data, &dlen);
  if (!fp) {
    lr_table_free(t);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  st = write_data(t, o, cx, o->by ? &cby : NULL, cs, fp, titles, sizeof titles, &nblocks, &npoints, err);
  fclose(fp);
  if (!st && o->ranged && npoints == 0)
    st = lr_error_set(err, LR_EINVAL, "%s: no point has %s in %g to %g", path, o->x, o->lo, o->hi);
  lr_table_free(t);
  char xlabel[128], script[8192];
  const char *sweep = lr_trend_sweep_name(sweepdir);
  snprintf(xlabel, sizeof xlabel, "%s%s", o->inverse ? "1 / " : "", o->x);
  /* column of series s's mean in the data: x is 1, then mean and sd of each series */
  snprintf(script, sizeof script,
           "# %s: mean +- sd over each point's runs against %s, one line per block (%s)\n"
           "set terminal pngcairo size 1000,1100 font ',10'\nset output '%s.png'\nset datafile missing 'NaN'\n"
           "titles = '%s'\nn = %d\nset multiplot layout 3,2\nset xlabel '%s' noenhanced\nset key top left noenhanced\n"
           "set grid\n%sset offsets graph 0.05, graph 0.05, 0, 0\n"
           "set ylabel 'ring velocity (um/h)'\n"
           "plot for [i=0:n-1] '%s.dat' index i using 1:2:3 with yerrorlines lw 2 title word(titles, i+1)%s\n"
           "set ylabel 'tau (min)'\n"
           "plot for [i=0:n-1] '%s.dat' index i using 1:8:9 with yerrorlines lw 2 title word(titles, i+1)%s\n"
           "set ylabel 'R^2 of the Maxwell fit'\nset yrange [0:1]\n"
           "plot for [i=0:n-1] '%s.dat' index i using 1:14:15 with yerrorlines lw 2 title word(titles, i+1)\n"
           "set ylabel 'elongation'\nset yrange [0:*]\n"
           "plot for [i=0:n-1] '%s.dat' index i using 1:16:17 with yerrorlines lw 2 title word(titles, i+1)\n"
           "set ylabel 'T1s in the window'\n"
           "plot for [i=0:n-1] '%s.dat' index i using 1:18:19 with yerrorlines lw 2 title word(titles, i+1)\n"
           "set ylabel 'share of runs: SDR (solid), oscillating (dashed), unstable (dotted)'\nset yrange [0:1]\n"
           "plot for [i=0:n-1] '%s.dat' index i using 1:20:21 with yerrorlines lw 2 lc i+1 title word(titles, i+1), "
           "for [i=0:n-1] '%s.dat' index i using 1:22 with linespoints lw 2 dt 2 lc i+1 notitle, "
           "for [i=0:n-1] '%s.dat' index i using 1:24 with linespoints lw 2 dt 3 lc i+1 notitle\n"
           "unset multiplot\n",
           sweep, xlabel, o->by ? o->by : "a single line", name, titles, nblocks, xlabel,
           o->log_x ? "set logscale x\n" : "", name,
           o->by ? "" : ", '' using 1:4:5 with yerrorlines title 'ODR', '' using 1:6:7 with yerrorlines title 'SDR'",
           name,
           o->by ? "" : ", '' using 1:10:11 with yerrorlines title 'ODR', "
                        "'' using 1:12:13 with yerrorlines title 'SDR'",
           name, name, name, name, name, name);
  if (!st)
    st = lr_plot_write(out, name, data, script, err);
  free(data);
  return st;
}
