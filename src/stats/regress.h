/* A straight line fitted to (x, y) by ordinary least squares: slope, intercept, the slope's
   standard error from the residuals' scatter, its two-sided t-test against no slope (n - 2
   degrees of freedom) and R^2. */
#ifndef LR_REGRESS_H
#define LR_REGRESS_H

#include "base/error.h"

#include <stddef.h>

typedef struct {
  size_t n;
  double slope, intercept, se; /* se of the slope */
  double t, p;                 /* slope / se and its two-sided p (0 for points on a line) */
  double r2;
} lr_regress_result;

/* LR_EINVAL with fewer than 3 points or all x equal. */
int lr_regress_line(const double *x, const double *y, size_t n, lr_regress_result *r, lr_error *err);

#endif
