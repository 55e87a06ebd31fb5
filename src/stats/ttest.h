/* Two-sample and paired t-tests, from samples or from group summaries (mean, sd, n). */
#ifndef LR_TTEST_H
#define LR_TTEST_H

#include "base/error.h"

#include <stddef.h>

typedef enum {
  LR_TTEST_WELCH,   /* unequal variances, Welch-Satterthwaite df (R's default) */
  LR_TTEST_STUDENT, /* pooled variance, df = n1 + n2 - 2 */
  LR_TTEST_PAIRED   /* one-sample test of the differences, df = n - 1 */
} lr_ttest_kind;

/* A group summary: mean, sample sd and size, as papers report them. */
typedef struct {
  double mean;
  double sd;
  double n;
} lr_summary;

typedef struct {
  lr_ttest_kind kind;
  lr_summary a, b; /* paired: a and b are the two columns, n the number of pairs */
  double t, df, p; /* two-sided p */
  double diff;     /* mean(a) - mean(b) */
  double ci_low, ci_high;
  double g; /* Hedges' g: Cohen's d times the exact small-sample correction J(df) */
} lr_ttest_result;

/* Short name of a test ("welch", "student", "paired"). */
const char *lr_ttest_name(lr_ttest_kind kind);

/* Two-sample test from summaries (kind is WELCH or STUDENT; each n >= 2, sd >= 0, not both 0).
   level is the confidence level of the interval of diff, e.g. 0.95. */
int lr_ttest_summary(const lr_summary *a, const lr_summary *b, lr_ttest_kind kind, double level,
                     lr_ttest_result *r, lr_error *err);

/* Test from samples; PAIRED needs na == nb and tests the differences a - b. */
int lr_ttest_samples(const double *a, size_t na, const double *b, size_t nb, lr_ttest_kind kind,
                     double level, lr_ttest_result *r, lr_error *err);

/* Hedges' small-sample correction J(df) = Gamma(df/2) / (sqrt(df/2) Gamma((df-1)/2)). */
double lr_ttest_hedges_j(double df);

#endif
