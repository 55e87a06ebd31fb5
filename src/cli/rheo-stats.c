/* rheo-stats: the statistics the paper uses (descriptives, t-tests, ANOVA, bootstrap, fractions,
   pooling, p-value adjustment) over CSV/TSV tables; TSV on standard output. */
#include "config.h"

#include "cli/common.h"
#include "io/columns.h"
#include "io/format.h"
#include "io/table.h"
#include "stats/adjust.h"
#include "stats/anova.h"
#include "stats/bootstrap.h"
#include "stats/describe.h"
#include "stats/fraction.h"
#include "stats/pool.h"
#include "stats/ttest.h"

#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *prog = "rheo-stats";

static void usage(FILE *fp)
{
  fprintf(fp,
    "Usage: rheo-stats COMMAND [ARGS] [OPTIONS]\n"
    "Statistics over CSV or TSV tables with a header row; results as TSV on standard output.\n"
    "\n"
    "Commands:\n"
    "  describe  FILE --value COL [--by COL]\n"
    "            -> group n mean sd sem median min max\n"
    "  ttest     FILE --value COL --by COL [--groups A,B] [--welch|--student|--paired]\n"
    "  ttest     --summary MEAN,SD,N MEAN,SD,N [--welch|--student]\n"
    "            -> test n1 mean1 sd1 n2 mean2 sd2 t df p diff ci_low ci_high g\n"
    "            Welch is the default (as in R); two-sided p; diff = mean1 - mean2 with its CI;\n"
    "            g is Hedges' g (pooled sd, exact small-sample correction). --paired pairs the\n"
    "            rows of the two groups in file order.\n"
    "  anova     FILE --value COL --by COL [--welch]\n"
    "            -> test F df1 df2 p   (classic one-way F test, or Welch's test)\n"
    "  bootstrap FILE --value COL [--by COL --groups A[,B]] --stat mean|median|sd|diff\n"
    "            [--method percentile|basic|bca] [--level 0.95] [--reps N] [--seed S]\n"
    "            -> stat estimate ci_low ci_high level method reps seed\n"
    "            diff is mean(A) - mean(B), each group resampled on its own.\n"
    "  fraction  K N [--level 0.95] [--p0 0.5]\n"
    "            -> k n fraction sd wilson_low wilson_high cp_low cp_high p_binom\n"
    "            sd = sqrt(p(1-p)/n) (the paper's +-); p_binom: exact two-sided test of p = p0.\n"
    "  fraction  FILE --value COL --count LEVEL [--by COL] [--level 0.95] [--p0 0.5]\n"
    "            -> group k n fraction ... as above: k rows whose COL is LEVEL of the n with a\n"
    "            value (not empty, -, NA or NaN), e.g. --value mode --count ODR on a sweep table\n"
    "  fraction  K1 N1 K2 N2 [--level 0.95]\n"
    "            -> k1 n1 fraction1 k2 n2 fraction2 diff ci_low ci_high chisq p_chisq p_fisher\n"
    "            diff = fraction1 - fraction2 with its interval and the chi-square test, both\n"
    "            with Yates' correction (R prop.test); p_fisher: Fisher's exact test (R\n"
    "            fisher.test), two-sided.\n"
    "  pool      MEAN,SD,N MEAN,SD,N ...\n"
    "            -> n mean sd   (exact summary of the union of the groups)\n"
    "  adjust    FILE --p COL [--method holm|bh]\n"
    "            -> the table with an added column p_holm or p_bh\n"
    "\n"
    "Options:\n"
    "  --value COL     column of values          --by COL[,COL]  column(s) of group labels\n"
    "  --where COL=V   use only the rows whose COL is V (repeatable; all must hold)\n"
    "  --groups A,B    groups to use, in order   --level X       confidence level (0.95)\n"
    "  --reps N        bootstrap resamples (10000)  --seed S     generator seed (1)\n"
    "  --help          this text                 --version       the version\n"
    "\n"
    "Exit status: 0 success, 1 bad input data, 2 usage error, 3 file not readable.\n");
}

typedef struct {
  const char *value, *by, *groups, *pcol, *stat, *method;
  lr_ttest_kind kind;
  int welch, summary;
  double level, p0;
  unsigned long reps, seed;
  int npos;
  char **pos;
  int nwhere;
  const char *where[8]; /* COL=VALUE row filters */
  const char *count;    /* fraction FILE: the level counted */
} opts;

/* Reads file and keeps the rows every --where allows. */
static int load_table(const char *file, const opts *o, lr_table **t, lr_error *err)
{
  int rst = lr_table_read(file, t, err);
  if (rst)
    return rst;
  for (int k = 0; k < o->nwhere; k++) {
    const char *eq = strchr(o->where[k], '=');
    char col[256];
    if (!eq || eq == o->where[k] || (size_t)(eq - o->where[k]) >= sizeof col)
      return lr_error_set(err, LR_EUSAGE, "option --where: '%s' is not COL=VALUE", o->where[k]);
    snprintf(col, sizeof col, "%.*s", (int)(eq - o->where[k]), o->where[k]);
    if (lr_table_keep(*t, col, eq + 1, err))
      return LR_EINVAL;
    if (lr_table_nrows(*t) == 0)
      return lr_error_set(err, LR_EINVAL, "%s: no row has %s", file, o->where[k]);
  }
  return LR_OK;
}

static int load_groups(const char *file, const opts *o, lr_table **t, lr_groups *gs, lr_error *err)
{
  if (!o->value)
    return lr_error_set(err, LR_EUSAGE, "option --value COL is required");
  int st = load_table(file, o, t, err);
  if (st)
    return st;
  st = lr_columns_groups(*t, o->value, o->by, gs, err);
  if (!st && gs->missing)
    fprintf(stderr, "%s: %s: %zu row(s) with a missing %s (NaN or NA) left out, the first at line %zu\n",
            prog, file, gs->missing, o->value, gs->missing_line);
  return st;
}

/* Picks the groups named in --groups (or all of them) and checks how many there must be. */
static int pick(const lr_table *t, const lr_groups *gs, const opts *o, int min, int max,
                const lr_group **out, int *n, lr_error *err)
{
  if (o->groups) {
    char *buf;
    const char *names[8];
    int k = lr_cli_split_names(o->groups, &buf, names, 8);
    if (k < 0) {
      free(buf);
      return lr_error_set(err, LR_EINVAL, "option --groups: '%s' is not A[,B]", o->groups);
    }
    for (int i = 0; i < k; i++) {
      out[i] = lr_groups_find(gs, names[i]);
      if (!out[i]) {
        lr_error_set(err, LR_EINVAL, "%s: column '%s' has no group '%s'", lr_table_name(t),
                     o->by ? o->by : "(none)", names[i]);
        free(buf);
        return LR_EINVAL;
      }
    }
    free(buf);
    *n = k;
  } else {
    *n = (int)gs->k;
    for (int i = 0; i < *n && i < max; i++)
      out[i] = &gs->g[i];
  }
  if (*n < min || *n > max)
    return lr_error_set(err, LR_EINVAL, "%s: %d group(s) in column '%s'; this needs %d%s%d%s",
                        lr_table_name(t), *n, o->by ? o->by : "(none)", min,
                        max > min ? " to " : "", max, o->groups ? "" : " (choose with --groups)");
  for (int i = 0; i < *n; i++)
    if (out[i]->n < 2)
      return lr_error_set(err, LR_EINVAL, "%s: column '%s': group '%s' has a single member",
                          lr_table_name(t), o->by ? o->by : o->value, out[i]->name);
  return LR_OK;
}

static void print_ttest(const lr_ttest_result *r)
{
  puts("test\tn1\tmean1\tsd1\tn2\tmean2\tsd2\tt\tdf\tp\tdiff\tci_low\tci_high\tg");
  double v[] = {r->a.n, r->a.mean, r->a.sd, r->b.n, r->b.mean, r->b.sd, r->t, r->df,
                r->p,   r->diff,   r->ci_low, r->ci_high, r->g};
  lr_fprint_row(stdout, lr_ttest_name(r->kind), v, 13);
}

static int cmd_describe(const opts *o, lr_error *err)
{
  if (o->npos != 1)
    return lr_error_set(err, LR_EUSAGE, "describe needs one FILE");
  lr_table *t = NULL;
  lr_groups gs = {0};
  int st = load_groups(o->pos[0], o, &t, &gs, err);
  if (!st) {
    puts("group\tn\tmean\tsd\tsem\tmedian\tmin\tmax");
    for (size_t i = 0; i < gs.k && !st; i++) {
      lr_describe_result d;
      if ((st = lr_describe(gs.g[i].x, gs.g[i].n, &d)))
        lr_error_set(err, st, "out of memory");
      double v[] = {(double)d.n, d.mean, d.sd, d.sem, d.median, d.min, d.max};
      lr_fprint_row(stdout, gs.g[i].name, v, 7);
    }
  }
  lr_groups_free(&gs);
  lr_table_free(t);
  return st;
}

static int cmd_ttest(const opts *o, lr_error *err)
{
  lr_ttest_result r;
  if (o->summary) {
    lr_summary a, b;
    if (o->npos != 2)
      return lr_error_set(err, LR_EUSAGE, "ttest --summary needs two MEAN,SD,N arguments");
    int st = lr_cli_summary(o->pos[0], &a, err);
    if (!st)
      st = lr_cli_summary(o->pos[1], &b, err);
    if (!st)
      st = lr_ttest_summary(&a, &b, o->kind, o->level, &r, err);
    if (st)
      return st;
    print_ttest(&r);
    return LR_OK;
  }
  if (o->npos != 1)
    return lr_error_set(err, LR_EUSAGE, "ttest needs one FILE (or --summary A B)");
  if (!o->by)
    return lr_error_set(err, LR_EUSAGE, "option --by COL is required");
  lr_table *t = NULL;
  lr_groups gs = {0};
  const lr_group *g[2];
  int n;
  int st = load_groups(o->pos[0], o, &t, &gs, err);
  if (!st)
    st = pick(t, &gs, o, 2, 2, g, &n, err);
  if (!st)
    st = lr_ttest_samples(g[0]->x, g[0]->n, g[1]->x, g[1]->n, o->kind, o->level, &r, err);
  if (!st)
    print_ttest(&r);
  lr_groups_free(&gs);
  lr_table_free(t);
  return st;
}

static int cmd_anova(const opts *o, lr_error *err)
{
  if (o->npos != 1)
    return lr_error_set(err, LR_EUSAGE, "anova needs one FILE");
  if (!o->by)
    return lr_error_set(err, LR_EUSAGE, "option --by COL is required");
  lr_table *t = NULL;
  lr_groups gs = {0};
  int st = load_groups(o->pos[0], o, &t, &gs, err);
  const double **x = NULL;
  size_t *ns = NULL;
  if (!st) {
    x = malloc(gs.k * sizeof *x);
    ns = malloc(gs.k * sizeof *ns);
    if (!x || !ns)
      st = lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  for (size_t i = 0; !st && i < gs.k; i++) {
    if (gs.g[i].n < 2)
      st = lr_error_set(err, LR_EINVAL, "%s: column '%s': group '%s' has a single member",
                        lr_table_name(t), o->by, gs.g[i].name);
    x[i] = gs.g[i].x;
    ns[i] = gs.g[i].n;
  }
  lr_anova_result r;
  if (!st)
    st = lr_anova_oneway(x, ns, gs.k, o->welch, &r, err);
  if (!st) {
    puts("test\tF\tdf1\tdf2\tp");
    double v[] = {r.F, r.df1, r.df2, r.p};
    lr_fprint_row(stdout, r.welch ? "welch-anova" : "anova", v, 4);
  }
  free(x);
  free(ns);
  lr_groups_free(&gs);
  lr_table_free(t);
  return st;
}

static int parse_enum(const char *opt, const char *s, const char *const *names, int n, int *out,
                      lr_error *err)
{
  for (int i = 0; i < n; i++)
    if (strcmp(s, names[i]) == 0) {
      *out = i;
      return LR_OK;
    }
  return lr_error_set(err, LR_EUSAGE, "option %s: unknown value '%s'", opt, s);
}

static int cmd_bootstrap(const opts *o, lr_error *err)
{
  static const char *const stats[] = {"mean", "median", "sd", "diff"};
  static const char *const methods[] = {"percentile", "basic", "bca"};
  int stat = LR_BOOT_MEAN, method = LR_BOOT_PERCENTILE;
  if (o->npos != 1)
    return lr_error_set(err, LR_EUSAGE, "bootstrap needs one FILE");
  if (!o->stat)
    return lr_error_set(err, LR_EUSAGE, "option --stat mean|median|sd|diff is required");
  if (parse_enum("--stat", o->stat, stats, 4, &stat, err) ||
      (o->method && parse_enum("--method", o->method, methods, 3, &method, err)))
    return LR_EUSAGE;
  if ((o->by != NULL) != (o->groups != NULL))
    return lr_error_set(err, LR_EINVAL, "options --by and --groups go together");
  int need = stat == LR_BOOT_DIFF ? 2 : 1;
  if (stat == LR_BOOT_DIFF && !o->by)
    return lr_error_set(err, LR_EUSAGE, "--stat diff needs --by COL --groups A,B");
  lr_table *t = NULL;
  lr_groups gs = {0};
  const lr_group *g[2];
  int n;
  lr_boot_result r;
  int st = load_groups(o->pos[0], o, &t, &gs, err);
  if (!st)
    st = pick(t, &gs, o, need, need, g, &n, err);
  if (!st)
    st = lr_bootstrap(g[0]->x, g[0]->n, need == 2 ? g[1]->x : NULL, need == 2 ? g[1]->n : 0,
                      (lr_boot_stat)stat, (lr_boot_method)method, o->level, o->reps, o->seed, &r,
                      err);
  if (st && !strncmp(err->msg, "BCa:", 4)) { /* the way out, as an option */
    char msg[LR_ERRLEN];
    snprintf(msg, sizeof msg, "%s", err->msg);
    lr_error_set(err, st, "%.400s: use --method percentile", msg);
  }
  if (!st) {
    puts("stat\testimate\tci_low\tci_high\tlevel\tmethod\treps\tseed");
    printf("%s\t", stats[stat]);
    double v[] = {r.estimate, r.ci_low, r.ci_high, o->level};
    for (int i = 0; i < 4; i++) {
      lr_fprint_num(stdout, v[i]);
      putchar('\t');
    }
    printf("%s\t%lu\t%lu\n", methods[method], o->reps, o->seed);
  }
  lr_groups_free(&gs);
  lr_table_free(t);
  return st;
}

/* Two fractions: the difference with its interval, the chi-square and Fisher's test. */
static int fraction_compare(const opts *o, lr_error *err)
{
  unsigned long v[4];
  static const char *const names[4] = {"K1", "N1", "K2", "N2"};
  for (int i = 0; i < 4; i++)
    if (lr_cli_ulong(names[i], o->pos[i], &v[i], err))
      return LR_EUSAGE;
  lr_fraction_comparison r;
  int st = lr_fraction_compare(v[0], v[1], v[2], v[3], o->level, &r, err);
  if (st)
    return st;
  puts("k1\tn1\tfraction1\tk2\tn2\tfraction2\tdiff\tci_low\tci_high\tchisq\tp_chisq\tp_fisher");
  printf("%lu\t%lu\t", v[0], v[1]);
  lr_fprint_num(stdout, (double)v[0] / v[1]);
  printf("\t%lu\t%lu", v[2], v[3]);
  double x[] = {(double)v[2] / v[3], r.diff, r.ci_low, r.ci_high, r.chisq, r.p_chisq, r.p_fisher};
  lr_fprint_fields(stdout, x, 7);
  putchar('\n');
  return LR_OK;
}

static void fraction_row(const char *lead, unsigned long k, unsigned long n, const lr_fraction_result *r)
{
  if (lead)
    printf("%s\t", lead);
  printf("%lu\t%lu", k, n);
  double v[] = {r->fraction, r->sd, r->wilson_low, r->wilson_high, r->cp_low, r->cp_high, r->p_binom};
  lr_fprint_fields(stdout, v, 7);
  putchar('\n');
}

/* K and N counted in a table: the rows whose --value column is --count, of those with a value
   (not empty, -, NA or NaN), per group. */
static int fraction_table(const opts *o, lr_error *err)
{
  if (!o->value || !o->count)
    return lr_error_set(err, LR_EUSAGE, "fraction FILE needs --value COL --count LEVEL");
  lr_table *t;
  int st = load_table(o->pos[0], o, &t, err);
  size_t vc, bc[LR_COLUMNS_MAXBY], nby = 0, nr = t ? lr_table_nrows(t) : 0, ng = 0;
  if (!st && (lr_table_column(t, o->value, &vc, err) || lr_columns_by(t, o->by, bc, &nby, err)))
    st = LR_EINVAL;
  char **name = st ? NULL : calloc(nr + 1, sizeof *name);
  unsigned long *k = st ? NULL : calloc(nr + 1, sizeof *k), *n = st ? NULL : calloc(nr + 1, sizeof *n);
  if (!st && (!name || !k || !n))
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t r = 0; !st && r < nr; r++) {
    const char *cell = lr_table_cell(t, r, vc);
    char label[1024];
    if (!*cell || !strcmp(cell, "-") || !strcmp(cell, "NA") || !strcmp(cell, "NaN"))
      continue;
    if ((st = lr_columns_label(t, bc, nby, r, label, sizeof label, err)))
      break;
    size_t g = 0;
    while (g < ng && strcmp(name[g], label))
      g++;
    if (g == ng && !(name[ng++] = strdup(label))) {
      st = lr_error_set(err, LR_ENOMEM, "out of memory");
      break;
    }
    n[g]++, k[g] += !strcmp(cell, o->count);
  }
  if (!st && ng == 0)
    st = lr_error_set(err, LR_EINVAL, "%s: no row has a value in column '%s'", o->pos[0], o->value);
  lr_fraction_result *res = st ? NULL : calloc(ng, sizeof *res);
  if (!st && !res)
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t g = 0; !st && g < ng; g++)
    st = lr_fraction(k[g], n[g], o->level, o->p0, &res[g], err);
  if (!st) {
    puts("group\tk\tn\tfraction\tsd\twilson_low\twilson_high\tcp_low\tcp_high\tp_binom");
    for (size_t g = 0; g < ng; g++)
      fraction_row(name[g], k[g], n[g], &res[g]);
  }
  for (size_t g = 0; name && g < ng; g++)
    free(name[g]);
  free(res), free(name), free(k), free(n);
  lr_table_free(t);
  return st;
}

static int cmd_fraction(const opts *o, lr_error *err)
{
  unsigned long k, n;
  lr_fraction_result r;
  if (o->npos == 4)
    return fraction_compare(o, err);
  if (o->npos == 1)
    return fraction_table(o, err);
  if (o->npos != 2)
    return lr_error_set(err, LR_EUSAGE,
                        "fraction needs K N, K1 N1 K2 N2 (to compare two) or FILE --value COL --count LEVEL");
  int st = lr_cli_ulong("K", o->pos[0], &k, err);
  if (!st)
    st = lr_cli_ulong("N", o->pos[1], &n, err);
  if (!st)
    st = lr_fraction(k, n, o->level, o->p0, &r, err);
  if (st)
    return st;
  puts("k\tn\tfraction\tsd\twilson_low\twilson_high\tcp_low\tcp_high\tp_binom");
  fraction_row(NULL, k, n, &r);
  return LR_OK;
}

static int cmd_pool(const opts *o, lr_error *err)
{
  if (o->npos < 1)
    return lr_error_set(err, LR_EUSAGE, "pool needs at least one MEAN,SD,N");
  lr_summary *s = malloc((size_t)o->npos * sizeof *s), out;
  if (!s)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  int st = LR_OK;
  for (int i = 0; i < o->npos && !st; i++)
    st = lr_cli_summary(o->pos[i], &s[i], err);
  if (!st)
    st = lr_pool(s, (size_t)o->npos, &out, err);
  free(s);
  if (st)
    return st;
  puts("n\tmean\tsd");
  double v[] = {out.n, out.mean, out.sd};
  lr_fprint_row(stdout, NULL, v, 3);
  return LR_OK;
}

static int cmd_adjust(const opts *o, lr_error *err)
{
  static const char *const methods[] = {"holm", "bh"};
  int method = LR_ADJUST_HOLM;
  if (o->npos != 1)
    return lr_error_set(err, LR_EUSAGE, "adjust needs one FILE");
  if (!o->pcol)
    return lr_error_set(err, LR_EUSAGE, "option --p COL is required");
  if (o->method && parse_enum("--method", o->method, methods, 2, &method, err))
    return LR_EUSAGE;
  lr_table *t;
  int rst = lr_table_read(o->pos[0], &t, err);
  if (rst)
    return rst;
  size_t col, nr = lr_table_nrows(t), nc = lr_table_ncols(t);
  double *p = malloc((nr ? nr : 1) * sizeof *p);
  int st = p ? lr_table_column(t, o->pcol, &col, err) : lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t r = 0; !st && r < nr; r++)
    if (!(st = lr_table_number(t, r, col, &p[r], err)) && !(p[r] >= 0 && p[r] <= 1))
      st = lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': %g is not a p-value in [0, 1]",
                        lr_table_name(t), lr_table_line(t, r), o->pcol, p[r]);
  if (!st)
    st = lr_adjust(p, nr, (lr_adjust_method)method, p, err);
  if (!st) {
    for (size_t j = 0; j < nc; j++)
      printf("%s\t", lr_table_header(t, j));
    printf("p_%s\n", methods[method]);
    for (size_t r = 0; r < nr; r++) {
      for (size_t j = 0; j < nc; j++)
        printf("%s\t", lr_table_cell(t, r, j));
      lr_fprint_num(stdout, p[r]);
      putchar('\n');
    }
  }
  free(p);
  lr_table_free(t);
  return st;
}

int main(int argc, char **argv)
{
  lr_cli_init();
  enum { O_VALUE = 256, O_BY, O_GROUPS, O_WELCH, O_STUDENT, O_PAIRED, O_SUMMARY, O_STAT, O_METHOD,
         O_LEVEL, O_REPS, O_SEED, O_P, O_P0, O_WHERE, O_COUNT };
  static const struct option longopts[] = {
      {"value", required_argument, 0, O_VALUE},   {"by", required_argument, 0, O_BY},
      {"groups", required_argument, 0, O_GROUPS}, {"welch", no_argument, 0, O_WELCH},
      {"student", no_argument, 0, O_STUDENT},     {"paired", no_argument, 0, O_PAIRED},
      {"summary", no_argument, 0, O_SUMMARY},     {"stat", required_argument, 0, O_STAT},
      {"method", required_argument, 0, O_METHOD}, {"level", required_argument, 0, O_LEVEL},
      {"reps", required_argument, 0, O_REPS},     {"seed", required_argument, 0, O_SEED},
      {"p", required_argument, 0, O_P},           {"p0", required_argument, 0, O_P0},
      {"where", required_argument, 0, O_WHERE},   {"count", required_argument, 0, O_COUNT},
      LR_CLI_STANDARD_OPTIONS,
      {0, 0, 0, 0}};
  opts o = {.kind = LR_TTEST_WELCH, .level = 0.95, .p0 = 0.5, .reps = 10000, .seed = 1};
  lr_error err = {""};
  if (argc < 2)
    return usage(stderr), LR_EXIT_USAGE;
  if (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0)
    return usage(stdout), LR_EXIT_OK;
  if (strcmp(argv[1], "--version") == 0)
    return puts(PACKAGE_STRING), LR_EXIT_OK;
  const char *cmd = argv[1];
  optind = 2;
  opterr = 0;
  int c, kinds = 0;
  unsigned char seen[256 + LR_CLI_MAXOPTS] = {0};
  static const int repeatable[] = {O_WHERE, 0};
  while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1) {
    if (lr_cli_repeated(seen, c, repeatable, longopts, &err)) /* a second value would be dropped */
      return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
    switch (c) {
    case O_WHERE:
      if (o.nwhere == 8)
        return lr_cli_fail(prog, LR_EXIT_USAGE, "at most 8 --where options");
      o.where[o.nwhere++] = optarg;
      break;
    case O_VALUE: o.value = optarg; break;
    case O_COUNT: o.count = optarg; break;
    case O_BY: o.by = optarg; break;
    case O_GROUPS: o.groups = optarg; break;
    case O_WELCH: o.kind = LR_TTEST_WELCH, o.welch = 1, kinds++; break;
    case O_STUDENT: o.kind = LR_TTEST_STUDENT, kinds++; break;
    case O_PAIRED: o.kind = LR_TTEST_PAIRED, kinds++; break;
    case O_SUMMARY: o.summary = 1; break;
    case O_STAT: o.stat = optarg; break;
    case O_METHOD: o.method = optarg; break;
    case O_P: o.pcol = optarg; break;
    case O_LEVEL:
      if (lr_cli_double("--level", optarg, &o.level, &err))
        return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
      break;
    case O_P0:
      if (lr_cli_double("--p0", optarg, &o.p0, &err))
        return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
      break;
    case O_REPS:
      if (lr_cli_ulong("--reps", optarg, &o.reps, &err))
        return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
      break;
    case O_SEED:
      if (lr_cli_ulong("--seed", optarg, &o.seed, &err))
        return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
      break;
    default: return lr_cli_standard_option(prog, c, argv, usage);
    }
  }
  if (kinds > 1)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "choose one of --welch, --student, --paired");
  o.pos = argv + optind;
  o.npos = argc - optind;
  static const struct {
    const char *name;
    int (*run)(const opts *, lr_error *);
  } cmds[] = {{"describe", cmd_describe}, {"ttest", cmd_ttest},       {"anova", cmd_anova},
              {"bootstrap", cmd_bootstrap}, {"fraction", cmd_fraction}, {"pool", cmd_pool},
              {"adjust", cmd_adjust}};
  for (size_t i = 0; i < sizeof cmds / sizeof cmds[0]; i++)
    if (strcmp(cmd, cmds[i].name) == 0) {
      int st = cmds[i].run(&o, &err);
      if (st)
        return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
      return fflush(stdout) == 0 ? LR_EXIT_OK
                                 : lr_cli_fail(prog, LR_EXIT_IO, "cannot write the output");
    }
  return lr_cli_fail(prog, LR_EXIT_USAGE, "unknown command '%s' (try --help)", cmd);
}
