/* Benchmark: wall time of 10^5 bootstrap resamples of n = 50 (mean, BCa). Prints numbers;
   asserts nothing. */
#include "base/clock.h"
#include "stats/bootstrap.h"

#include <stdio.h>
#include <time.h>

int main(void)
{
  double x[50];
  for (int i = 0; i < 50; i++)
    x[i] = (i * 37 % 50) * 0.1;
  lr_boot_result r;
  lr_error err;
  const char *names[] = {"mean", "median"};
  lr_boot_stat stats[] = {LR_BOOT_MEAN, LR_BOOT_MEDIAN};
  for (int s = 0; s < 2; s++) {
    double a = lr_clock_now();
    if (lr_bootstrap(x, 50, NULL, 0, stats[s], LR_BOOT_BCA, 0.95, 100000, 1, &r, &err))
      return fprintf(stderr, "bench-bootstrap: %s\n", err.msg), 1;
    double sec = lr_clock_now() - a;
    printf("bootstrap %-6s n=50 reps=100000 bca: %.3f s wall (%.2e resamples/s)\n", names[s], sec,
           1e5 / sec);
  }
  return 0;
}
