/* The least-squares engine against closed forms: a straight line y = a + b x fitted through
   lr_nls has ordinary least squares' estimates, standard errors (s^2 (X^T X)^-1) and residual
   sum; its Wald interval is a +- t se; its profile interval equals the Wald interval for a
   linear model; its confidence band at x is the OLS band of the mean; exact exponential data
   are fitted to their parameters. */
#include "fit/nls.h"
#include "tap.h"

#include <gsl/gsl_cdf.h>
#include <math.h>

static double line(const double *t, double x, int group, double *grad, const void *ctx)
{
  (void)group, (void)ctx;
  if (grad)
    grad[0] = 1, grad[1] = x;
  return t[0] + t[1] * x;
}

static double decay(const double *t, double x, int group, double *grad, const void *ctx)
{
  (void)group, (void)ctx;
  double e = exp(-t[1] * x);
  if (grad)
    grad[0] = e, grad[1] = -t[0] * x * e;
  return t[0] * e;
}

int main(void)
{
  static const char *const names[] = {"a", "b"};
  double x[8] = {0, 1, 2, 3, 4, 5, 6, 7}, y[8] = {1.1, 2.9, 5.2, 7.1, 8.8, 11.2, 13.1, 14.8};
  size_t n = 8;
  /* OLS by hand: b = Sxy / Sxx, a = ybar - b xbar, s^2 = rss / (n - 2) */
  double xb = 0, yb = 0, sxx = 0, sxy = 0, rss = 0;
  for (size_t i = 0; i < n; i++)
    xb += x[i] / n, yb += y[i] / n;
  for (size_t i = 0; i < n; i++)
    sxx += (x[i] - xb) * (x[i] - xb), sxy += (x[i] - xb) * (y[i] - yb);
  double b = sxy / sxx, a = yb - b * xb;
  for (size_t i = 0; i < n; i++)
    rss += (y[i] - a - b * x[i]) * (y[i] - a - b * x[i]);
  double s2 = rss / (n - 2), se_b = sqrt(s2 / sxx), se_a = sqrt(s2 * (1.0 / n + xb * xb / sxx));

  lr_nls_model m = {2, names, line, NULL};
  lr_nls_data d = {n, x, y, NULL, NULL};
  double lower[2] = {-100, -100}, upper[2] = {100, 100}, starts[2] = {0, 0};
  lr_nls_fit f;
  lr_error err;
  TAP_OK(lr_nls_fit_run(&m, &d, lower, upper, starts, 1, &f, &err) == LR_OK);
  tap_close(f.theta[0], a, 1e-7, "line: intercept is OLS's (to the optimiser's tolerance)");
  tap_close(f.theta[1], b, 1e-7, "line: slope is OLS's (to the optimiser's tolerance)");
  tap_close(f.rss, rss, 1e-8, "line: residual sum is OLS's");
  tap_close(f.se[0], se_a, 1e-6, "line: se of the intercept is sqrt(s^2 (1/n + xbar^2/Sxx))");
  tap_close(f.se[1], se_b, 1e-6, "line: se of the slope is sqrt(s^2 / Sxx)");
  double t = gsl_cdf_tdist_Pinv(0.9, n - 2), lo, hi;
  tap_close(lr_nls_quantile(&f, 0, 0.80), t, 1e-12, "80% quantile: Student's t with n - 2 df");
  lr_nls_wald(&f, 1, t, &lo, &hi);
  tap_close(lo, b - t * se_b, 1e-6, "Wald interval of the slope: low");
  tap_close(hi, b + t * se_b, 1e-6, "Wald interval of the slope: high");
  double plo, phi;
  TAP_OK(lr_nls_profile(&m, &d, lower, upper, &f, 1, t, &plo, &phi, &err) == LR_OK);
  tap_close(plo, b - t * se_b, 1e-5, "profile interval of a linear model's slope = Wald's: low");
  tap_close(phi, b + t * se_b, 1e-5, "profile interval of a linear model's slope = Wald's: high");
  double yx, blo, bhi, prlo, prhi, x0 = 2.5;
  lr_nls_band(&m, &f, x0, 0, t, &yx, &blo, &bhi, &prlo, &prhi);
  double half = t * sqrt(s2 * (1.0 / n + (x0 - xb) * (x0 - xb) / sxx));
  tap_close(bhi - yx, half, 1e-6, "confidence band at x = 2.5: t s sqrt(1/n + (x - xbar)^2 / Sxx)");
  tap_close(prhi - yx, t * sqrt(s2 * (1 + 1.0 / n + (x0 - xb) * (x0 - xb) / sxx)), 1e-6,
            "prediction band at x = 2.5: t s sqrt(1 + 1/n + (x - xbar)^2 / Sxx)");

  /* exact data of y = 3 exp(-0.4 x): the fit returns 3 and 0.4 with rss ~ 0 */
  double ye[8];
  for (size_t i = 0; i < n; i++)
    ye[i] = 3 * exp(-0.4 * x[i]);
  lr_nls_model me = {2, names, decay, NULL};
  lr_nls_data de = {n, x, ye, NULL, NULL};
  double lo2[2] = {0, 0}, up2[2] = {10, 5}, st2[4] = {1, 1, 5, 0.1};
  TAP_OK(lr_nls_fit_run(&me, &de, lo2, up2, st2, 2, &f, &err) == LR_OK);
  tap_close(f.theta[0], 3, 1e-7, "exact exponential: amplitude 3");
  tap_close(f.theta[1], 0.4, 1e-7, "exact exponential: rate 0.4");
  tap_ok(f.rss < 1e-14, "exact exponential: residual sum 0");
  return tap_done();
}
