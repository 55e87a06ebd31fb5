/* Fractions: binomial sd, Wilson and Clopper-Pearson intervals, exact binomial test. */
#include "stats/fraction.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <math.h>

double lr_binom_test(unsigned long k, unsigned long n, double p0)
{
  /* R binom.test: outcomes on the other side of the mode whose density is <= d (1 + 1e-7). */
  const double rel = 1 + 1e-7;
  double d = gsl_ran_binomial_pdf((unsigned)k, p0, (unsigned)n);
  double m = (double)n * p0;
  double p;
  if ((double)k == m)
    return 1;
  if ((double)k < m) {
    unsigned long y = 0;
    for (unsigned long i = (unsigned long)ceil(m); i <= n; i++)
      y += gsl_ran_binomial_pdf((unsigned)i, p0, (unsigned)n) <= d * rel;
    p = gsl_cdf_binomial_P((unsigned)k, p0, (unsigned)n);
    if (y > 0)
      p += gsl_cdf_binomial_Q((unsigned)(n - y), p0, (unsigned)n);
  } else {
    unsigned long y = 0;
    for (unsigned long i = 0; (double)i <= floor(m); i++)
      y += gsl_ran_binomial_pdf((unsigned)i, p0, (unsigned)n) <= d * rel;
    p = gsl_cdf_binomial_Q((unsigned)(k - 1), p0, (unsigned)n);
    if (y > 0)
      p += gsl_cdf_binomial_P((unsigned)(y - 1), p0, (unsigned)n);
  }
  return p < 1 ? p : 1;
}

int lr_fraction(unsigned long k, unsigned long n, double level, double p0, lr_fraction_result *r,
                lr_error *err)
{
  if (n == 0)
    return lr_error_set(err, LR_EINVAL, "a fraction needs n >= 1");
  if (k > n)
    return lr_error_set(err, LR_EINVAL, "k = %lu is larger than n = %lu", k, n);
  if (!(level > 0 && level < 1))
    return lr_error_set(err, LR_EINVAL, "confidence level %g is not in (0, 1)", level);
  if (!(p0 > 0 && p0 < 1))
    return lr_error_set(err, LR_EINVAL, "null proportion %g is not in (0, 1)", p0);
  double nn = (double)n, p = (double)k / nn, alpha = 1 - level;
  double z = gsl_cdf_ugaussian_Pinv(1 - alpha / 2), z2 = z * z;
  r->k = k;
  r->n = n;
  r->fraction = p;
  r->sd = sqrt(p * (1 - p) / nn);
  /* Wilson: (p + z^2/2n +- z sqrt(p(1-p)/n + z^2/4n^2)) / (1 + z^2/n). */
  double centre = (p + z2 / (2 * nn)) / (1 + z2 / nn);
  double half = z / (1 + z2 / nn) * sqrt(p * (1 - p) / nn + z2 / (4 * nn * nn));
  r->wilson_low = centre - half;
  r->wilson_high = centre + half;
  /* Clopper-Pearson from beta quantiles. */
  r->cp_low = k == 0 ? 0 : gsl_cdf_beta_Pinv(alpha / 2, (double)k, nn - (double)k + 1);
  r->cp_high = k == n ? 1 : gsl_cdf_beta_Pinv(1 - alpha / 2, (double)k + 1, nn - (double)k);
  r->p_binom = lr_binom_test(k, n, p0);
  return LR_OK;
}
