/* The ring laws: closed-form limits (V1 -> v_a for r >> v_a/mu_a, V1 ~ mu_a r for r << it,
   V1 = v_a/sqrt 2 at r = v_a/mu_a), V2 at B = 1 equals V1, gradients against central finite
   differences. */
#include "fit/ringlaw.h"
#include "tap.h"

int main(void)
{
  double va = 32.9, mua = 0.265, rc = va / mua;
  tap_close(lr_ringlaw_v1(1e6 * rc, va, mua, NULL), va, 1e-9, "V1 -> v_a for r >> r_c");
  tap_close(lr_ringlaw_v1(1e-6 * rc, va, mua, NULL) / (mua * 1e-6 * rc), 1, 1e-9, "V1 ~ mu_a r for r << r_c");
  tap_close(lr_ringlaw_v1(rc, va, mua, NULL), va / sqrt(2), 1e-12, "V1(r_c) = v_a / sqrt(2)");
  tap_close(lr_ringlaw_v2(95, va, mua, 1, NULL), lr_ringlaw_v1(95, va, mua, NULL), 1e-14, "V2(B=1) = V1");
  tap_close(lr_ringlaw_v2(95, va, mua, 0.5, NULL), lr_ringlaw_v1(47.5, va, mua, NULL), 1e-14,
            "V2(B, r) = V1(B r)");
  tap_close(lr_ringlaw_rms_radius(90, 100), sqrt((8100.0 + 10000.0) / 2), 1e-14, "rms radius");

  double th[3] = {va, mua, 0.7}, g[3];
  const char *names[3] = {"dV2/dv_a", "dV2/dmu_a", "dV2/dB"};
  for (double r = 20; r <= 500; r *= 3) {
    lr_ringlaw_v2(r, th[0], th[1], th[2], g);
    for (int k = 0; k < 3; k++) {
      double p[3] = {th[0], th[1], th[2]}, m[3] = {th[0], th[1], th[2]}, h = 1e-6 * th[k];
      p[k] += h;
      m[k] -= h;
      double fd = (lr_ringlaw_v2(r, p[0], p[1], p[2], NULL) - lr_ringlaw_v2(r, m[0], m[1], m[2], NULL)) / (2 * h);
      tap_close(g[k], fd, 1e-6 * (fabs(fd) + 1e-3) / (fabs(fd) > 1 ? fabs(fd) : 1), names[k]);
    }
  }
  double g1[2];
  lr_ringlaw_v1(150, va, mua, g1);
  lr_ringlaw_v2(150, va, mua, 1, g);
  TAP_OK(g1[0] == g[0] && g1[1] == g[1]);
  return tap_done();
}
