/* One-way ANOVA: classic F = MS_between / MS_within, and Welch (1951) as in R's oneway.test. */
#include "stats/anova.h"

#include "stats/describe.h"

#include <gsl/gsl_cdf.h>
#include <math.h>
#include <stdlib.h>

int lr_anova_oneway(const double *const *groups, const size_t *ns, size_t k, int welch,
                    lr_anova_result *r, lr_error *err)
{
  if (k < 2)
    return lr_error_set(err, LR_EINVAL, "ANOVA needs at least 2 groups (got %zu)", k);
  double *m = malloc(2 * k * sizeof *m);
  if (!m)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  double *v = m + k;
  double ntot = 0, grand = 0;
  for (size_t g = 0; g < k; g++) {
    if (ns[g] < 2) {
      free(m);
      return lr_error_set(err, LR_EINVAL, "ANOVA group %zu has %zu value(s): each needs >= 2", g + 1,
                          ns[g]);
    }
    m[g] = lr_describe_mean(groups[g], ns[g]);
    double sd = lr_describe_sd(groups[g], ns[g]);
    v[g] = sd * sd;
    ntot += (double)ns[g];
    grand += (double)ns[g] * m[g];
  }
  grand /= ntot;
  r->welch = welch;
  if (!welch) {
    double ssb = 0, ssw = 0;
    for (size_t g = 0; g < k; g++) {
      ssb += (double)ns[g] * (m[g] - grand) * (m[g] - grand);
      ssw += ((double)ns[g] - 1) * v[g];
    }
    r->df1 = (double)k - 1;
    r->df2 = ntot - (double)k;
    r->F = (ssb / r->df1) / (ssw / r->df2);
  } else {
    /* Welch: weights w_g = n_g / s_g^2, weighted mean, and the df correction term. */
    double sw = 0, mw = 0, tmp = 0, num = 0;
    for (size_t g = 0; g < k; g++) {
      if (v[g] == 0) {
        free(m);
        return lr_error_set(err, LR_EINVAL, "Welch ANOVA: group %zu has zero variance", g + 1);
      }
      sw += (double)ns[g] / v[g];
    }
    for (size_t g = 0; g < k; g++)
      mw += (double)ns[g] / v[g] * m[g];
    mw /= sw;
    for (size_t g = 0; g < k; g++) {
      double w = (double)ns[g] / v[g];
      tmp += (1 - w / sw) * (1 - w / sw) / ((double)ns[g] - 1);
      num += w * (m[g] - mw) * (m[g] - mw);
    }
    double kk = (double)k;
    tmp /= kk * kk - 1;
    r->df1 = kk - 1;
    r->df2 = 1 / (3 * tmp);
    r->F = num / ((kk - 1) * (1 + 2 * (kk - 2) * tmp));
  }
  free(m);
  if (!isfinite(r->F))
    return lr_error_set(err, LR_EINVAL, "ANOVA: all groups have zero variance, F is undefined");
  r->p = gsl_cdf_fdist_Q(r->F, r->df1, r->df2);
  return LR_OK;
}
