/* t-tests against R 4.2.2 on the `sleep` data set (Cushny & Peebles 1905, as shipped with R):
   t.test(x1, x2), t.test(..., var.equal = TRUE), t.test(..., paired = TRUE). */
#include "stats/ttest.h"
#include "tap.h"

static const double x1[] = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
static const double x2[] = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};

int main(void)
{
  lr_ttest_result r;
  lr_error err;
  const double tol = 1e-10;

  TAP_OK(lr_ttest_samples(x1, 10, x2, 10, LR_TTEST_WELCH, 0.95, &r, &err) == 0);
  tap_close(r.t, -1.86081346748685, tol, "welch t (R t.test)");
  tap_close(r.df, 17.7764735161785, tol, "welch df");
  tap_close(r.p, 0.0793941401873582, tol, "welch p");
  tap_close(r.ci_low, -3.36548323071171, tol, "welch ci low");
  tap_close(r.ci_high, 0.20548323071171, tol, "welch ci high");
  /* Hedges' g computed in R: (m1 - m2) / s_pooled * gamma(9) / (sqrt(9) gamma(8.5)). */
  tap_close(r.g, -0.796935239191122, tol, "hedges g");

  TAP_OK(lr_ttest_samples(x1, 10, x2, 10, LR_TTEST_STUDENT, 0.95, &r, &err) == 0);
  tap_close(r.t, -1.86081346748685, tol, "student t");
  tap_close(r.df, 18, 0, "student df");
  tap_close(r.p, 0.0791867142159382, tol, "student p");
  tap_close(r.ci_low, -3.3638740322876, tol, "student ci low");
  tap_close(r.ci_high, 0.203874032287599, tol, "student ci high");

  TAP_OK(lr_ttest_samples(x1, 10, x2, 10, LR_TTEST_PAIRED, 0.95, &r, &err) == 0);
  tap_close(r.t, -4.06212768338204, tol, "paired t");
  tap_close(r.df, 9, 0, "paired df");
  tap_close(r.p, 0.00283289019738427, tol, "paired p");
  tap_close(r.ci_low, -2.45988576327698, tol, "paired ci low");
  tap_close(r.ci_high, -0.700114236723018, tol, "paired ci high");
  tap_close(r.g, -1.1739249035142, tol, "paired g_z");

  /* From summaries: the paper's ShIIA tau 149 +- 38 (n 46) against WT 100.1 +- 17.7 (n 23);
     R 4.2.2 by the pooled-variance formula: t = 5.84633282674, p = 1.63775911852e-07. */
  lr_summary a = {149, 38, 46}, b = {100.1, 17.7, 23};
  TAP_OK(lr_ttest_summary(&a, &b, LR_TTEST_STUDENT, 0.95, &r, &err) == 0);
  tap_close(r.df, 67, 0, "summary student df");
  tap_close(r.t, 5.84633282674, 1e-10, "summary student t (R)");
  tap_close(r.p, 1.63775911852e-07, 1e-10, "summary student p (R)");

  /* Closed form: Welch df of equal variances and sizes is 2(n - 1). */
  lr_summary c = {1, 2, 11}, d = {0, 2, 11};
  TAP_OK(lr_ttest_summary(&c, &d, LR_TTEST_WELCH, 0.95, &r, &err) == 0);
  tap_close(r.df, 20, 1e-12, "welch df equals 2(n-1) for equal variances");

  /* Bad input. */
  lr_summary one = {1, 1, 1};
  TAP_OK(lr_ttest_summary(&one, &d, LR_TTEST_WELCH, 0.95, &r, &err) != 0);
  TAP_OK(lr_ttest_samples(x1, 10, x2, 9, LR_TTEST_PAIRED, 0.95, &r, &err) != 0);
  TAP_OK(lr_ttest_summary(&c, &d, LR_TTEST_WELCH, 1.5, &r, &err) != 0);
  return tap_done();
}
