/* Wall-clock time for progress lines, flush intervals and benchmarks. */
#ifndef LR_CLOCK_H
#define LR_CLOCK_H

#include <time.h>

/* Seconds on the monotonic clock (from an arbitrary origin). */
static inline double lr_clock_now(void)
{
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

#endif
