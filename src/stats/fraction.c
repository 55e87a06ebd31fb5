/* Fractions: binomial sd, Wilson and Clopper-Pearson intervals, exact binomial test; two
   fractions compared (prop.test, Fisher). */
#include "stats/fraction.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <math.h>

double lr_fraction_binom_test(unsigned long k, unsigned long n, double p0)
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
  r->p_binom = lr_fraction_binom_test(k, n, p0);
  return LR_OK;
}

/* log P(a) of the hypergeometric law of the 2x2 table's first cell given its margins. */
static double log_hyper(unsigned long a, unsigned long n1, unsigned long n2, unsigned long m)
{
  return lgamma(n1 + 1.0) - lgamma(a + 1.0) - lgamma(n1 - a + 1.0) + lgamma(n2 + 1.0) - lgamma(m - a + 1.0) -
         lgamma(n2 - (m - a) + 1.0) - (lgamma(n1 + n2 + 1.0) - lgamma(m + 1.0) - lgamma(n1 + n2 - m + 1.0));
}

int lr_fraction_compare(unsigned long k1, unsigned long n1, unsigned long k2, unsigned long n2, double level,
                        lr_fraction_comparison *r, lr_error *err)
{
  if (n1 < 1 || n2 < 1 || k1 > n1 || k2 > n2)
    return lr_error_set(err, LR_EINVAL, "fractions %lu/%lu and %lu/%lu: need 0 <= k <= n and n >= 1", k1, n1, k2, n2);
  if (!(level > 0 && level < 1))
    return lr_error_set(err, LR_EINVAL, "confidence level %g is not in (0, 1)", level);
  double p1 = (double)k1 / n1, p2 = (double)k2 / n2, inv = 1.0 / n1 + 1.0 / n2;
  r->diff = p1 - p2;
  /* R prop.test: YATES = min(0.5, |delta| / sum(1/n)) */
  double yates = fmin(0.5, fabs(r->diff) / inv);
  double width = gsl_cdf_ugaussian_Pinv(0.5 + level / 2) * sqrt(p1 * (1 - p1) / n1 + p2 * (1 - p2) / n2) + yates * inv;
  r->ci_low = fmax(r->diff - width, -1), r->ci_high = fmin(r->diff + width, 1);
  unsigned long m = k1 + k2, n = n1 + n2;
  if (m == 0 || m == n)
    r->chisq = r->p_chisq = NAN;
  else {
    double p = (double)m / n, obs[4] = {k1, n1 - k1, k2, n2 - k2};
    double e[4] = {n1 * p, n1 * (1 - p), n2 * p, n2 * (1 - p)};
    r->chisq = 0;
    for (int i = 0; i < 4; i++)
      r->chisq += (fabs(obs[i] - e[i]) - yates) * (fabs(obs[i] - e[i]) - yates) / e[i];
    r->p_chisq = gsl_cdf_chisq_Q(r->chisq, 1);
  }
  /* Fisher: the tables with the margins of this one no more likely than it (R's relative
     tolerance 1e-7) */
  unsigned long lo = m > n2 ? m - n2 : 0, hi = m < n1 ? m : n1;
  double lobs = log_hyper(k1, n1, n2, m), sum = 0;
  for (unsigned long a = lo; a <= hi; a++) {
    double l = log_hyper(a, n1, n2, m);
    if (l <= lobs + log1p(1e-7))
      sum += exp(l);
  }
  r->p_fisher = fmin(1, sum);
  return LR_OK;
}
