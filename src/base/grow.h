/* Growing an array in place: *p is replaced by a block of n elements (contents kept) and stays
   as it was when the allocation fails. */
#ifndef LR_GROW_H
#define LR_GROW_H

#include "base/error.h"

#include <stdlib.h>

static inline int lr_grow_double(double **p, size_t n)
{
  double *q = realloc(*p, n * sizeof *q);
  if (!q)
    return LR_ENOMEM;
  *p = q;
  return LR_OK;
}

static inline int lr_grow_int(int **p, size_t n)
{
  int *q = realloc(*p, n * sizeof *q);
  if (!q)
    return LR_ENOMEM;
  *p = q;
  return LR_OK;
}

#endif
