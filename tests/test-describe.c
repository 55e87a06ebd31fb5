/* Descriptive statistics against R 4.2.2 on PlantGrowth$weight[group == "ctrl"]:
   mean 5.032, sd 0.583091378392406, median 5.155, min 4.17, max 6.11. */
#include "stats/describe.h"
#include "tap.h"

int main(void)
{
  const double x[] = {4.17, 5.58, 5.18, 6.11, 4.50, 4.61, 5.17, 4.53, 5.33, 5.14};
  lr_describe_result d;
  TAP_OK(lr_describe(x, 10, &d) == 0);
  TAP_OK(d.n == 10);
  tap_close(d.mean, 5.032, 1e-12, "mean");
  tap_close(d.sd, 0.583091378392406, 1e-11, "sd");
  tap_close(d.sem, 0.583091378392406 / sqrt(10), 1e-11, "sem");
  tap_close(d.median, 5.155, 1e-12, "median of an even count");
  tap_close(d.min, 4.17, 0, "min");
  tap_close(d.max, 6.11, 0, "max");
  TAP_OK(x[0] == 4.17 && x[3] == 6.11); /* input untouched */
  const double odd[] = {3, 1, 2};
  TAP_OK(lr_describe(odd, 3, &d) == 0);
  tap_close(d.median, 2, 0, "median of an odd count");
  tap_close(d.sd, 1, 1e-15, "sd of 1,2,3 is 1");
  TAP_OK(lr_describe(odd, 1, &d) == 0);
  TAP_OK(isnan(d.sd));
  TAP_OK(lr_describe(odd, 0, &d) != 0);
  return tap_done();
}
