/* Descriptive statistics of one sample, over GSL's two-pass mean and variance. */
#include "stats/describe.h"

#include "base/error.h"

#include <gsl/gsl_sort.h>
#include <gsl/gsl_statistics_double.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

double lr_describe_mean(const double *x, size_t n) { return gsl_stats_mean(x, 1, n); }

double lr_describe_sd(const double *x, size_t n) { return n < 2 ? NAN : gsl_stats_sd(x, 1, n); }

double lr_describe_median_inplace(double *x, size_t n)
{
  gsl_sort(x, 1, n);
  return gsl_stats_median_from_sorted_data(x, 1, n);
}

int lr_describe(const double *x, size_t n, lr_describe_result *out)
{
  if (n == 0)
    return LR_EINVAL;
  double *tmp = malloc(n * sizeof *tmp);
  if (!tmp)
    return LR_ENOMEM;
  memcpy(tmp, x, n * sizeof *tmp);
  out->n = n;
  out->mean = lr_describe_mean(x, n);
  out->sd = lr_describe_sd(x, n);
  out->sem = out->sd / sqrt((double)n);
  out->median = lr_describe_median_inplace(tmp, n);
  out->min = tmp[0];
  out->max = tmp[n - 1];
  free(tmp);
  return LR_OK;
}
