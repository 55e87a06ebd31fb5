/* Bootstrap intervals. Quantiles against R 4.2.2's boot:::norm.inter; BCa against the formula of
   Efron & Tibshirani (1993, eq. 14.10) evaluated in R with norm.inter; acceleration against the
   jackknife formula evaluated in R; a resampled percentile interval against the t interval. */
#include "stats/bootstrap.h"
#include "stats/ttest.h"
#include "tap.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_sort.h>
#include <string.h>

int main(void)
{
  double t[] = {3.1, 0.2, 5.5, 1.7, 2.2, 4.9, 0.8, 3.3, 2.6, 1.1, 4.0, 2.9, 3.8};
  gsl_sort(t, 1, 13);
  /* R: boot:::norm.inter(t, c(0.025, 0.975, 0.1, 0.9, 0.05, 0.5)) */
  tap_close(lr_boot_quantile(t, 13, 0.025), 0.2, 1e-12, "norm.inter clamps to the minimum");
  tap_close(lr_boot_quantile(t, 13, 0.975), 5.5, 1e-12, "norm.inter clamps to the maximum");
  tap_close(lr_boot_quantile(t, 13, 0.1), 0.477142358697292, 1e-12, "norm.inter 0.1");
  tap_close(lr_boot_quantile(t, 13, 0.9), 5.22285764130271, 1e-12, "norm.inter 0.9");
  tap_close(lr_boot_quantile(t, 13, 0.5), 2.9, 1e-12, "norm.inter at an integer rank");

  /* R: t <- 10 + 2*qnorm((1:999)/1000), t0 = 10.1, a = 0.05, 90% */
  static double rep[999];
  for (int i = 0; i < 999; i++)
    rep[i] = 10 + 2 * gsl_cdf_ugaussian_Pinv((i + 1) / 1000.0);
  lr_boot_result r = {.estimate = 10.1};
  lr_error err;
  TAP_OK(lr_boot_interval(rep, 999, LR_BOOT_BCA, 0.90, 0.05, &r, &err) == 0);
  tap_close(r.z0, 0.0489477179816034, 1e-9, "bca z0");
  tap_close(r.ci_low, 7.14195385018882, 1e-9, "bca low");
  tap_close(r.ci_high, 13.798939823929, 1e-9, "bca high");
  TAP_OK(lr_boot_interval(rep, 999, LR_BOOT_PERCENTILE, 0.90, 0, &r, &err) == 0);
  tap_close(r.ci_low, 6.71029274609706, 1e-9, "percentile low");
  tap_close(r.ci_high, 13.2897072539029, 1e-9, "percentile high");
  TAP_OK(lr_boot_interval(rep, 999, LR_BOOT_BASIC, 0.90, 0, &r, &err) == 0);
  tap_close(r.ci_low, 2 * 10.1 - 13.2897072539029, 1e-9, "basic low = 2 t0 - q_hi");

  /* R: jack <- sapply(1:10, function(i) mean(x[-i])); L <- mean(jack) - jack;
        sum(L^3) / (6 * sum(L^2)^1.5) */
  const double x[] = {2.1, 3.4, 1.9, 5.6, 4.4, 3.3, 2.8, 6.1, 3.9, 4.2};
  double jack[10];
  for (int i = 0; i < 10; i++) {
    double s = 0;
    for (int j = 0; j < 10; j++)
      s += j == i ? 0 : x[j];
    jack[i] = s / 9;
  }
  tap_close(lr_boot_accel(jack, 10), 0.0163340258242274, 1e-10, "jackknife acceleration");

  /* Same seed, same bits; another seed, other replicates. */
  lr_boot_result a, b, c;
  lr_bootstrap(x, 10, NULL, 0, LR_BOOT_MEAN, LR_BOOT_BCA, 0.95, 2000, 7, &a, &err);
  lr_bootstrap(x, 10, NULL, 0, LR_BOOT_MEAN, LR_BOOT_BCA, 0.95, 2000, 7, &b, &err);
  lr_bootstrap(x, 10, NULL, 0, LR_BOOT_MEAN, LR_BOOT_BCA, 0.95, 2000, 8, &c, &err);
  TAP_OK(memcmp(&a, &b, sizeof a) == 0);
  TAP_OK(a.ci_low != c.ci_low);
  tap_close(a.accel, 0.0163340258242274, 1e-10, "bootstrap uses the jackknife acceleration");

  /* n = 400 normal draws: the percentile interval of the mean approaches the t interval
     (asymptotic theory); 10^4 resamples keep the Monte Carlo error near 1%. */
  static double y[400];
  gsl_rng *g = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(g, 42);
  for (int i = 0; i < 400; i++)
    y[i] = 5 + gsl_ran_gaussian(g, 2);
  gsl_rng_free(g);
  double m = 0, v = 0;
  for (int i = 0; i < 400; i++)
    m += y[i] / 400;
  for (int i = 0; i < 400; i++)
    v += (y[i] - m) * (y[i] - m) / 399;
  lr_summary sy = {m, sqrt(v), 400};
  double half_t = gsl_cdf_tdist_Pinv(0.975, 399) * sy.sd / 20;
  TAP_OK(lr_bootstrap(y, 400, NULL, 0, LR_BOOT_MEAN, LR_BOOT_PERCENTILE, 0.95, 10000, 3, &a, &err) == 0);
  tap_close(a.estimate, sy.mean, 1e-12, "estimate is the sample mean");
  tap_close((a.ci_high - a.ci_low) / 2, half_t, 0.05 * half_t, "percentile half-width ~ t half-width");

  /* diff of two groups: estimate is the difference of means. */
  const double u[] = {1, 2, 3, 4}, w[] = {10, 12, 14};
  TAP_OK(lr_bootstrap(u, 4, w, 3, LR_BOOT_DIFF, LR_BOOT_PERCENTILE, 0.95, 500, 1, &a, &err) == 0);
  tap_close(a.estimate, 2.5 - 12, 1e-14, "diff estimate");
  TAP_OK(a.ci_low >= 1 - 14 && a.ci_high <= 4 - 10);
  TAP_OK(lr_bootstrap(u, 1, NULL, 0, LR_BOOT_MEAN, LR_BOOT_PERCENTILE, 0.95, 500, 1, &a, &err) != 0);
  return tap_done();
}
