/* Group comparisons over sweep summaries, through the comparison table. */
#include "report/groups.h"

#include "io/atomic.h"
#include "io/table.h"
#include "report/comparison.h"
#include "report/latex.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *const cols[] = {"v_mean", "tau_min", "tau_r2", "elongation"};
static const char *const labels[] = {"velocity_um_per_h", "tau_min", "tau_r2", "elongation"};
static const char *const tex_labels[] = {"velocity ($\\mu$m/h)", "$\\tau$ (min)", "$R^2$ of the Maxwell fit",
                                         "elongation"};
enum { NQ = 4 };

/* One group's stable runs: the quantities and the ODR count. */
typedef struct {
  size_t n, odr;
  double *x[NQ];
} group_data;

static int read_group(const lr_group_source *g, group_data *d, lr_error *err)
{
  char path[4200];
  lr_table *t;
  snprintf(path, sizeof path, "%s/summary.tsv", g->sweepdir);
  memset(d, 0, sizeof *d);
  int st = lr_table_read(path, &t, err);
  if (st)
    return st;
  size_t cs, cm, cq[NQ], nr = lr_table_nrows(t);
  st = lr_table_column(t, "status", &cs, err) || lr_table_column(t, "mode", &cm, err) ? LR_EINVAL : LR_OK;
  for (int q = 0; q < NQ && !st; q++) {
    if (lr_table_column(t, cols[q], &cq[q], err))
      st = LR_EINVAL;
    else if (!(d->x[q] = malloc((nr + 1) * sizeof(double))))
      st = lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  for (size_t r = 0; r < nr && !st; r++) {
    const char *m = lr_table_cell(t, r, cm);
    if (strcmp(lr_table_cell(t, r, cs), "ok") || (strcmp(m, "ODR") && strcmp(m, "SDR")))
      continue;
    for (int q = 0; q < NQ; q++) {
      const char *c = lr_table_cell(t, r, cq[q]);
      d->x[q][d->n] = strtod(c, NULL); /* NaN stays NaN: the comparison leaves it out */
    }
    d->odr += !strcmp(m, "ODR"), d->n++;
  }
  lr_table_free(t);
  return st;
}

/* The paper's fits of the groups' conditions, as printed: estimate +- error. */
static void tex_fits(FILE *fp, const lr_group_source *g, int ng, const char *fits)
{
  lr_table *t;
  lr_error e;
  size_t cc, cp, ce, cr;
  if (!fits || lr_table_read(fits, &t, &e))
    return;
  if (lr_table_column(t, "condition", &cc, &e) || lr_table_column(t, "param", &cp, &e) ||
      lr_table_column(t, "estimate", &ce, &e) || lr_table_column(t, "error", &cr, &e)) {
    lr_table_free(t);
    return;
  }
  fputs("\\begin{table}[h]\n\\centering\n\\caption{The paper's single-ring fits of $V_1$ (estimate $\\pm$ error "
        "as printed; data/paper/fits.tsv), the activity each simulated set takes.}\n\\begin{tabular}{lcc}\n"
        "\\toprule\ngroup & $v_a$ ($\\mu$m/h) & $\\mu_a$ (1/h) \\\\\n\\midrule\n", fp);
  for (int k = 0; k < ng; k++) {
    const char *v[2] = {NULL, NULL}, *err[2] = {NULL, NULL};
    for (size_t r = 0; r < lr_table_nrows(t); r++)
      if (!strcmp(lr_table_cell(t, r, cc), g[k].name)) {
        int j = !strcmp(lr_table_cell(t, r, cp), "mu_a");
        if (j || !strcmp(lr_table_cell(t, r, cp), "v_a"))
          v[j] = lr_table_cell(t, r, ce), err[j] = lr_table_cell(t, r, cr);
      }
    if (!v[0] && !v[1])
      continue;
    fprintf(fp, "%s & $%s \\pm %s$ & $%s \\pm %s$ \\\\\n", g[k].name, v[0] ? v[0] : "-", err[0] ? err[0] : "-",
            v[1] ? v[1] : "-", err[1] ? err[1] : "-");
  }
  fputs("\\bottomrule\n\\end{tabular}\n\\end{table}\n", fp);
  lr_table_free(t);
}

static int write_tex(const char *out, const lr_group_source *g, int ng, const lr_comparison *rows, const char *fits,
                     lr_error *err)
{
  char path[4200];
  lr_atomic a;
  snprintf(path, sizeof path, "%s/groups.tex", out);
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  FILE *fp = a.fp;
  lr_tex_begin(fp, 0);
  tex_fits(fp, g, ng, fits);
  fprintf(fp, "\\begin{table}[h]\n\\centering\n\\caption{Simulated double rings: mean $\\pm$ sd ($n$) over the "
              "stable runs; the ODR share with its binomial sd; $p$ against %s (Welch's t-test; Fisher's exact "
              "test for the share), adjusted by Holm's method over the table (groups.tsv).}\n\\begin{tabular}{l",
          g[0].name);
  for (int k = 0; k < ng; k++)
    fputs(k ? "cc" : "c", fp);
  fputs("}\n\\toprule\nquantity", fp);
  for (int k = 0; k < ng; k++)
    fprintf(fp, " & %s%s", g[k].name, k ? " & $p$" : "");
  fputs(" \\\\\n\\midrule\n", fp);
  for (int q = 0; q <= NQ; q++) {
    fputs(q < NQ ? tex_labels[q] : "ODR share", fp);
    for (int k = 0; k < ng; k++) {
      const lr_comparison *c = &rows[(size_t)(k ? k - 1 : 0) * (NQ + 1) + (size_t)q];
      double mean = k ? c->mean_a : c->mean_b, sd = k ? c->sd_a : c->sd_b;
      size_t n = k ? c->n_a : c->n_b;
      fputs(" & ", fp);
      lr_tex_mean_sd(fp, mean, sd, n);
      if (k) {
        fputs(" & ", fp);
        lr_tex_num(fp, c->p_adjusted, "%.2g");
      }
    }
    fputs(" \\\\\n", fp);
  }
  fputs("\\bottomrule\n\\end{tabular}\n\\end{table}\n\\end{document}\n", fp);
  return lr_atomic_commit(&a, err);
}

int lr_groups_write(const lr_group_source *g, int ng, const char *fits, const char *out, lr_error *err)
{
  if (ng < 2 || ng > LR_GROUPS_MAX)
    return lr_error_set(err, LR_EINVAL, "need 2 to %d groups (got %d)", LR_GROUPS_MAX, ng);
  group_data d[LR_GROUPS_MAX];
  lr_comparison rows[(LR_GROUPS_MAX - 1) * (NQ + 1)];
  int st = LR_OK, nd = 0;
  for (; nd < ng && !st; nd++)
    st = read_group(&g[nd], &d[nd], err);
  size_t nrows = 0;
  for (int k = 1; k < ng && !st; k++) {
    for (int q = 0; q < NQ; q++)
      lr_comparison_samples(&rows[nrows++], labels[q], g[k].name, d[k].x[q], d[k].n, g[0].name, d[0].x[q], d[0].n);
    lr_comparison_counts(&rows[nrows++], "ODR_share", g[k].name, d[k].odr, d[k].n, g[0].name, d[0].odr, d[0].n);
  }
  char path[4200];
  snprintf(path, sizeof path, "%s/groups.tsv", out);
  if (!st && !(st = lr_comparison_adjust(rows, nrows, err)) && !(st = lr_comparison_write(path, rows, nrows, err)))
    st = write_tex(out, g, ng, rows, fits, err);
  for (int k = 0; k < nd; k++)
    for (int q = 0; q < NQ; q++)
      free(d[k].x[q]);
  return st;
}
