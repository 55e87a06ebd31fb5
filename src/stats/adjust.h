/* Multiple-testing adjustment of p-values: Holm and Benjamini-Hochberg, as R's p.adjust. */
#ifndef LR_ADJUST_H
#define LR_ADJUST_H

#include "base/error.h"

#include <stddef.h>

typedef enum { LR_ADJUST_HOLM, LR_ADJUST_BH } lr_adjust_method;

/* Writes the adjusted p-values of p[0..n-1] to q[0..n-1] (q may equal p). */
int lr_adjust(const double *p, size_t n, lr_adjust_method method, double *q, lr_error *err);

#endif
