/* Reproduction of the paper's reported statistics from its reported summaries. */
#include "report/paperstats.h"

#include "io/table.h"
#include "stats/fraction.h"
#include "stats/pool.h"
#include "stats/roundoff.h"
#include "stats/ttest.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

#define MAXPARTS 4

/* One side of a comparison: the printed component summaries it pools (1 for a plain group). */
typedef struct {
  int k;
  const char *mean[MAXPARTS], *sd[MAXPARTS];
  double n[MAXPARTS];
} side;

typedef struct {
  lr_table *groups, *pooled, *tests, *fractions, *fits;
} tables;

static const char *cell(const lr_table *t, size_t r, const char *col)
{
  size_t c;
  if (lr_table_column(t, col, &c, NULL))
    return NULL;
  return lr_table_cell(t, r, c);
}

/* Checks that every needed column exists, naming the file and column when not. */
static int need_columns(const lr_table *t, const char *const *cols, lr_error *err)
{
  size_t c;
  for (; *cols; cols++)
    if (lr_table_column(t, *cols, &c, err))
      return LR_EINVAL;
  return LR_OK;
}

static int find_row(const lr_table *t, const char *id, size_t *row)
{
  for (size_t r = 0; r < lr_table_nrows(t); r++)
    if (strcmp(cell(t, r, "id"), id) == 0) {
      *row = r;
      return 1;
    }
  return 0;
}

static int number(const lr_table *t, size_t r, const char *col, double *v, lr_error *err)
{
  size_t c;
  if (lr_table_column(t, col, &c, err))
    return LR_EINVAL;
  return lr_table_number(t, r, c, v, err);
}

static int add_group(const tables *tb, const char *id, side *s, lr_error *err)
{
  size_t r;
  if (!find_row(tb->groups, id, &r))
    return lr_error_set(err, LR_EINVAL, "%s: no group '%s'", lr_table_name(tb->groups), id);
  if (s->k == MAXPARTS)
    return lr_error_set(err, LR_EINVAL, "too many parts in '%s'", id);
  double m, sd;
  if (number(tb->groups, r, "mean", &m, err) || number(tb->groups, r, "sd", &sd, err) ||
      number(tb->groups, r, "n", &s->n[s->k], err))
    return LR_EINVAL;
  s->mean[s->k] = cell(tb->groups, r, "mean");
  s->sd[s->k] = cell(tb->groups, r, "sd");
  s->k++;
  return LR_OK;
}

/* Resolves an id of groups.tsv or pooled.tsv into its printed components. */
static int resolve(const tables *tb, const char *id, side *s, lr_error *err)
{
  size_t r;
  s->k = 0;
  if (!find_row(tb->pooled, id, &r))
    return add_group(tb, id, s, err);
  char *parts = strdup(cell(tb->pooled, r, "parts"));
  if (!parts)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  int st = LR_OK;
  for (char *tok = strtok(parts, ","); tok && !st; tok = strtok(NULL, ","))
    st = add_group(tb, tok, s, err);
  free(parts);
  return st;
}

/* A reader's name for a group or pooled id: "exp WT ODR" (condition and group), a pooled one
   "exp WT (ODR + SDR)"; the id itself when unknown. */
static void side_label(const tables *tb, const char *id, char *buf, size_t len)
{
  size_t r;
  snprintf(buf, len, "%s", id);
  if (find_row(tb->groups, id, &r)) {
    snprintf(buf, len, "%s %s", cell(tb->groups, r, "condition"), cell(tb->groups, r, "group"));
    return;
  }
  if (!find_row(tb->pooled, id, &r))
    return;
  char parts[512], *save = NULL;
  snprintf(parts, sizeof parts, "%s", cell(tb->pooled, r, "parts"));
  size_t used = 0;
  for (char *tok = strtok_r(parts, ",", &save); tok && used < len; tok = strtok_r(NULL, ",", &save)) {
    size_t g;
    if (!find_row(tb->groups, tok, &g))
      return;
    used += (size_t)snprintf(buf + used, len - used, used ? " + %s" : "%s (%s", used ? cell(tb->groups, g, "group")
                             : cell(tb->groups, g, "condition"), cell(tb->groups, g, "group"));
  }
  if (used < len)
    snprintf(buf + used, len - used, ")");
}

/* The summary of a side with each component's mean and sd shifted by the signs in `corner`
   (bit 2i for mean i, bit 2i+1 for sd i) times half a unit; corner < 0: as printed. */
static lr_summary summarise(const side *s, long corner, int bit0)
{
  lr_summary parts[MAXPARTS], out;
  for (int i = 0; i < s->k; i++) {
    double dm = 0, ds = 0;
    if (corner >= 0) {
      dm = ((corner >> (bit0 + 2 * i)) & 1 ? 1 : -1) * lr_roundoff_halfunit(s->mean[i]);
      ds = ((corner >> (bit0 + 2 * i + 1)) & 1 ? 1 : -1) * lr_roundoff_halfunit(s->sd[i]);
    }
    parts[i] = (lr_summary){strtod(s->mean[i], NULL) + dm, strtod(s->sd[i], NULL) + ds, s->n[i]};
  }
  lr_pool(parts, (size_t)s->k, &out, NULL);
  return out;
}

static double pvalue(const side *a, const side *b, lr_ttest_kind kind, long corner,
                     lr_ttest_result *res)
{
  lr_summary sa = summarise(a, corner, 0), sb = summarise(b, corner, 2 * a->k);
  lr_ttest_result r;
  if (lr_ttest_summary(&sa, &sb, kind, 0.95, &r, NULL))
    return NAN;
  if (res)
    *res = r;
  return r.p;
}

static lr_paper_row *new_row(lr_paper_stats *s)
{
  lr_paper_row *r = realloc(s->rows, (s->n + 1) * sizeof *r);
  if (!r)
    return NULL;
  s->rows = r;
  memset(&r[s->n], 0, sizeof r[s->n]);
  return &r[s->n++];
}

#define SET(field, ...) snprintf(row->field, sizeof row->field, __VA_ARGS__)

/* The recomputed p of a test between two resolved sides: Student's and Welch's, each with its
   range over the summaries' printed precision, and the verdict against the reported value. */
static void test_verdict(const side *a, const side *b, const char *rep, const char *rel, lr_paper_row *row)
{
  int unreported = strcmp(rep, "-") == 0;
  double reported = unreported ? NAN : strtod(rep, NULL), h = unreported ? NAN : lr_roundoff_halfunit(rep);
  long corners = 1L << (2 * (a->k + b->k));
  lr_ttest_kind kinds[2] = {LR_TTEST_STUDENT, LR_TTEST_WELCH};
  double p[2], lo[2], hi[2];
  lr_ttest_result res[2];
  for (int k = 0; k < 2; k++) {
    p[k] = pvalue(a, b, kinds[k], -1, &res[k]);
    lo[k] = INFINITY;
    hi[k] = -INFINITY;
    for (long c = 0; c < corners; c++) {
      double q = pvalue(a, b, kinds[k], c, NULL);
      lo[k] = q < lo[k] ? q : lo[k];
      hi[k] = q > hi[k] ? q : hi[k];
    }
  }
  int pick = 0;
  const char *verdict = LR_VERDICT_NOT;
  if (unreported) {
    pick = 1; /* Welch, R's default */
    verdict = LR_VERDICT_UNREPORTED;
  } else if (strcmp(rel, "<") == 0) {
    pick = p[0] < reported ? 0 : 1;
    verdict = p[pick] < reported ? LR_VERDICT_BOUND : LR_VERDICT_NOT;
  } else if (lr_roundoff_matches(p[0], rep) || lr_roundoff_matches(p[1], rep)) {
    pick = lr_roundoff_matches(p[0], rep) ? 0 : 1;
    verdict = LR_VERDICT_REPRODUCED;
  } else {
    for (int k = 1; k >= 0; k--)
      if (lo[k] <= reported + h && hi[k] >= reported - h) {
        pick = k;
        verdict = LR_VERDICT_ROUNDING;
      }
  }
  SET(recomputed, "p = %.4g (t = %.3f, df = %.4g)", p[pick], res[pick].t, res[pick].df);
  SET(test, "%s", lr_ttest_name(kinds[pick]));
  SET(verdict, "%s", verdict);
  SET(note, "student p = %.4g [%.3g, %.3g over printed precision]; welch p = %.4g [%.3g, %.3g]", p[0], lo[0], hi[0],
      p[1], lo[1], hi[1]);
}

static int do_tests(const tables *tb, lr_paper_stats *out, lr_error *err)
{
  static const char *const cols[] = {"id", "source", "quantity", "a", "b", "relation",
                                     "reported_p", NULL};
  const lr_table *t = tb->tests;
  if (need_columns(t, cols, err))
    return LR_EINVAL;
  for (size_t i = 0; i < lr_table_nrows(t); i++) {
    lr_paper_row *row = new_row(out);
    if (!row)
      return lr_error_set(err, LR_ENOMEM, "out of memory");
    const char *rep = cell(t, i, "reported_p"), *rel = cell(t, i, "relation");
    SET(id, "%s", cell(t, i, "id"));
    SET(source, "%s", cell(t, i, "source"));
    if (strcmp(cell(t, i, "a"), "-") == 0)
      SET(quantity, "p-value, %s (the paper prints no group summaries)", cell(t, i, "quantity"));
    else {
      char la[256], lb[256];
      side_label(tb, cell(t, i, "a"), la, sizeof la);
      side_label(tb, cell(t, i, "b"), lb, sizeof lb);
      SET(quantity, "p-value, %.40s: %.50s vs %.50s", cell(t, i, "quantity"), la, lb);
    }
    int unreported = strcmp(rep, "-") == 0; /* a comparison to make, with nothing to check it against */
    if (unreported)
      SET(reported, "-");
    else
      SET(reported, "p %s %s", strcmp(rel, "<") == 0 ? "<" : "=", rep);
    if (!unreported && isnan(lr_roundoff_halfunit(rep)))
      return lr_error_set(err, LR_EINVAL, "%s:%zu: column 'reported_p': '%s' is not a number",
                          lr_table_name(t), lr_table_line(t, i), rep);
    if (strcmp(cell(t, i, "a"), "-") == 0) {
      SET(recomputed, "-");
      SET(test, "-");
      SET(verdict, LR_VERDICT_NODATA);
      SET(note, "the paper prints no group summaries for this comparison");
      continue;
    }
    side a, b;
    if (resolve(tb, cell(t, i, "a"), &a, err) || resolve(tb, cell(t, i, "b"), &b, err))
      return LR_EINVAL;
    test_verdict(&a, &b, rep, rel, row);
  }
  return LR_OK;
}

static int do_pooled(const tables *tb, lr_paper_stats *out, lr_error *err)
{
  static const char *const cols[] = {"id", "source", "parts", NULL};
  const lr_table *t = tb->pooled;
  if (need_columns(t, cols, err))
    return LR_EINVAL;
  for (size_t i = 0; i < lr_table_nrows(t); i++) {
    side s;
    if (resolve(tb, cell(t, i, "id"), &s, err))
      return LR_EINVAL;
    lr_summary m = summarise(&s, -1, 0);
    lr_paper_row *row = new_row(out);
    if (!row)
      return lr_error_set(err, LR_ENOMEM, "out of memory");
    SET(id, "%s", cell(t, i, "id"));
    SET(source, "%s", cell(t, i, "source"));
    char label[256];
    side_label(tb, cell(t, i, "id"), label, sizeof label);
    SET(quantity, "pooled summary: %.140s", label);
    SET(reported, "-");
    SET(recomputed, "%.4g +- %.4g (n = %g)", m.mean, m.sd, m.n);
    SET(test, "pool");
    SET(verdict, LR_VERDICT_DERIVED);
    SET(note, "exact pooling: within- plus between-group sums of squares");
  }
  return LR_OK;
}

static int do_fractions(const tables *tb, lr_paper_stats *out, lr_error *err)
{
  static const char *const cols[] = {"id", "source", "k", "n", "of", "reported_percent",
                                     "reported_sd_percent", NULL};
  const lr_table *t = tb->fractions;
  if (need_columns(t, cols, err))
    return LR_EINVAL;
  for (size_t i = 0; i < lr_table_nrows(t); i++) {
    double k, n;
    if (number(t, i, "k", &k, err) || number(t, i, "n", &n, err))
      return LR_EINVAL;
    lr_fraction_result f;
    if (k < 0 || n < 1 || k != floor(k) || n != floor(n) ||
        lr_fraction((unsigned long)k, (unsigned long)n, 0.95, 0.5, &f, NULL))
      return lr_error_set(err, LR_EINVAL, "%s:%zu: k = %g, n = %g is not a count out of a total",
                          lr_table_name(t), lr_table_line(t, i), k, n);
    lr_paper_row *row = new_row(out);
    if (!row)
      return lr_error_set(err, LR_ENOMEM, "out of memory");
    const char *rp = cell(t, i, "reported_percent"), *rs = cell(t, i, "reported_sd_percent");
    SET(id, "%s", cell(t, i, "id"));
    SET(source, "%s", cell(t, i, "source"));
    SET(quantity, "fraction %s: %g/%g", cell(t, i, "of"), k, n);
    SET(recomputed, "%.2f +- %.2f %%", 100 * f.fraction, 100 * f.sd);
    SET(test, "binomial sd");
    SET(note, "Wilson 95%% [%.3f, %.3f]; Clopper-Pearson [%.3f, %.3f]; exact binomial p vs 1/2 = %.4g",
        f.wilson_low, f.wilson_high, f.cp_low, f.cp_high, f.p_binom);
    if (strcmp(rp, "-") == 0) {
      SET(reported, "-");
      SET(verdict, LR_VERDICT_DERIVED);
      continue;
    }
    SET(reported, "%s +- %s %%", rp, rs);
    int ok_p = lr_roundoff_matches(100 * f.fraction, rp), ok_s = lr_roundoff_matches(100 * f.sd, rs);
    SET(verdict, "%s", ok_p && ok_s ? LR_VERDICT_REPRODUCED : LR_VERDICT_NOT);
    if (!ok_s) {
      size_t used = strlen(row->note);
      snprintf(row->note + used, sizeof row->note - used,
               "; the sd %.2f %% does not round to the printed %s %% (counts are exact)", 100 * f.sd, rs);
    }
  }
  return LR_OK;
}

static int do_fits(const tables *tb, lr_paper_stats *out, lr_error *err)
{
  static const char *const cols[] = {"condition", "param", "estimate", "error", "unit", "n_exp",
                                     "source", NULL};
  const lr_table *t = tb->fits;
  if (need_columns(t, cols, err))
    return LR_EINVAL;
  for (size_t i = 0; i < lr_table_nrows(t); i++) {
    lr_paper_row *row = new_row(out);
    if (!row)
      return lr_error_set(err, LR_ENOMEM, "out of memory");
    char slug[48];
    size_t m = 0;
    for (const char *c = cell(t, i, "condition"); *c && m + 1 < sizeof slug; c++) /* "WT (Fig. 4)" -> wt_fig_4 */
      if (isalnum((unsigned char)*c))
        slug[m++] = (char)tolower((unsigned char)*c);
      else if (m > 0 && slug[m - 1] != '_')
        slug[m++] = '_';
    while (m > 0 && slug[m - 1] == '_')
      m--;
    slug[m] = '\0';
    SET(id, "fit_%s_%s", slug, cell(t, i, "param"));
    for (char *c = row->id; *c; c++)
      if (*c == ' ' || *c == '(' || *c == ')' || *c == '.')
        *c = '_';
    SET(source, "%s", cell(t, i, "source"));
    SET(quantity, "single-ring fit %s, %s (%s)", cell(t, i, "param"), cell(t, i, "condition"),
        cell(t, i, "unit"));
    SET(reported, "%s +- %s", cell(t, i, "estimate"), cell(t, i, "error"));
    SET(recomputed, "-");
    SET(test, "V1 fit");
    SET(verdict, LR_VERDICT_RAW);
    SET(note, "the velocity-radius points are not printed; rheo-fit refits them from a table");
  }
  return LR_OK;
}

int lr_paperstats_compute(const char *dir, lr_paper_stats *out, lr_error *err)
{
  static const char *const names[] = {"groups.tsv", "pooled.tsv", "tests.tsv", "fractions.tsv",
                                      "fits.tsv"};
  tables tb = {0};
  lr_table **slot[] = {&tb.groups, &tb.pooled, &tb.tests, &tb.fractions, &tb.fits};
  int st = LR_OK;
  out->rows = NULL;
  out->n = 0;
  for (int i = 0; i < 5 && !st; i++) {
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, names[i]);
    st = lr_table_read(path, slot[i], err);
  }
  static const char *const gcols[] = {"id", "mean", "sd", "n", NULL};
  if (!st)
    st = need_columns(tb.groups, gcols, err);
  if (!st)
    st = do_fractions(&tb, out, err);
  if (!st)
    st = do_pooled(&tb, out, err);
  if (!st)
    st = do_tests(&tb, out, err);
  if (!st)
    st = do_fits(&tb, out, err);
  for (int i = 0; i < 5; i++)
    lr_table_free(*slot[i]);
  if (st)
    lr_paperstats_free(out);
  return st;
}

void lr_paperstats_free(lr_paper_stats *s)
{
  free(s->rows);
  s->rows = NULL;
  s->n = 0;
}

void lr_paperstats_write_tsv(const lr_paper_stats *s, FILE *fp)
{
  fputs("id\tsource\tquantity\treported\trecomputed\ttest\tverdict\tnote\n", fp);
  for (size_t i = 0; i < s->n; i++) {
    const lr_paper_row *r = &s->rows[i];
    fprintf(fp, "%s\t%s\t%s\t%s\t%s\t%s\t%s\t%s\n", r->id, r->source, r->quantity, r->reported,
            r->recomputed, r->test, r->verdict, r->note);
  }
}

/* Writes text with LaTeX's special characters escaped. */
static void tex(FILE *fp, const char *s)
{
  for (; *s; s++) {
    switch (*s) {
    case '_': case '%': case '&': case '#': case '$': case '{': case '}':
      fputc('\\', fp);
      fputc(*s, fp);
      break;
    case '~': fputs("\\textasciitilde{}", fp); break;
    case '^': fputs("\\textasciicircum{}", fp); break;
    case '\\': fputs("\\textbackslash{}", fp); break;
    case '<': fputs("$<$", fp); break;
    case '>': fputs("$>$", fp); break;
    default:
      if (s[0] == '+' && s[1] == '-') {
        fputs("$\\pm$", fp);
        s++;
      } else
        fputc(*s, fp);
    }
  }
}

void lr_paperstats_write_tex(const lr_paper_stats *s, FILE *fp)
{
  fputs("% Generated by rheo-report paper-stats from data/paper; do not edit.\n"
        "\\begin{tabular}{lllll}\n\\hline\n"
        "Quantity & Reported & Recomputed & Test & Verdict \\\\\n\\hline\n", fp);
  for (size_t i = 0; i < s->n; i++) {
    const lr_paper_row *r = &s->rows[i];
    const char *f[] = {r->quantity, r->reported, r->recomputed, r->test, r->verdict};
    for (int j = 0; j < 5; j++) {
      tex(fp, f[j]);
      fputs(j < 4 ? " & " : " \\\\\n", fp);
    }
  }
  fputs("\\hline\n\\end{tabular}\n", fp);
}
