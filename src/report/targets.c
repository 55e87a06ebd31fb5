/* Parameter-set targets tested on sweep summaries, as TSV and LaTeX. */
#include "report/targets.h"

#include "io/atomic.h"
#include "io/table.h"
#include "report/latex.h"
#include "stats/describe.h"
#include "stats/fraction.h"
#include "stats/ttest.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define ALPHA 0.05

typedef enum { T_RANGE, T_BALANCED, T_SAME, T_ABOVE, T_BELOW } test_kind;
static const char *const test_names[] = {"range", "balanced", "same", "above", "below"};
static const char *const run_names[] = {"ODR", "SDR", "stable", "oscillating", "unstable", "all"};
enum { NTEST = 5, NRUNS = 6, STABLE = 2, ALL = 5 };

/* One target as read and as tested. */
typedef struct {
  const char *set, *target, *quantity, *ref_quantity;
  int set_k, ref_k, runs, ref_runs, ratio; /* ratio: a range test of mean over the reference's mean */
  test_kind test;
  double lo, hi;
  double value, sd, ref_value, ref_sd, p;
  size_t n, ref_n;
  const char *verdict;
} target_row;

static int is_dash(const char *s) { return !strcmp(s, "-") || !*s; }

static int lookup(const char *s, const char *const *names, int n)
{
  for (int k = 0; k < n; k++)
    if (!strcmp(s, names[k]))
      return k;
  return -1;
}

static int runs_match(int runs, const char *mode)
{
  if (runs == ALL)
    return 1;
  if (runs == STABLE)
    return !strcmp(mode, "ODR") || !strcmp(mode, "SDR");
  return !strcmp(mode, run_names[runs]);
}

/* The finished runs of one mode in summary t: their count, and the finite values of the
   quantity (NULL: count only) into x. */
static int collect(const lr_table *t, int runs, const char *quantity, double *x, size_t *nvalues, size_t *nruns,
                   lr_error *err)
{
  size_t cs, cm, cq = 0;
  if (lr_table_column(t, "status", &cs, err) || lr_table_column(t, "mode", &cm, err) ||
      (quantity && lr_table_column(t, quantity, &cq, err)))
    return LR_EINVAL;
  *nvalues = *nruns = 0;
  for (size_t r = 0; r < lr_table_nrows(t); r++) {
    if (strcmp(lr_table_cell(t, r, cs), "ok") || !runs_match(runs, lr_table_cell(t, r, cm)))
      continue;
    (*nruns)++;
    if (!quantity)
      continue;
    double v = lr_table_number_or_nan(t, r, cq);
    if (isfinite(v))
      x[(*nvalues)++] = v;
  }
  return LR_OK;
}

static void mean_sd(const double *x, size_t n, double *mean, double *sd)
{
  *mean = n ? lr_describe_mean(x, n) : NAN, *sd = lr_describe_sd(x, n);
}

static int bound(const lr_table *t, size_t row, size_t col, double unbounded, double *out, lr_error *err)
{
  if (is_dash(lr_table_cell(t, row, col)))
    return *out = unbounded, LR_OK;
  return lr_table_number(t, row, col, out, err);
}

static int bad(const lr_table *t, size_t row, const char *column, const char *why, lr_error *err)
{
  return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': %s", lr_table_name(t), lr_table_line(t, row), column, why);
}

enum { C_SET, C_TARGET, C_QUANTITY, C_RUNS, C_TEST, C_LO, C_HI, C_REF_SET, C_REF_RUNS, C_REF_QUANTITY, NCOL };
static const char *const columns[NCOL] = {"set",  "target", "quantity", "runs",     "test",
                                          "lo",   "hi",     "ref_set",  "ref_runs", "ref_quantity"};

/* Row r of the targets file into *o; -1 when its set is not among g (the row is left out). */
static int parse_row(const lr_table *t, const size_t *col, size_t r, const lr_group_source *g, int ng,
                     target_row *o, lr_error *err)
{
  const char *cell[NCOL];
  for (int c = 0; c < NCOL; c++)
    cell[c] = lr_table_cell(t, r, col[c]);
  memset(o, 0, sizeof *o);
  o->set = cell[C_SET], o->target = cell[C_TARGET];
  o->set_k = o->ref_k = -1;
  for (int k = 0; k < ng; k++) {
    if (!strcmp(g[k].name, cell[C_SET]))
      o->set_k = k;
    if (!strcmp(g[k].name, cell[C_REF_SET]))
      o->ref_k = k;
  }
  int test = lookup(cell[C_TEST], test_names, NTEST);
  if (test < 0)
    return bad(t, r, "test", "not range, balanced, same, above or below", err);
  o->test = (test_kind)test;
  o->runs = lookup(cell[C_RUNS], run_names, NRUNS);
  o->ref_runs = is_dash(cell[C_REF_RUNS]) ? o->runs : lookup(cell[C_REF_RUNS], run_names, NRUNS);
  if (o->runs < 0 || o->ref_runs < 0)
    return bad(t, r, o->runs < 0 ? "runs" : "ref_runs", "not ODR, SDR, stable, oscillating, unstable or all", err);
  int count = !strcmp(cell[C_QUANTITY], "count");
  o->quantity = count ? NULL : cell[C_QUANTITY];
  o->ref_quantity = is_dash(cell[C_REF_QUANTITY]) ? o->quantity : cell[C_REF_QUANTITY];
  if (count && (o->test != T_RANGE && o->test != T_BALANCED))
    return bad(t, r, "test", "a count takes range or balanced", err);
  if (!count && o->test == T_BALANCED)
    return bad(t, r, "test", "balanced takes the quantity count", err);
  if (count && !is_dash(cell[C_REF_QUANTITY]))
    return bad(t, r, "ref_quantity", "a count has none", err);
  if (bound(t, r, col[C_LO], -INFINITY, &o->lo, err) || bound(t, r, col[C_HI], INFINITY, &o->hi, err))
    return LR_EINVAL;
  if (o->test == T_RANGE && o->lo > o->hi)
    return bad(t, r, "hi", "below lo", err);
  if (o->set_k < 0)
    return -1;
  if (is_dash(cell[C_REF_SET]))
    o->ref_k = o->set_k;
  else if (o->ref_k < 0)
    return bad(t, r, "ref_set", "not among the sweeps given (NAME=SWEEP_DIR)", err);
  int same_ref = o->ref_k == o->set_k && o->ref_runs == o->runs && (count || !strcmp(o->ref_quantity, o->quantity));
  if (o->test != T_RANGE && same_ref)
    return bad(t, r, "ref_runs", "the test needs a reference other than the runs themselves", err);
  o->ratio = o->test == T_RANGE && !count && !same_ref;
  return 0;
}

static double tested_value(const target_row *o) { return o->ratio ? o->value / o->ref_value : o->value; }

/* Tests o on the summaries. */
static int evaluate(target_row *o, lr_table *const *sum, double *x, double *y, lr_error *err)
{
  size_t nx, ny;
  int st = collect(sum[o->set_k], o->runs, o->quantity, x, &nx, &o->n, err);
  if (!st)
    st = collect(sum[o->ref_k], o->ref_runs, o->ref_quantity, y, &ny, &o->ref_n, err);
  if (st)
    return st;
  o->p = NAN, o->verdict = "no data";
  if (!o->quantity) { /* a share of the reference runs */
    o->value = o->ref_n ? (double)o->n / o->ref_n : NAN, o->sd = o->ref_value = o->ref_sd = NAN;
    if (o->ref_n && o->test == T_BALANCED)
      o->p = lr_fraction_binom_test(o->n, o->ref_n, 0.5);
    if (o->ref_n)
      o->verdict = (o->test == T_BALANCED ? o->p >= ALPHA : o->value >= o->lo && o->value <= o->hi) ? "met" : "missed";
    return LR_OK;
  }
  o->n = nx, o->ref_n = o->ratio || o->test != T_RANGE ? ny : 0;
  mean_sd(x, nx, &o->value, &o->sd);
  mean_sd(y, ny, &o->ref_value, &o->ref_sd);
  if (o->test == T_RANGE) {
    double v = tested_value(o);
    if (!o->ratio)
      o->ref_value = o->ref_sd = NAN;
    if (nx && (!o->ratio || ny) && isfinite(v))
      o->verdict = v >= o->lo && v <= o->hi ? "met" : "missed";
    return LR_OK;
  }
  lr_ttest_result r;
  lr_error ignored;
  if (lr_ttest_samples(x, nx, y, ny, LR_TTEST_WELCH, 0.95, &r, &ignored))
    return LR_OK;
  o->p = r.p;
  int differs = r.p < ALPHA;
  int met = o->test == T_SAME ? !differs : differs && (o->test == T_ABOVE ? r.diff > 0 : r.diff < 0);
  o->verdict = met ? "met" : "missed";
  return LR_OK;
}

static void write_tsv(FILE *fp, const target_row *rows, size_t n)
{
  fputs("set\ttarget\tquantity\truns\ttest\tvalue\tn\tref_value\tref_n\tp\tverdict\n", fp);
  for (size_t i = 0; i < n; i++) {
    const target_row *o = &rows[i];
    fprintf(fp, "%s\t%s\t%s\t%s\t%s\t%.12g\t%zu\t%.12g\t%zu\t%.6g\t%s\n", o->set, o->target,
            o->quantity ? o->quantity : "count", run_names[o->runs], test_names[o->test], tested_value(o), o->n,
            o->ref_value, o->ref_n, o->p, o->verdict);
  }
}

/* The target in words: "in [60, 110]", "$\\ge$ 0.7", "1/2", "$>$ wt stable: mean +- sd (n)". */
static void tex_reference(FILE *fp, const target_row *o, const lr_group_source *g)
{
  if (o->test == T_RANGE) {
    if (isfinite(o->lo) && isfinite(o->hi))
      fprintf(fp, "in [%g, %g]", o->lo, o->hi);
    else
      fprintf(fp, isfinite(o->lo) ? "$\\ge$ %g" : "$\\le$ %g", isfinite(o->lo) ? o->lo : o->hi);
    return;
  }
  if (o->test == T_BALANCED)
    fputs("1/2", fp);
  else
    fprintf(fp, "%s ", o->test == T_SAME ? "=" : o->test == T_ABOVE ? "$>$" : "$<$");
  if (o->test != T_BALANCED) {
    if (o->ref_k != o->set_k)
      lr_tex_text(fp, g[o->ref_k].name), fputc(' ', fp);
    lr_tex_text(fp, run_names[o->ref_runs]);
    fputs(": ", fp);
    lr_tex_mean_sd(fp, o->ref_value, o->ref_sd, o->ref_n);
  }
}

static void write_tex(FILE *fp, const target_row *rows, size_t n, const lr_group_source *g)
{
  lr_tex_begin(fp, 0);
  fputs("\\begin{table}[h]\n\\centering\n\\small\n\\setlength{\\tabcolsep}{3pt}\n"
        "\\caption{The targets of each parameter set (data/params/targets.tsv) on its sweep: the mean $\\pm$ sd "
        "($n$) over the runs named, the share of runs (count), or the ratio of two means; the target; the "
        "two-sided $p$ of the exact binomial test (balanced) or of Welch's t-test; met at $p \\ge 0.05$ for "
        "balanced and =, at $p < 0.05$ in the direction named for $>$ and $<$.}\n"
        "\\begin{tabular}{llllrl}\n\\toprule\nset & target & ours & target & $p$ & verdict \\\\\n\\midrule\n",
        fp);
  for (size_t i = 0; i < n; i++) {
    const target_row *o = &rows[i];
    if (i && strcmp(o->set, rows[i - 1].set))
      fputs("\\midrule\n", fp);
    lr_tex_text(fp, i && !strcmp(o->set, rows[i - 1].set) ? "" : o->set);
    fputs(" & ", fp);
    lr_tex_text(fp, o->target);
    fputs(" & ", fp);
    lr_tex_text(fp, run_names[o->runs]);
    fputs(": ", fp);
    if (!o->quantity)
      fprintf(fp, "%zu of %zu, ", o->n, o->ref_n), lr_tex_num(fp, o->value, "%.2f");
    else if (o->ratio)
      lr_tex_num(fp, tested_value(o), "%.3g");
    else
      lr_tex_mean_sd(fp, o->value, o->sd, o->n);
    fputs(" & ", fp);
    tex_reference(fp, o, g);
    fputs(" & ", fp);
    lr_tex_num(fp, o->p, "%.2g");
    fprintf(fp, " & %s \\\\\n", o->verdict);
  }
  fputs("\\bottomrule\n\\end{tabular}\n\\end{table}\n\\end{document}\n", fp);
}

int lr_targets_write(const char *targets, const lr_group_source *g, int ng, const char *out, lr_targets_tally *tally,
                     lr_error *err)
{
  lr_table *t = NULL, *sum[LR_GROUPS_MAX] = {NULL};
  target_row *rows = NULL;
  double *x = NULL, *y = NULL;
  size_t col[NCOL], nrows = 0, most = 0;
  memset(tally, 0, sizeof *tally);
  int st = ng < 1 || ng > LR_GROUPS_MAX ? lr_error_set(err, LR_EINVAL, "targets need 1 to %d sweeps", LR_GROUPS_MAX)
                                        : lr_table_read(targets, &t, err);
  for (int c = 0; c < NCOL && !st; c++)
    st = lr_table_column(t, columns[c], &col[c], err);
  for (int k = 0; k < ng && !st; k++) {
    char path[4200];
    snprintf(path, sizeof path, "%s/summary.tsv", g[k].sweepdir);
    if (!(st = lr_table_read(path, &sum[k], err)) && lr_table_nrows(sum[k]) > most)
      most = lr_table_nrows(sum[k]);
  }
  if (!st && (!(rows = calloc(lr_table_nrows(t) + 1, sizeof *rows)) || !(x = malloc((most + 1) * sizeof *x)) ||
              !(y = malloc((most + 1) * sizeof *y))))
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t r = 0; !st && r < lr_table_nrows(t); r++) {
    int got = parse_row(t, col, r, g, ng, &rows[nrows], err);
    if (got < 0)
      tally->skipped++;
    else if (got)
      st = got;
    else if (!(st = evaluate(&rows[nrows], sum, x, y, err))) {
      const char *v = rows[nrows++].verdict;
      tally->met += !strcmp(v, "met"), tally->missed += !strcmp(v, "missed"), tally->no_data += !strcmp(v, "no data");
    }
  }
  lr_atomic a, b;
  char tsv[4200], tex[4200];
  snprintf(tsv, sizeof tsv, "%s/targets.tsv", out);
  snprintf(tex, sizeof tex, "%s/targets.tex", out);
  if (!st && !(st = lr_atomic_open_pair(&a, tsv, &b, tex, err))) {
    write_tsv(a.fp, rows, nrows);
    write_tex(b.fp, rows, nrows, g);
    st = lr_atomic_commit_pair(&a, &b, err);
  }
  for (int k = 0; k < ng; k++)
    lr_table_free(sum[k]);
  lr_table_free(t);
  free(rows), free(x), free(y);
  return st;
}
