/* Ordinary least squares of a line (gsl_fit_linear) and the t-test of its slope. */
#include "stats/regress.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_fit.h>
#include <math.h>

int lr_regress_line(const double *x, const double *y, size_t n, lr_regress_result *r, lr_error *err)
{
  if (n < 3)
    return lr_error_set(err, LR_EINVAL, "a line through %zu points has no error estimate (need 3)", n);
  double sxx = 0, mx = 0, my = 0, syy = 0;
  for (size_t i = 0; i < n; i++)
    mx += x[i] / n, my += y[i] / n;
  for (size_t i = 0; i < n; i++)
    sxx += (x[i] - mx) * (x[i] - mx), syy += (y[i] - my) * (y[i] - my);
  if (!(sxx > 0))
    return lr_error_set(err, LR_EINVAL, "every x is %g: no slope to fit", x[0]);
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(x, 1, y, 1, n, &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  double df = (double)n - 2, se = sqrt(cov11); /* cov11 = sumsq / (n - 2) / sxx */
  *r = (lr_regress_result){n, c1, c0, se, se > 0 ? c1 / se : c1 != 0 ? copysign(INFINITY, c1) : 0, 0,
                           syy > 0 ? 1 - sumsq / syy : 1};
  r->p = se > 0 ? 2 * gsl_cdf_tdist_Q(fabs(r->t), df) : c1 != 0 ? 0 : 1;
  return LR_OK;
}
