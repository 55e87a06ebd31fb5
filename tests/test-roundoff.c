/* Precision of printed numbers: half a unit of the last digit (closed form). */
#include "stats/roundoff.h"
#include "tap.h"

int main(void)
{
  tap_close(lr_roundoff_halfunit("0.04"), 0.005, 1e-15, "0.04");
  tap_close(lr_roundoff_halfunit("6.6e-8"), 0.5e-9, 1e-15, "6.6e-8");
  tap_close(lr_roundoff_halfunit("1.6E-7"), 0.5e-8, 1e-15, "1.6E-7");
  tap_close(lr_roundoff_halfunit("100"), 0.5, 1e-15, "100");
  tap_close(lr_roundoff_halfunit("17.7"), 0.05, 1e-15, "17.7");
  tap_close(lr_roundoff_halfunit("-2.50"), 0.005, 1e-15, "-2.50");
  TAP_OK(isnan(lr_roundoff_halfunit("abc")));
  TAP_OK(lr_roundoff_matches(0.0395, "0.04"));
  TAP_OK(!lr_roundoff_matches(0.0142, "0.04"));
  TAP_OK(lr_roundoff_matches(1.6246e-7, "1.6e-7"));
  TAP_OK(!lr_roundoff_matches(6.12e-7, "6.6e-8"));
  TAP_OK(lr_roundoff_matches(0.05184, "0.05"));
  TAP_OK(!lr_roundoff_matches(0.0867, "0.08"));
  return tap_done();
}
