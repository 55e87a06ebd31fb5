/* Comparison tables through the statistics library. */
#include "report/comparison.h"

#include "io/atomic.h"
#include "io/format.h"
#include "stats/adjust.h"
#include "stats/describe.h"
#include "stats/fraction.h"
#include "stats/ttest.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void names(lr_comparison *c, const char *quantity, const char *ga, const char *gb, const char *test)
{
  memset(c, 0, sizeof *c);
  snprintf(c->quantity, sizeof c->quantity, "%s", quantity);
  snprintf(c->group_a, sizeof c->group_a, "%s", ga);
  snprintf(c->group_b, sizeof c->group_b, "%s", gb);
  snprintf(c->test, sizeof c->test, "%s", test);
  c->p = c->p_adjusted = NAN;
}

/* The finite values of x into y; their count. */
static size_t finite_values(const double *x, size_t n, double *y)
{
  size_t m = 0;
  for (size_t i = 0; i < n; i++)
    if (isfinite(x[i]))
      y[m++] = x[i];
  return m;
}

void lr_comparison_samples(lr_comparison *c, const char *quantity, const char *ga, const double *a, size_t na,
                           const char *gb, const double *b, size_t nb)
{
  names(c, quantity, ga, gb, "Welch t-test");
  double *x = malloc((na + nb + 1) * sizeof *x);
  if (!x) {
    c->mean_a = c->sd_a = c->mean_b = c->sd_b = NAN;
    return;
  }
  double *y = x + na;
  c->n_a = finite_values(a, na, x), c->n_b = finite_values(b, nb, y);
  c->mean_a = c->n_a ? lr_describe_mean(x, c->n_a) : NAN, c->sd_a = lr_describe_sd(x, c->n_a);
  c->mean_b = c->n_b ? lr_describe_mean(y, c->n_b) : NAN, c->sd_b = lr_describe_sd(y, c->n_b);
  lr_ttest_result t;
  lr_error e;
  if (c->n_a >= 2 && c->n_b >= 2 && !lr_ttest_samples(x, c->n_a, y, c->n_b, LR_TTEST_WELCH, 0.95, &t, &e))
    c->p = t.p;
  free(x);
}

void lr_comparison_counts(lr_comparison *c, const char *quantity, const char *ga, size_t ka, size_t na,
                          const char *gb, size_t kb, size_t nb)
{
  names(c, quantity, ga, gb, "Fisher's exact test");
  c->n_a = na, c->n_b = nb;
  c->mean_a = na ? (double)ka / na : NAN, c->sd_a = na ? sqrt(c->mean_a * (1 - c->mean_a) / na) : NAN;
  c->mean_b = nb ? (double)kb / nb : NAN, c->sd_b = nb ? sqrt(c->mean_b * (1 - c->mean_b) / nb) : NAN;
  lr_fraction_comparison f;
  lr_error e;
  if (na && nb && !lr_fraction_compare(ka, na, kb, nb, 0.95, &f, &e))
    c->p = f.p_fisher;
}

int lr_comparison_adjust(lr_comparison *rows, size_t n, lr_error *err)
{
  double *p = malloc((n + 1) * sizeof *p);
  size_t m = 0;
  if (!p)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t i = 0; i < n; i++)
    if (isfinite(rows[i].p))
      p[m++] = rows[i].p;
  int st = m ? lr_adjust(p, m, LR_ADJUST_HOLM, p, err) : LR_OK;
  for (size_t i = 0, k = 0; i < n && !st; i++)
    rows[i].p_adjusted = isfinite(rows[i].p) ? p[k++] : NAN;
  free(p);
  return st;
}

int lr_comparison_write(const char *path, const lr_comparison *rows, size_t n, lr_error *err)
{
  lr_atomic a;
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  fputs("quantity\tgroup_a\tmean_a\tsd_a\tn_a\tgroup_b\tmean_b\tsd_b\tn_b\ttest\tp\tp_adjusted\n", a.fp);
  for (size_t i = 0; i < n; i++) {
    const lr_comparison *c = &rows[i];
    fprintf(a.fp, "%s\t%s", c->quantity, c->group_a);
    lr_fprint_fields(a.fp, (double[3]){c->mean_a, c->sd_a, (double)c->n_a}, 3);
    fprintf(a.fp, "\t%s", c->group_b);
    lr_fprint_fields(a.fp, (double[3]){c->mean_b, c->sd_b, (double)c->n_b}, 3);
    fprintf(a.fp, "\t%s", c->test);
    lr_fprint_fields(a.fp, (double[2]){c->p, c->p_adjusted}, 2);
    fputc('\n', a.fp);
  }
  return lr_atomic_commit(&a, err);
}
