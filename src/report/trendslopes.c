/* Slopes of the trend quantities against the varied key, by group, as TSV and LaTeX. */
#include "report/trendslopes.h"

#include "io/atomic.h"
#include "io/table.h"
#include "report/latex.h"
#include "stats/regress.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Each quantity's column of summary.tsv and the runs it is fitted over: the stable ones, or
   those of one mode; the last, SDR, is 1 for an SDR run and 0 for any other that has a mode (its
   slope the linear probability model's). */
static const struct {
  const char *name, *column, *mode, *tex;
} quantities[] = {{"v_mean", "v_mean", NULL, "velocity (um/h)"},
                  {"tau_min", "tau_min", NULL, "$\\tau$ (min)"},
                  {"tau_min_ODR", "tau_min", "ODR", "$\\tau$ ODR (min)"},
                  {"tau_min_SDR", "tau_min", "SDR", "$\\tau$ SDR (min)"},
                  {"tau_r2", "tau_r2", NULL, "$R^2$"},
                  {"elongation", "elongation", NULL, "elongation"},
                  {"n_t1", "n_t1", NULL, "T1s"},
                  {"SDR", NULL, NULL, "SDR (0/1 a run)"}};
enum { NQ = 8, SDR = 7 };

typedef struct {
  const char *group;
  int q;
  lr_regress_result r;
  int ok;
} slope_row;

static const char *verdict(const slope_row *s)
{
  return !s->ok ? "-" : s->r.p < 0.05 ? (s->r.slope > 0 ? "rises" : "falls") : "no trend";
}

static void write_tsv(FILE *fp, const lr_trend_options *o, const char *xform, const slope_row *rows, size_t n)
{
  fprintf(fp, "by\tgroup\tquantity\tx\tn\tslope\tse\tp\tverdict\n");
  for (size_t i = 0; i < n; i++) {
    const slope_row *s = &rows[i];
    fprintf(fp, "%s\t%s\t%s\t%s\t%zu\t", o->by ? o->by : "-", s->group[0] ? s->group : "-",
            quantities[s->q].name, xform, s->r.n);
    if (s->ok)
      fprintf(fp, "%.12g\t%.12g\t%.6g\t%s\n", s->r.slope, s->r.se, s->r.p, verdict(s));
    else
      fprintf(fp, "nan\tnan\tnan\t-\n");
  }
}

static void write_tex(FILE *fp, const char *sweep, const lr_trend_options *o, const char *xform, const slope_row *rows,
                      size_t n)
{
  lr_tex_begin(fp, 0);
  fputs("\\begin{table}[h]\n\\centering\n\\caption{The trends of ", fp);
  lr_tex_text(fp, sweep);
  fputs(" against ", fp);
  lr_tex_text(fp, xform);
  fputs(": the slope of a line fitted to each quantity over the stable runs (ODR and SDR; tau also "
        "over each mode's) and, for SDR, to 1 for an SDR run and 0 for any other run with a mode; its standard error, two-sided $p$ "
        "(t-test, $n - 2$ degrees of freedom) and verdict at $p < 0.05$.}\n"
        "\\begin{tabular}{llrrrrl}\n\\toprule\n",
        fp);
  lr_tex_text(fp, o->by ? o->by : "");
  fputs(" & quantity & $n$ & slope & se & $p$ & verdict \\\\\n\\midrule\n", fp);
  for (size_t i = 0; i < n; i++) {
    const slope_row *s = &rows[i];
    if (i && s->q == 0)
      fputs("\\midrule\n", fp);
    lr_tex_text(fp, s->q == 0 ? s->group : "");
    fprintf(fp, " & %s & %zu & ", quantities[s->q].tex, s->r.n);
    lr_tex_num(fp, s->ok ? s->r.slope : NAN, "%.3g");
    fputs(" & ", fp);
    lr_tex_num(fp, s->ok ? s->r.se : NAN, "%.2g");
    fputs(" & ", fp);
    lr_tex_num(fp, s->ok ? s->r.p : NAN, "%.2g");
    fprintf(fp, " & %s \\\\\n", verdict(s));
  }
  fputs("\\bottomrule\n\\end{tabular}\n\\end{table}\n\\end{document}\n", fp);
}

int lr_trend_slopes_write(const char *sweepdir, const lr_trend_options *o, const char *out, const char *name,
                          lr_error *err)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/summary.tsv", sweepdir);
  lr_table *t;
  int st = lr_table_read(path, &t, err);
  if (st)
    return st;
  size_t cx, cby = 0, cmode, cq[NQ];
  st = lr_table_column(t, o->x, &cx, err);
  if (!st && o->by)
    st = lr_table_column(t, o->by, &cby, err);
  if (!st)
    st = lr_table_column(t, "mode", &cmode, err);
  for (int q = 0; q < SDR && !st; q++)
    st = lr_table_column(t, quantities[q].column, &cq[q], err);
  size_t nr = lr_table_nrows(t), ng = 0, nrows = 0;
  const char **groups = calloc(nr + 1, sizeof *groups);
  double *x = malloc((nr + 1) * sizeof *x), *y = malloc((nr + 1) * sizeof *y);
  slope_row *rows = NULL;
  if (!st && (!groups || !x || !y))
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  if (!st)
    ng = lr_trend_groups(t, o->by ? &cby : NULL, groups);
  if (!st && !(rows = calloc(ng * NQ + 1, sizeof *rows)))
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t k = 0; k < ng && !st; k++)
    for (int q = 0; q < NQ; q++) {
      size_t n = 0;
      for (size_t r = 0; r < nr; r++) {
        const char *mode = lr_table_cell(t, r, cmode);
        int stable = !strcmp(mode, "ODR") || !strcmp(mode, "SDR");
        int moded = stable || !strcmp(mode, "unstable") || !strcmp(mode, "oscillating");
        if ((o->by && strcmp(lr_table_cell(t, r, cby), groups[k])) || !(q == SDR ? moded : stable) ||
            (quantities[q].mode && strcmp(mode, quantities[q].mode)))
          continue;
        double xv = lr_table_number_or_nan(t, r, cx),
               yv = q == SDR ? !strcmp(mode, "SDR") : lr_table_number_or_nan(t, r, cq[q]);
        if (!lr_trend_in_range(o, xv))
          continue;
        xv = o->inverse ? 1 / xv : xv;
        xv = o->log_x ? log10(xv) : xv;
        if (isfinite(xv) && isfinite(yv))
          x[n] = xv, y[n++] = yv;
      }
      slope_row *s = &rows[nrows++];
      lr_error ignored;
      s->group = groups[k], s->q = q, s->r.n = n;
      s->ok = lr_regress_line(x, y, n, &s->r, &ignored) == LR_OK;
    }
  char xform[256], range[80] = "";
  if (o->ranged) { /* the range is on the key; name it where the axis is 1/x or log x */
    int named = o->inverse || o->log_x;
    snprintf(range, sizeof range, " (%s%s%g to %g)", named ? o->x : "", named ? " " : "", o->lo, o->hi);
  }
  snprintf(xform, sizeof xform, "%s%s%s%s%s", o->log_x ? "log10(" : "", o->inverse ? "1/" : "", o->x,
           o->log_x ? ")" : "", range);
  lr_atomic a, b;
  char tsv[4200], tex[4200];
  snprintf(tsv, sizeof tsv, "%s/%s.tsv", out, name);
  snprintf(tex, sizeof tex, "%s/%s.tex", out, name);
  if (!st && !(st = lr_atomic_open_pair(&a, tsv, &b, tex, err))) {
    write_tsv(a.fp, o, xform, rows, nrows);
    write_tex(b.fp, lr_trend_sweep_name(sweepdir), o, xform, rows, nrows);
    st = lr_atomic_commit_pair(&a, &b, err);
  }
  free(rows), free(groups), free(x), free(y);
  lr_table_free(t);
  return st;
}
