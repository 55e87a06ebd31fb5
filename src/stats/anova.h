/* One-way analysis of variance: the classic F test and Welch's test for unequal variances. */
#ifndef LR_ANOVA_H
#define LR_ANOVA_H

#include "base/error.h"

#include <stddef.h>

typedef struct {
  int welch; /* 1 when Welch's heteroscedastic F test ran (R's oneway.test default) */
  double F, df1, df2, p;
} lr_anova_result;

/* Tests equality of the means of k >= 2 groups; groups[g] holds ns[g] >= 2 values. */
int lr_anova_oneway(const double *const *groups, const size_t *ns, size_t k, int welch,
                    lr_anova_result *r, lr_error *err);

#endif
