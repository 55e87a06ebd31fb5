/* Exact pooling of group summaries: within- plus between-group sums of squares. */
#include "stats/pool.h"

#include <math.h>

int lr_pool(const lr_summary *groups, size_t k, lr_summary *out, lr_error *err)
{
  if (k == 0)
    return lr_error_set(err, LR_EINVAL, "nothing to pool");
  double N = 0, M = 0, SS = 0;
  for (size_t g = 0; g < k; g++) {
    const lr_summary *s = &groups[g];
    if (!(s->n >= 1) || !isfinite(s->mean) || !(s->sd >= 0) || (s->n >= 2 && !isfinite(s->sd)))
      return lr_error_set(err, LR_EINVAL, "summary %zu is invalid (mean %g, sd %g, n %g)", g + 1,
                          s->mean, s->sd, s->n);
    N += s->n;
    M += s->n * s->mean;
  }
  M /= N;
  for (size_t g = 0; g < k; g++) {
    const lr_summary *s = &groups[g];
    SS += (s->n - 1) * s->sd * s->sd + s->n * (s->mean - M) * (s->mean - M);
  }
  if (N < 2)
    return lr_error_set(err, LR_EINVAL, "pooled n = %g: an sd needs n >= 2", N);
  out->n = N;
  out->mean = M;
  out->sd = sqrt(SS / (N - 1));
  return LR_OK;
}
