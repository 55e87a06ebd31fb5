/* A fraction k/n with the paper's +- (binomial sd), Wilson and Clopper-Pearson intervals and the
   exact binomial test; two fractions compared (two-proportion chi-square, Fisher's exact test). */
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
double lr_fraction_binom_test(unsigned long k, unsigned long n, double p0);

/* Two fractions k1/n1 and k2/n2 compared, as R does it. */
typedef struct {
  double diff, ci_low, ci_high; /* k1/n1 - k2/n2 and its interval with Yates' continuity
                                   correction (R prop.test), clipped to [-1, 1] */
  double chisq, p_chisq;        /* Pearson's chi-square with Yates' correction, 1 df (R prop.test);
                                   NaN when every trial succeeded or every one failed */
  double p_fisher;              /* Fisher's exact test, two-sided (R fisher.test) */
} lr_fraction_comparison;

/* Compares k1 of n1 with k2 of n2 (n1, n2 >= 1) at confidence level `level`. */
int lr_fraction_compare(unsigned long k1, unsigned long n1, unsigned long k2, unsigned long n2, double level,
                        lr_fraction_comparison *r, lr_error *err);

#endif
