/* Two doubles, a point or vector (x, y), in one 128-bit register (the GCC and Clang vector
   extension: SSE2 on x86-64, NEON on ARM): the per-vertex and per-edge pairs of the hot loops in
   one instruction each instead of two. Lane by lane the arithmetic is that of the scalar code,
   so the results are the same bits. */
#ifndef LR_VEC2_H
#define LR_VEC2_H

#include <stddef.h>
#include <string.h>

typedef double lr_v2 __attribute__((vector_size(16)));

/* Pair i of an array of pairs (p[2 i], p[2 i + 1]); no alignment needed. */
static inline lr_v2 lr_v2_get(const double *p, int i)
{
  lr_v2 v;
  memcpy(&v, p + 2 * (size_t)i, sizeof v);
  return v;
}

static inline void lr_v2_set(double *p, int i, lr_v2 v) { memcpy(p + 2 * (size_t)i, &v, sizeof v); }

/* a . b, as a[0] * b[0] + a[1] * b[1] */
static inline double lr_v2_dot(lr_v2 a, lr_v2 b)
{
  lr_v2 c = a * b;
  return c[0] + c[1];
}

#endif
