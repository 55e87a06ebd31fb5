/* Descriptive statistics of one sample: n, mean, sd, sem, median, min, max. */
#ifndef LR_DESCRIBE_H
#define LR_DESCRIBE_H

#include <stddef.h>

typedef struct {
  size_t n;
  double mean;
  double sd;  /* sample standard deviation (divisor n - 1); NaN when n < 2 */
  double sem; /* sd / sqrt(n) */
  double median;
  double min;
  double max;
} lr_describe_result;

/* Describes x[0..n-1] (n >= 1; x is not modified). Returns 0, or LR_EINVAL when n == 0,
   LR_ENOMEM when the scratch copy for the median cannot be allocated. */
int lr_describe(const double *x, size_t n, lr_describe_result *out);

/* Arithmetic mean of x[0..n-1] (n >= 1). */
double lr_describe_mean(const double *x, size_t n);

/* Sample standard deviation (divisor n - 1) of x[0..n-1]; NaN when n < 2. */
double lr_describe_sd(const double *x, size_t n);

/* Median of x[0..n-1] (n >= 1), sorting the caller's scratch array in place. */
double lr_describe_median_inplace(double *x, size_t n);

#endif
