/* A line by least squares against scipy 1.10.1's scipy.stats.linregress on the same points
   (slope, intercept, stderr, pvalue, rvalue^2), and a line through exact points. */
#include "stats/regress.h"
#include "tap.h"

#include <string.h>

int main(void)
{
  const double x[] = {1, 2, 3, 4, 5, 6}, y[] = {2.1, 3.9, 6.2, 7.8, 10.1, 12.2};
  lr_regress_result r;
  lr_error err = {""};
  TAP_OK(lr_regress_line(x, y, 6, &r, &err) == 0);
  tap_close(r.slope, 2.0199999999999996, 1e-12, "a rising line: slope (scipy linregress)");
  tap_close(r.intercept, -0.019999999999998685, 1e-12, "a rising line: intercept");
  tap_close(r.se, 0.042761798705987404, 1e-12, "a rising line: the slope's standard error");
  tap_close(r.p, 1.201360256021487e-06, 1e-15, "a rising line: the slope's two-sided p");
  tap_close(r.r2, 0.9982106661074999, 1e-12, "a rising line: R^2");
  const double xa[] = {0.5, 1, 2, 3, 6, 12, 24}, ya[] = {40, 55, 31, 62, 38, 47, 44};
  TAP_OK(lr_regress_line(xa, ya, 7, &r, &err) == 0);
  tap_close(r.slope, -0.05839776278993255, 1e-12, "no trend: slope (scipy linregress)");
  tap_close(r.se, 0.5521725412901425, 1e-12, "no trend: the slope's standard error");
  tap_close(r.p, 0.9198847405771335, 1e-12, "no trend: the slope's two-sided p");
  tap_close(r.r2, 0.002232041967100135, 1e-12, "no trend: R^2");
  const double ye[] = {3, 5, 7, 9};
  TAP_OK(lr_regress_line(x, ye, 4, &r, &err) == 0);
  tap_ok(r.slope == 2 && r.se == 0 && r.p == 0, "points on y = 2x + 1: slope 2, no error, p 0");
  tap_ok(lr_regress_line(x, y, 2, &r, &err) == LR_EINVAL && strstr(err.msg, "need 3"), "two points: an error");
  printf("# %s\n", err.msg);
  const double same[] = {4, 4, 4};
  tap_ok(lr_regress_line(same, y, 3, &r, &err) == LR_EINVAL && strstr(err.msg, "every x is 4"), "one x: an error");
  printf("# %s\n", err.msg);
  return tap_done();
}
