/* A sweep's report: a table of ODR against SDR and three figures, from DIR/summary.tsv and the
   run files. */
#include "report/sweepreport.h"

#include "io/atomic.h"
#include "io/format.h"
#include "runio/runread.h"
#include "io/table.h"
#include "report/latex.h"
#include "report/plot.h"
#include "report/snapshot.h"
#include "stats/describe.h"
#include "stats/fraction.h"
#include "stats/ttest.h"

#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *const modes[2] = {"ODR", "SDR"};
static const struct {
  const char *col, *label, *unit;
} quantities[] = {{"v_mean", "velocity", "um/h"},
                  {"tau_min", "tau", "min"},
                  {"tau_r2", "$R^2$ of the Maxwell fit", "-"},
                  {"elongation", "elongation", "-"},
                  {"rearrangement_share", "rearrangements' share of the strain rate", "-"}};
enum { NQ = 5 };

/* The summary table's columns that the report reads. */
typedef struct {
  lr_table *t;
  size_t run_id, status, mode, q[NQ];
} summary;

static int read_summary(const char *dir, summary *s, lr_error *err)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/summary.tsv", dir);
  int st = lr_table_read(path, &s->t, err);
  if (st)
    return st;
  if (lr_table_column(s->t, "run_id", &s->run_id, err) || lr_table_column(s->t, "status", &s->status, err) ||
      lr_table_column(s->t, "mode", &s->mode, err))
    return LR_EINVAL;
  for (int q = 0; q < NQ; q++)
    if (lr_table_column(s->t, quantities[q].col, &s->q[q], err))
      return LR_EINVAL;
  return LR_OK;
}

/* The finite values of quantity q over the ok runs of mode m. */
static size_t values(const summary *s, int q, const char *m, double *x)
{
  size_t n = 0;
  for (size_t r = 0; r < lr_table_nrows(s->t); r++) {
    double v;
    if (strcmp(lr_table_cell(s->t, r, s->status), "ok") || strcmp(lr_table_cell(s->t, r, s->mode), m))
      continue;
    if (lr_table_number(s->t, r, s->q[q], &v, NULL) == LR_OK)
      x[n++] = v;
  }
  return n;
}

/* The first ok run of mode m ("" when none). */
static const char *first_run(const summary *s, const char *m)
{
  for (size_t r = 0; r < lr_table_nrows(s->t); r++)
    if (!strcmp(lr_table_cell(s->t, r, s->status), "ok") && !strcmp(lr_table_cell(s->t, r, s->mode), m))
      return lr_table_cell(s->t, r, s->run_id);
  return "";
}

/* A comparison's verdict at the 5% level. */
static const char *verdict(double p)
{
  return isnan(p) ? "no test" : p < 0.05 ? "differs (p < 0.05)" : "consistent";
}

/* A number as the table prints it: 3 significant digits, "-" for NaN. */
static void num(FILE *fp, double v)
{
  if (isnan(v))
    fputs("-", fp);
  else
    fprintf(fp, "%.3g", v);
}

/* A LaTeX cell "$mean \pm sd$ (n)". */
static void tex_mean_sd(FILE *fp, double mean, double sd, double n)
{
  fputc('$', fp);
  num(fp, mean);
  fputs(" \\pm ", fp);
  num(fp, sd);
  fprintf(fp, "$ (%.0f)", n);
}

/* The rows of the quantities: ODR against SDR, Welch's test (x: two arrays of room for every run). */
static void quantity_rows(const summary *s, double *const x[2], FILE *tsv, FILE *tex)
{
  for (int q = 0; q < NQ; q++) {
    size_t n[2] = {values(s, q, modes[0], x[0]), values(s, q, modes[1], x[1])};
    double mean[2], sd[2];
    for (int m = 0; m < 2; m++)
      mean[m] = n[m] ? lr_describe_mean(x[m], n[m]) : NAN, sd[m] = lr_describe_sd(x[m], n[m]);
    lr_ttest_result t = {.p = NAN};
    if (n[0] >= 2 && n[1] >= 2 && lr_ttest_samples(x[0], n[0], x[1], n[1], LR_TTEST_WELCH, 0.95, &t, NULL))
      t.p = NAN;
    fprintf(tsv, "%s\t%s", quantities[q].col, quantities[q].unit);
    for (int m = 0; m < 2; m++)
      lr_fprint_fields(tsv, (double[3]){mean[m], sd[m], (double)n[m]}, 3);
    fputs("\twelch\t", tsv);
    lr_fprint_num(tsv, t.p);
    fputc('\n', tsv);
    fprintf(tex, "%s & %s", quantities[q].label, quantities[q].unit);
    for (int m = 0; m < 2; m++) {
      fputs(" & ", tex);
      tex_mean_sd(tex, mean[m], sd[m], (double)n[m]);
    }
    fputs(" & ", tex);
    num(tex, t.p);
    fputs(" \\\\\n", tex);
  }
}

/* The ODR share among the ok runs, with its sd, Wilson interval and the binomial test of 1/2. */
static void share_row(const summary *s, FILE *tsv, FILE *tex, lr_sweep_report *rep)
{
  size_t nr = lr_table_nrows(s->t);
  unsigned long k = 0, total = 0;
  for (size_t r = 0; r < nr; r++)
    if (!strcmp(lr_table_cell(s->t, r, s->status), "ok"))
      total++, k += !strcmp(lr_table_cell(s->t, r, s->mode), "ODR");
  lr_fraction_result f = {0};
  if (total == 0 || lr_fraction(k, total, 0.95, 0.5, &f, NULL))
    f.fraction = f.sd = f.wilson_low = f.wilson_high = f.p_binom = NAN;
  rep->runs = nr, rep->ok = total, rep->odr = k;
  fprintf(tsv, "ODR share\t-\t");
  double fv[3] = {f.fraction, f.sd, (double)total};
  for (int j = 0; j < 3; j++) {
    lr_fprint_num(tsv, fv[j]);
    fputc('\t', tsv);
  }
  fputs("NaN\tNaN\tNaN\tbinomial vs 1/2\t", tsv);
  lr_fprint_num(tsv, f.p_binom);
  fputc('\n', tsv);
  fprintf(tex, "\\midrule\nODR share & - & \\multicolumn{2}{c}{%lu of %lu: $", k, total);
  num(tex, f.fraction);
  fputs(" \\pm ", tex);
  num(tex, f.sd);
  fputs("$ [", tex);
  num(tex, f.wilson_low);
  fputs(", ", tex);
  num(tex, f.wilson_high);
  fputs("]} & ", tex);
  num(tex, f.p_binom);
  fputs(" (binomial) \\\\\n", tex);
}

static int write_table(const summary *s, const char *out, lr_sweep_report *rep, lr_error *err)
{
  size_t nr = lr_table_nrows(s->t);
  double *x[2] = {malloc((nr + 1) * sizeof(double)), malloc((nr + 1) * sizeof(double))};
  char tsv[4200], tex[4200];
  snprintf(tsv, sizeof tsv, "%s/sweep-table.tsv", out);
  snprintf(tex, sizeof tex, "%s/sweep-table.tex", out);
  lr_atomic a, b;
  int st = !x[0] || !x[1] ? lr_error_set(err, LR_ENOMEM, "out of memory") : LR_OK;
  if (!st)
    st = lr_atomic_open_pair(&a, tsv, &b, tex, err);
  if (st) {
    free(x[0]), free(x[1]);
    return st;
  }
  fputs("quantity\tunit\tODR_mean\tODR_sd\tODR_n\tSDR_mean\tSDR_sd\tSDR_n\ttest\tp\n", a.fp);
  lr_tex_begin(b.fp, 0);
  fputs("\\begin{table}[h]\n\\centering\n"
        "\\caption{Double rings of the sweep: ODR against SDR (mean $\\pm$ sd, $n$; Welch's t-test; "
        "the ODR share with its binomial sd and 95\\% Wilson interval).}\n"
        "\\begin{tabular}{llccc}\n\\toprule\nquantity & unit & ODR & SDR & $p$ (Welch) \\\\\n\\midrule\n",
        b.fp);
  quantity_rows(s, x, a.fp, b.fp);
  share_row(s, a.fp, b.fp, rep);
  fputs("\\bottomrule\n\\end{tabular}\n\\end{table}\n\\end{document}\n", b.fp);
  free(x[0]), free(x[1]);
  return lr_atomic_commit_pair(&a, &b, err);
}

/* A growing text buffer for a figure's data. */
typedef struct {
  char *text;
  size_t len;
  FILE *fp;
} buffer;

static int buffer_open(buffer *b, lr_error *err)
{
  b->text = NULL, b->len = 0;
  b->fp = open_memstream(&b->text, &b->len);
  return b->fp ? LR_OK : lr_error_set(err, LR_ENOMEM, "out of memory");
}

static void buffer_close(buffer *b)
{
  fclose(b->fp);
  b->fp = NULL;
}

/* tau of every ok run by mode, with each mode's mean and sd (the paper's Fig. 2H). */
static int figure_tau(const summary *s, const char *out, lr_error *err)
{
  buffer d;
  if (buffer_open(&d, err))
    return LR_ENOMEM;
  size_t nr = lr_table_nrows(s->t);
  double *x = malloc((nr + 1) * sizeof *x);
  fputs("# mode_index mode tau_min (one ok run per row), then mode_index mean sd n\n", d.fp);
  size_t total = 0;
  for (int m = 0; m < 2 && x; m++) {
    size_t n = values(s, 1, modes[m], x);
    for (size_t i = 0; i < n; i++)
      fprintf(d.fp, "%d %s %.10g\n", m, modes[m], x[i]);
    total += n;
  }
  fputs("\n\n", d.fp);
  for (int m = 0; m < 2 && x; m++) {
    size_t n = values(s, 1, modes[m], x);
    fprintf(d.fp, "%d %.10g %.10g %zu\n", m, n ? lr_describe_mean(x, n) : NAN, lr_describe_sd(x, n), n);
  }
  buffer_close(&d);
  free(x);
  static const char script[] =
      "# tau by flow mode: each run (points) and the mean +- sd of each mode\n"
      "set terminal pngcairo size 600,450 font ',11'\nset output 'tau-by-mode.png'\n"
      "set xrange [-0.6:1.6]\nset xtics ('ODR' 0, 'SDR' 1)\nset ylabel 'tau (min)'\nset xlabel 'flow mode'\n"
      "set key top right\nset yrange [0:*]\n"
      "plot 'tau-by-mode.dat' index 0 using ($1 + 0.15 * (rand(0) - 0.5)):3 with points pt 7 ps 0.8 "
      "title 'runs', \\\n     '' index 1 using 1:2:3 with yerrorbars lw 2 pt 5 ps 1.5 title 'mean +- sd'\n";
  static const char empty[] = /* gnuplot cannot autoscale a plot without points */
      "# tau by flow mode: no ODR or SDR run has a tau\n"
      "set terminal pngcairo size 600,450 font ',11'\nset output 'tau-by-mode.png'\n"
      "set xrange [-0.6:1.6]\nset xtics ('ODR' 0, 'SDR' 1)\nset ylabel 'tau (min)'\nset xlabel 'flow mode'\n"
      "set yrange [0:1]\nset title 'no ODR or SDR run has a tau'\nplot NaN notitle\n";
  int st = x ? lr_plot_write(out, "tau-by-mode", d.text, total ? script : empty, err)
             : lr_error_set(err, LR_ENOMEM, "out of memory");
  free(d.text);
  return st;
}

/* Both rings' angular velocity over time in the first ODR and the first SDR run (Fig. 1C); the
   first oscillating, then unstable run stands in for a mode without a run (ShIIB, Fig. 4I). */
static int figure_omega(const summary *s, const char *sweepdir, const char *out, lr_error *err)
{
  static const char *const others[2] = {"oscillating", "unstable"};
  buffer d;
  if (buffer_open(&d, err))
    return LR_ENOMEM;
  int st = LR_OK, next = 0; /* the next of others to try */
  char title[2][64] = {"", ""}, what[2][64] = {"", ""};
  const char *shown[2];
  for (int m = 0; m < 2 && !st; m++) {
    const char *id = first_run(s, shown[m] = modes[m]);
    while (!*id && next < 2)
      id = first_run(s, shown[m] = others[next++]);
    if (!*id)
      shown[m] = modes[m];
    fprintf(d.fp, "# %s run %s: t_h omega1 omega2 (rad/h)\n", shown[m], *id ? id : "(none)");
    if (*id) {
      char path[4200];
      lr_run run;
      snprintf(path, sizeof path, "%s/runs/%s.h5", sweepdir, id);
      if (!(st = lr_run_read(path, &run, err))) {
        for (int f = 0; f < run.nf && run.nr >= 2; f++)
          fprintf(d.fp, "%.6g %.8g %.8g\n", run.time[f], run.omega[(size_t)f * run.nr],
                  run.omega[(size_t)f * run.nr + 1]);
        lr_run_free(&run);
      }
      snprintf(title[m], sizeof title[m], "%s (run %s)", shown[m], id);
      snprintf(what[m], sizeof what[m], "%san %s run (%s)", m && *what[0] ? " and " : "", shown[m], id);
    } else
      fputs("NaN NaN NaN\n", d.fp);
    fputs("\n\n", d.fp);
  }
  buffer_close(&d);
  char script[2048], panel[2][512];
  for (int m = 0; m < 2; m++) /* a mode without a run gets an empty panel that says so */
    if (*title[m])
      snprintf(panel[m], sizeof panel[m], "set title '%s'\nset autoscale x\nplot 'omega-over-time.dat' index %d "
               "using 1:2 with lines lw 2 title 'ring 1', '' index %d using 1:3 with lines lw 2 title 'ring 2'\n",
               title[m], m, m);
    else
      snprintf(panel[m], sizeof panel[m], "set title '%s: no run of this mode'\nset xrange [0:1]\n"
               "plot NaN notitle\n", modes[m]);
  snprintf(script, sizeof script,
           "# angular velocity of both rings over time: %s%s\n"
           "set terminal pngcairo size 900,420 font ',11'\nset output 'omega-over-time.png'\n"
           "set multiplot layout 1,2\nset xlabel 't (h)'\nset ylabel 'angular velocity (rad/h)'\n"
           "set key bottom right\nset yrange [-0.4:0.4]\nset grid\n%s%sunset multiplot\n",
           *what[0] || *what[1] ? what[0] : "no run", what[1], panel[0], panel[1]);
  if (!st)
    st = lr_plot_write(out, "omega-over-time", d.text, script, err);
  free(d.text);
  return st;
}

/* eps_cell_dev against epsdot_r_dev, component by component, of the first ODR run, with the
   fitted tau as a line (Fig. 2G). */
static int figure_maxwell(const summary *s, const char *sweepdir, const char *out, lr_error *err)
{
  const char *id = first_run(s, modes[0]);
  if (!*id)
    id = first_run(s, modes[1]);
  if (!*id)
    return LR_OK; /* no run of either mode: nothing to draw */
  char path[4200];
  snprintf(path, sizeof path, "%s/runs/%s.h5", sweepdir, id);
  double *rows, tau = NAN;
  int n;
  int st = lr_run_read_fields(path, &rows, &n, err);
  if (st)
    return st;
  for (size_t r = 0; r < lr_table_nrows(s->t); r++)
    if (!strcmp(lr_table_cell(s->t, r, s->run_id), id) &&
        lr_table_number(s->t, r, s->q[1], &tau, NULL) != LR_OK)
      tau = NAN;
  buffer d;
  if (buffer_open(&d, err)) {
    free(rows);
    return LR_ENOMEM;
  }
  static const char *const comp[3] = {"xx", "yy", "xy"};
  fprintf(d.fp, "# run %s: epsdot_r_dev (1/h) eps_cell_dev, one block per component xx, yy, xy; tau %.6g min\n", id,
          tau);
  for (int c = 0; c < 3; c++) {
    fprintf(d.fp, "# %s\n", comp[c]);
    for (int i = 0; i < n; i++)
      if ((int)rows[7 * i + 2] == c)
        fprintf(d.fp, "%.8g %.8g\n", rows[7 * i + 4], rows[7 * i + 3]);
    fputs("\n\n", d.fp);
  }
  buffer_close(&d);
  free(rows);
  char script[2048];
  snprintf(script, sizeof script,
           "# the Maxwell relation eps_cell_dev = tau epsdot_r_dev over the sample points of run %s\n"
           "set terminal pngcairo size 600,500 font ',11'\nset output 'maxwell.png'\n"
           "set termoption noenhanced\nset xlabel 'rearrangement rate epsdot_r_dev (1/h)'\n"
           "set ylabel 'cell strain eps_cell_dev'\n"
           "set key top left\nset grid\ntau_h = %.10g / 60.0\n"
           "plot 'maxwell.dat' index 0 with points pt 7 title 'xx', '' index 1 with points pt 5 title 'yy', "
           "'' index 2 with points pt 9 title 'xy', "
           "tau_h * x with lines lw 2 title sprintf('tau = %%.0f min', tau_h * 60)\n",
           id, isnan(tau) ? 0 : tau);
  st = lr_plot_write(out, "maxwell", d.text, script, err);
  free(d.text);
  return st;
}

/* The tissue of the first SDR run (the contact in simple shear), else of the first ODR, oscillating
   or unstable run. */
static int figure_snapshot(const summary *s, const char *sweepdir, const char *out, lr_error *err)
{
  static const char *const order[4] = {"SDR", "ODR", "oscillating", "unstable"};
  const char *id = "";
  for (int k = 0; k < 4 && !*id; k++)
    id = first_run(s, order[k]);
  if (!*id)
    return LR_OK;
  char path[4200];
  snprintf(path, sizeof path, "%s/runs/%s.h5", sweepdir, id);
  return lr_snapshot_write(path, out, "snapshot", 2, err);
}

int lr_sweep_report_write(const char *sweepdir, const char *out, lr_sweep_report *rep, lr_error *err)
{
  memset(rep, 0, sizeof *rep);
  summary s = {0};
  int st = read_summary(sweepdir, &s, err);
  if (!st)
    st = write_table(&s, out, rep, err);
  if (!st)
    st = figure_tau(&s, out, err);
  if (!st)
    st = figure_omega(&s, sweepdir, out, err);
  if (!st)
    st = figure_maxwell(&s, sweepdir, out, err);
  if (!st)
    st = figure_snapshot(&s, sweepdir, out, err);
  lr_table_free(s.t);
  return st;
}

/* The finite values of quantity q over the ok runs of group g (ODR, SDR or ODR+SDR). */
static size_t group_values(const summary *s, int q, const char *g, double *x)
{
  if (strcmp(g, "ODR+SDR"))
    return values(s, q, g, x);
  size_t n = values(s, q, "ODR", x);
  return n + values(s, q, "SDR", x + n);
}

/* Ours against a count of data/paper/fractions.tsv (NULL when absent): ODR among the stable runs
   (id SLUG_odr) and stable among all runs (id SLUG_unstable, counted the other way), by Fisher's
   exact test. SLUG is the condition in lower case with '_' for ' '. */
static int fraction_rows(const summary *s, const lr_table *f, const char *condition, FILE *tsv, FILE *tex,
                         lr_error *err)
{
  size_t cid, ck, cn;
  if (!f)
    return LR_OK;
  if (lr_table_column(f, "id", &cid, err) || lr_table_column(f, "k", &ck, err) || lr_table_column(f, "n", &cn, err))
    return LR_EINVAL;
  char slug[64];
  size_t len = 0;
  for (const char *c = condition; *c && len + 1 < sizeof slug; c++)
    slug[len++] = *c == ' ' ? '_' : (char)tolower((unsigned char)*c);
  slug[len] = '\0';
  unsigned long odr = 0, stable = 0, total = 0;
  for (size_t r = 0; r < lr_table_nrows(s->t); r++) {
    if (strcmp(lr_table_cell(s->t, r, s->status), "ok"))
      continue;
    const char *m = lr_table_cell(s->t, r, s->mode);
    total++, stable += !strcmp(m, "ODR") || !strcmp(m, "SDR"), odr += !strcmp(m, "ODR");
  }
  static const char *const suffix[2] = {"_odr", "_unstable"}, *const what[2] = {"ODR share", "stable share"};
  for (int k = 0; k < 2; k++)
    for (size_t r = 0; r < lr_table_nrows(f); r++) {
      char id[80];
      snprintf(id, sizeof id, "%s%s", slug, suffix[k]);
      if (strcmp(lr_table_cell(f, r, cid), id))
        continue;
      double kp, np;
      if (lr_table_number(f, r, ck, &kp, err) || lr_table_number(f, r, cn, &np, err))
        return LR_EINVAL;
      if (k == 1)
        kp = np - kp; /* stable = all - unstable */
      unsigned long ko = k ? stable : odr, no = k ? total : stable;
      lr_fraction_comparison fc = {.p_fisher = NAN};
      if (no == 0 || lr_fraction_compare(ko, no, (unsigned long)kp, (unsigned long)np, 0.95, &fc, NULL))
        fc.p_fisher = NAN;
      double fo = no ? (double)ko / no : NAN, fp = np > 0 ? kp / np : NAN;
      fprintf(tsv, "%s\t%s\t%s", condition, k ? "stable_share" : "odr_share", k ? "all" : "ODR+SDR");
      lr_fprint_fields(tsv, (double[7]){fo, sqrt(fo * (1 - fo) / no), (double)no, fp, sqrt(fp * (1 - fp) / np), np,
                                        fo - fp}, 7);
      fprintf(tsv, "\tfisher\t");
      lr_fprint_num(tsv, fc.p_fisher);
      fprintf(tsv, "\t%s\n", verdict(fc.p_fisher));
      fprintf(tex, "%s & %s & %s & %lu of %lu & %.0f of %.0f & ", condition, what[k], k ? "all" : "ODR+SDR", ko, no,
              kp, np);
      num(tex, fc.p_fisher);
      fprintf(tex, " (Fisher) & %s \\\\\n", verdict(fc.p_fisher));
    }
  return LR_OK;
}

/* The paper's summaries (data/paper/groups.tsv) and the columns read from them. */
typedef struct {
  lr_table *t;
  size_t quantity, condition, group, mean, sd, n;
  const char *path;
} paper_groups;

/* Rows of condition's velocity, tau and elongation summaries against the sweep's runs of the
   same mode (x: room for every run); *found says whether the condition has any. */
static int summary_rows(const summary *s, const paper_groups *g, const char *condition, double *x, FILE *tsv,
                        FILE *tex, int *found, lr_error *err)
{
  static const char *const names[NQ] = {"velocity", "tau", "-", "elongation"}; /* groups.tsv's quantities */
  *found = 0;
  for (size_t r = 0; r < lr_table_nrows(g->t); r++) {
    if (strcmp(lr_table_cell(g->t, r, g->condition), condition))
      continue;
    int q = 0;
    while (q < NQ && strcmp(names[q], lr_table_cell(g->t, r, g->quantity)))
      q++;
    const char *grp = lr_table_cell(g->t, r, g->group);
    if (q == NQ || (strcmp(grp, "ODR") && strcmp(grp, "SDR") && strcmp(grp, "ODR+SDR")))
      continue;
    *found = 1;
    lr_summary theirs;
    if (lr_table_number(g->t, r, g->mean, &theirs.mean, err) || lr_table_number(g->t, r, g->sd, &theirs.sd, err) ||
        lr_table_number(g->t, r, g->n, &theirs.n, err))
      return LR_EINVAL;
    size_t n = group_values(s, q, grp, x);
    lr_summary ours = {n ? lr_describe_mean(x, n) : NAN, lr_describe_sd(x, n), (double)n};
    lr_ttest_result t = {.p = NAN};
    if (n < 2 || lr_ttest_summary(&ours, &theirs, LR_TTEST_WELCH, 0.95, &t, NULL))
      t.p = NAN;
    fprintf(tsv, "%s\t%s\t%s", condition, quantities[q].col, grp);
    double v[7] = {ours.mean, ours.sd, ours.n, theirs.mean, theirs.sd, theirs.n, ours.mean - theirs.mean};
    lr_fprint_fields(tsv, v, 7);
    fputs("\twelch\t", tsv);
    lr_fprint_num(tsv, t.p);
    fprintf(tsv, "\t%s\n", verdict(t.p));
    fprintf(tex, "%s & %s (%s) & %s & ", condition, quantities[q].label, quantities[q].unit, grp);
    tex_mean_sd(tex, ours.mean, ours.sd, ours.n);
    fputs(" & ", tex);
    tex_mean_sd(tex, theirs.mean, theirs.sd, theirs.n);
    fputs(" & ", tex);
    num(tex, t.p);
    fprintf(tex, " (Welch) & %s \\\\\n", verdict(t.p));
  }
  return LR_OK;
}

/* Reads datadir's groups.tsv (required) and fractions.tsv (when there). */
static int read_paper(const char *datadir, char *path, size_t len, paper_groups *g, lr_table **fr, lr_error *err)
{
  snprintf(path, len, "%s/fractions.tsv", datadir);
  if (access(path, R_OK) == 0 && lr_table_read(path, fr, err))
    return LR_EINVAL;
  snprintf(path, len, "%s/groups.tsv", datadir);
  g->path = path;
  int st = lr_table_read(path, &g->t, err);
  if (!st &&
      (lr_table_column(g->t, "quantity", &g->quantity, err) ||
       lr_table_column(g->t, "condition", &g->condition, err) ||
       lr_table_column(g->t, "group", &g->group, err) || lr_table_column(g->t, "mean", &g->mean, err) ||
       lr_table_column(g->t, "sd", &g->sd, err) || lr_table_column(g->t, "n", &g->n, err)))
    st = LR_EINVAL;
  return st;
}

int lr_sweep_report_compare(const char *sweepdir, const char *datadir, const char *const *conditions, int nc,
                            const char *out, lr_error *err)
{
  summary s = {0};
  paper_groups g = {0};
  lr_table *fr = NULL; /* the mode counts, when the data directory has them */
  char path[4200], tsv[4200], tex[4200];
  int st = read_summary(sweepdir, &s, err);
  if (!st)
    st = read_paper(datadir, path, sizeof path, &g, &fr, err);
  double *x = st ? NULL : malloc((lr_table_nrows(s.t) + 1) * sizeof *x);
  lr_atomic a, b;
  snprintf(tsv, sizeof tsv, "%s/sweep-vs-paper.tsv", out);
  snprintf(tex, sizeof tex, "%s/sweep-vs-paper.tex", out);
  if (!st && !x)
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  if (!st)
    st = lr_atomic_open_pair(&a, tsv, &b, tex, err);
  if (st) {
    free(x), lr_table_free(g.t), lr_table_free(fr), lr_table_free(s.t);
    return st;
  }
  fputs("condition\tquantity\tgroup\tours_mean\tours_sd\tours_n\t"
        "paper_mean\tpaper_sd\tpaper_n\tdiff\ttest\tp\tverdict\n",
        a.fp);
  lr_tex_begin(b.fp, 0);
  fputs("\\begin{table}[h]\n\\centering\n"
        "\\caption{The sweep's runs against the paper's (mean $\\pm$ sd, $n$; Welch's t-test from the two "
        "summaries; the mode shares by Fisher's exact test; a verdict at the 5\\% level).}\n"
        "\\begin{tabular}{lllcccl}\n\\toprule\n"
        "paper & quantity & mode & this sweep & paper & $p$ & verdict \\\\\n\\midrule\n", b.fp);
  for (int k = 0; k < nc && !st; k++) {
    int found;
    st = summary_rows(&s, &g, conditions[k], x, a.fp, b.fp, &found, err);
    if (!st)
      st = fraction_rows(&s, fr, conditions[k], a.fp, b.fp, err);
    if (!st && !found)
      st = lr_error_set(err, LR_EINVAL, "%s: no velocity, tau or elongation row of condition '%s'", g.path,
                        conditions[k]);
  }
  fputs("\\bottomrule\n\\end{tabular}\n\\end{table}\n\\end{document}\n", b.fp);
  free(x), lr_table_free(g.t), lr_table_free(fr), lr_table_free(s.t);
  if (st) {
    lr_atomic_abort(&a), lr_atomic_abort(&b);
    return st;
  }
  return lr_atomic_commit_pair(&a, &b, err);
}

const char *const lr_sweep_report_figures[] = {"tau-by-mode", "omega-over-time", "maxwell", "snapshot", NULL};
