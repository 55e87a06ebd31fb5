/* The paper's ring laws and their gradients. */
#include "fit/ringlaw.h"

#include <math.h>
#include <stddef.h>

double lr_ringlaw_v2(double r, double v_a, double mu_a, double b, double *grad)
{
  /* V = v_a u / sqrt(u^2 + v_a^2) with u = mu_a B r; D = (u^2 + v_a^2)^{3/2}:
     dV/dv_a = u^3 / D, dV/du = v_a^3 / D. */
  double u = mu_a * b * r, q = u * u + v_a * v_a, s = sqrt(q), d = q * s;
  if (grad) {
    double dvdu = v_a * v_a * v_a / d;
    grad[0] = u * u * u / d;
    grad[1] = dvdu * b * r;
    grad[2] = dvdu * mu_a * r;
  }
  return v_a * u / s;
}

double lr_ringlaw_v1(double r, double v_a, double mu_a, double *grad)
{
  double g[3];
  double v = lr_ringlaw_v2(r, v_a, mu_a, 1, grad ? g : NULL);
  if (grad) {
    grad[0] = g[0];
    grad[1] = g[1];
  }
  return v;
}

double lr_ringlaw_rms_radius(double r_in, double r_out)
{
  return sqrt((r_in * r_in + r_out * r_out) / 2);
}
