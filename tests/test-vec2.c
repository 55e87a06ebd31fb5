/* base/vec2.h: the pair operations are, lane by lane, the scalar arithmetic (the claim behind
   the simulator's "same bits" after its loops moved to pairs). Expected values are the scalar
   expressions themselves, written out; a build that contracted a * b + c into a fused
   multiply-add, or reordered the dot product, would differ in the last bit for some of these
   random operands. */
#include "base/vec2.h"
#include "tap.h"

#include <gsl/gsl_rng.h>
#include <string.h>

int main(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 42);
  double buf[9]; /* pairs at an odd offset: not 16-byte aligned */
  int dot_same = 1, lane_same = 1, scale_same = 1, trip = 1;
  for (int k = 0; k < 100000; k++) {
    double a0 = 200 * (gsl_rng_uniform(r) - 0.5), a1 = 200 * (gsl_rng_uniform(r) - 0.5);
    double b0 = 1e-3 * (gsl_rng_uniform(r) - 0.5), b1 = 1e3 * (gsl_rng_uniform(r) - 0.5);
    double s = gsl_rng_uniform(r) * 7 - 3;
    buf[1] = a0, buf[2] = a1, buf[3] = b0, buf[4] = b1;
    lr_v2 a = lr_v2_get(buf + 1, 0), b = lr_v2_get(buf + 1, 1);
    double d = lr_v2_dot(a, b), want = a0 * b0 + a1 * b1;
    dot_same &= memcmp(&d, &want, sizeof d) == 0;
    lr_v2 c = a - s * b + a * b; /* as x: a0 - s * b0 + a0 * b0 */
    double c0 = a0 - s * b0 + a0 * b0, c1 = a1 - s * b1 + a1 * b1;
    lane_same &= memcmp(&c[0], &c0, sizeof c0) == 0 && memcmp(&c[1], &c1, sizeof c1) == 0;
    lr_v2 q = c / s;
    double q0 = c0 / s, q1 = c1 / s;
    scale_same &= memcmp(&q[0], &q0, sizeof q0) == 0 && memcmp(&q[1], &q1, sizeof q1) == 0;
    lr_v2_set(buf + 5, 0, c);
    trip &= memcmp(buf + 5, &c0, sizeof c0) == 0 && memcmp(buf + 6, &c1, sizeof c1) == 0;
  }
  gsl_rng_free(r);
  tap_ok(dot_same, "lr_v2_dot(a, b) is a0 b0 + a1 b1 bit for bit (1e5 random pairs)");
  tap_ok(lane_same, "pair arithmetic is the scalar arithmetic lane by lane");
  tap_ok(scale_same, "division by a scalar too");
  tap_ok(trip, "lr_v2_set and lr_v2_get at unaligned addresses keep the pair");
  return tap_done();
}
