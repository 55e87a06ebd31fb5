/* Two-sample and paired t-tests (Student, Welch), with the CI of the difference and Hedges' g. */
#include "stats/ttest.h"

#include "stats/describe.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdlib.h>

const char *lr_ttest_name(lr_ttest_kind kind)
{
  switch (kind) {
  case LR_TTEST_WELCH: return "welch";
  case LR_TTEST_STUDENT: return "student";
  case LR_TTEST_PAIRED: return "paired";
  }
  return "?";
}

double lr_ttest_hedges_j(double df)
{
  return exp(lgamma(df / 2) - lgamma((df - 1) / 2)) / sqrt(df / 2);
}

/* Fills t, p and the CI from the difference, its standard error and df. */
static void finish(lr_ttest_result *r, double se, double level)
{
  r->t = r->diff / se;
  r->p = 2 * gsl_cdf_tdist_Q(fabs(r->t), r->df);
  double q = gsl_cdf_tdist_Pinv(0.5 + level / 2, r->df);
  r->ci_low = r->diff - q * se;
  r->ci_high = r->diff + q * se;
}

static int check_level(double level, lr_error *err)
{
  if (!(level > 0 && level < 1))
    return lr_error_set(err, LR_EINVAL, "confidence level %g is not in (0, 1)", level);
  return LR_OK;
}

int lr_ttest_summary(const lr_summary *a, const lr_summary *b, lr_ttest_kind kind, double level,
                     lr_ttest_result *r, lr_error *err)
{
  if (kind == LR_TTEST_PAIRED)
    return lr_error_set(err, LR_EINVAL, "a paired t-test needs the paired samples, not summaries");
  if (check_level(level, err))
    return LR_EINVAL;
  const lr_summary *s[2] = {a, b};
  for (int i = 0; i < 2; i++) {
    if (!isfinite(s[i]->mean) || !isfinite(s[i]->sd) || s[i]->sd < 0)
      return lr_error_set(err, LR_EINVAL, "group %d: mean and sd must be finite, sd >= 0", i + 1);
    if (!(s[i]->n >= 2))
      return lr_error_set(err, LR_EINVAL, "group %d has n = %g: a t-test needs n >= 2", i + 1,
                          s[i]->n);
  }
  if (a->sd == 0 && b->sd == 0)
    return lr_error_set(err, LR_EINVAL, "both groups have sd = 0: the t statistic is undefined");
  r->kind = kind;
  r->a = *a;
  r->b = *b;
  r->diff = a->mean - b->mean;
  double n1 = a->n, n2 = b->n, v1 = a->sd * a->sd, v2 = b->sd * b->sd;
  double sp2 = ((n1 - 1) * v1 + (n2 - 1) * v2) / (n1 + n2 - 2);
  double se;
  if (kind == LR_TTEST_STUDENT) {
    r->df = n1 + n2 - 2;
    se = sqrt(sp2 * (1 / n1 + 1 / n2));
  } else {
    double w1 = v1 / n1, w2 = v2 / n2;
    se = sqrt(w1 + w2);
    r->df = (w1 + w2) * (w1 + w2) / (w1 * w1 / (n1 - 1) + w2 * w2 / (n2 - 1));
  }
  finish(r, se, level);
  /* Hedges' g: d = diff / pooled sd, corrected by J(n1 + n2 - 2) (Hedges 1981). */
  r->g = r->diff / sqrt(sp2) * lr_ttest_hedges_j(n1 + n2 - 2);
  return LR_OK;
}

int lr_ttest_samples(const double *a, size_t na, const double *b, size_t nb, lr_ttest_kind kind,
                     double level, lr_ttest_result *r, lr_error *err)
{
  if (kind != LR_TTEST_PAIRED) {
    if (na < 2 || nb < 2)
      return lr_error_set(err, LR_EINVAL, "a t-test needs at least 2 values per group (got %zu and %zu)",
                          na, nb);
    lr_summary sa = {lr_describe_mean(a, na), lr_describe_sd(a, na), (double)na};
    lr_summary sb = {lr_describe_mean(b, nb), lr_describe_sd(b, nb), (double)nb};
    return lr_ttest_summary(&sa, &sb, kind, level, r, err);
  }
  if (check_level(level, err))
    return LR_EINVAL;
  if (na != nb)
    return lr_error_set(err, LR_EINVAL, "a paired t-test needs groups of equal size (got %zu and %zu)",
                        na, nb);
  if (na < 2)
    return lr_error_set(err, LR_EINVAL, "a paired t-test needs at least 2 pairs");
  double *d = malloc(na * sizeof *d);
  if (!d)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t i = 0; i < na; i++)
    d[i] = a[i] - b[i];
  double sd = lr_describe_sd(d, na);
  r->kind = kind;
  r->a = (lr_summary){lr_describe_mean(a, na), lr_describe_sd(a, na), (double)na};
  r->b = (lr_summary){lr_describe_mean(b, nb), lr_describe_sd(b, nb), (double)nb};
  r->diff = lr_describe_mean(d, na);
  free(d);
  if (sd == 0)
    return lr_error_set(err, LR_EINVAL, "the paired differences have sd = 0: t is undefined");
  r->df = (double)na - 1;
  finish(r, sd / sqrt((double)na), level);
  /* Paired: g_z = mean(d) / sd(d) times J(n - 1). */
  r->g = r->diff / sd * lr_ttest_hedges_j(r->df);
  return LR_OK;
}
