/* Exact pooling of group summaries (mean, sd, n) into the summary of the union of the groups. */
#ifndef LR_POOL_H
#define LR_POOL_H

#include "base/error.h"
#include "stats/ttest.h"

#include <stddef.h>

/* Pools k >= 1 summaries: N = sum n, M = sum n m / N,
   SS = sum (n - 1) s^2 + sum n (m - M)^2, sd = sqrt(SS / (N - 1)). */
int lr_pool(const lr_summary *groups, size_t k, lr_summary *out, lr_error *err);

#endif
