/* p-value adjustment against R 4.2.2: p.adjust(c(0.01, 0.04, 0.03, 0.005, 0.04, 0.2, 0.5), m)
   for m = "holm" and "BH" (the vector has a tie). */
#include "stats/adjust.h"
#include "tap.h"

int main(void)
{
  const double p[] = {0.01, 0.04, 0.03, 0.005, 0.04, 0.2, 0.5};
  const double holm[] = {0.06, 0.16, 0.15, 0.035, 0.16, 0.4, 0.5};
  const double bh[] = {0.035, 0.056, 0.056, 0.035, 0.056, 0.233333333333333, 0.5};
  double q[7];
  lr_error err;
  TAP_OK(lr_adjust(p, 7, LR_ADJUST_HOLM, q, &err) == 0);
  for (int i = 0; i < 7; i++)
    tap_close(q[i], holm[i], 1e-12, "holm");
  TAP_OK(lr_adjust(p, 7, LR_ADJUST_BH, q, &err) == 0);
  for (int i = 0; i < 7; i++)
    tap_close(q[i], bh[i], 1e-12, "bh");
  const double bad[] = {0.1, 1.5};
  TAP_OK(lr_adjust(bad, 2, LR_ADJUST_BH, q, &err) != 0);
  return tap_done();
}
