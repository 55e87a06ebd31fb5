/* A fraction k/n with the paper's +- (binomial sd), Wilson and Clopper-Pearson intervals and the
   exact binomial test. */
#ifndef LR_FRACTION_H
#define LR_FRACTION_H

#include "base/error.h"

#include <stddef.h>

typedef struct {
  unsigned long k, n;
  double fraction;                /* k / n */
  double sd;                      /* sqrt(p (1 - p) / n): the paper's +- */
  double wilson_low, wilson_high; /* score interval, no continuity correction (R prop.test(correct=FALSE)) */
  double cp_low, cp_high;         /* Clopper-Pearson exact interval (R binom.test) */
  double p_binom;                 /* exact two-sided binomial test of p = p0 (R binom.test) */
} lr_fraction_result;

/* Describes k successes out of n >= 1 trials at confidence level `level`, testing p = p0. */
int lr_fraction(unsigned long k, unsigned long n, double level, double p0, lr_fraction_result *r,
                lr_error *err);

/* Exact two-sided binomial test p-value of k out of n against p0, by R's rule: sum the
   probabilities of all outcomes no more likely than k (relative tolerance 1e-7). */
double lr_binom_test(unsigned long k, unsigned long n, double p0);

#endif
