/* Two-group comparisons as a table: each row a quantity of group a against group b (mean, sd,
   n of each), the test named and its two-sided p, adjusted over the table by Holm's method. */
#ifndef LR_COMPARISON_H
#define LR_COMPARISON_H

#include "base/error.h"

#include <stddef.h>

typedef struct {
  char quantity[32];
  char group_a[80], group_b[80];
  double mean_a, sd_a, mean_b, sd_b; /* a fraction's sd is sqrt(f (1 - f) / n), the paper's +- */
  size_t n_a, n_b;
  char test[48];
  double p, p_adjusted; /* NaN when the test is undefined (fewer than 2 values in a group, ...) */
} lr_comparison;

/* Welch's t-test of the finite values of a and b. */
void lr_comparison_samples(lr_comparison *c, const char *quantity, const char *ga, const double *a, size_t na,
                           const char *gb, const double *b, size_t nb);

/* Fisher's exact test of k_a of n_a against k_b of n_b. */
void lr_comparison_counts(lr_comparison *c, const char *quantity, const char *ga, size_t ka, size_t na,
                          const char *gb, size_t kb, size_t nb);

/* Holm's adjustment over the rows whose p is defined. */
int lr_comparison_adjust(lr_comparison *rows, size_t n, lr_error *err);

/* Writes the TSV whole: quantity group_a mean_a sd_a n_a group_b mean_b sd_b n_b test p p_adjusted. */
int lr_comparison_write(const char *path, const lr_comparison *rows, size_t n, lr_error *err);

#endif
