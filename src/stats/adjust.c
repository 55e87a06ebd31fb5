/* Holm's step-down and Benjamini-Hochberg step-up adjustments (R's p.adjust, same tie rule). */
#include "stats/adjust.h"

#include <math.h>
#include <stdlib.h>

typedef struct {
  double p;
  size_t i;
} item;

static int by_p_then_index(const void *a, const void *b)
{
  const item *x = a, *y = b;
  if (x->p != y->p)
    return x->p < y->p ? -1 : 1;
  return x->i < y->i ? -1 : (x->i > y->i);
}

int lr_adjust(const double *p, size_t n, lr_adjust_method method, double *q, lr_error *err)
{
  if (n == 0)
    return LR_OK;
  for (size_t i = 0; i < n; i++)
    if (!(p[i] >= 0 && p[i] <= 1))
      return lr_error_set(err, LR_EINVAL, "p-value %zu (%g) is not in [0, 1]", i + 1, p[i]);
  item *o = malloc(n * sizeof *o);
  if (!o)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t i = 0; i < n; i++)
    o[i] = (item){p[i], i};
  qsort(o, n, sizeof *o, by_p_then_index);
  double nn = (double)n;
  if (method == LR_ADJUST_HOLM) {
    /* q_(i) = max_{j <= i} min(1, (n - j + 1) p_(j)) over increasing p. */
    double run = 0;
    for (size_t j = 0; j < n; j++) {
      double v = (nn - (double)j) * o[j].p;
      run = v > run ? v : run;
      o[j].p = run < 1 ? run : 1;
    }
  } else {
    /* q_(i) = min_{j >= i} min(1, n / j p_(j)); R orders decreasing p, ties by position. */
    double run = INFINITY;
    for (size_t j = n; j-- > 0;) {
      double v = nn / (double)(j + 1) * o[j].p;
      run = v < run ? v : run;
      o[j].p = run < 1 ? run : 1;
    }
  }
  for (size_t j = 0; j < n; j++)
    q[o[j].i] = o[j].p;
  free(o);
  return LR_OK;
}
