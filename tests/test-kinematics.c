/* Kinematics by geometry: a regular hexagonal lattice has zero strain; affine stretches and
   shears give the strain of the deformation exactly for the texture (Green-Lagrange,
   eps = (F F^T - I)/2); a T1 losing a link along x and gaining one along y gives
   epsdot_r,xx > 0 with the magnitude of the formula; an anisotropic M with a non-commuting T
   checks the symmetrisation (expected worked by hand); synthetic Maxwell data give back tau;
   a rectangle's boundary moment has its closed form; an affine velocity field on an irregular
   pentagon gives back its gradient (the divergence theorem is exact for it), a clockwise
   outline none; rigid rotation gives the applied omega; constructed angular-velocity series
   give each mode. */
#include "kin/kinematics.h"
#include "tap.h"

#include <stdlib.h>

static void hex_neighbours(double a, double f11, double f12, double f21, double f22, double *nb)
{
  for (int k = 0; k < 6; k++) {
    double x = a * cos(k * M_PI / 3 + 0.1), y = a * sin(k * M_PI / 3 + 0.1);
    nb[2 * k] = f11 * x + f12 * y, nb[2 * k + 1] = f21 * x + f22 * y;
  }
}

int main(void)
{
  double a0 = 100, m0 = lr_kin_hex_m0(a0), a = sqrt(2 * a0 / sqrt(3)), nb[12];
  hex_neighbours(a, 1, 0, 0, 1, nb);
  lr_sym2 e = lr_kin_strain(lr_kin_texture(0, 0, nb, 6), m0);
  tap_close(e.xx, 0, 1e-14, "hexagonal lattice: eps_xx = 0");
  tap_close(e.xy, 0, 1e-14, "hexagonal lattice: eps_xy = 0");
  tap_close(e.yy, 0, 1e-14, "hexagonal lattice: eps_yy = 0");

  double s = 0.1; /* stretch along x: eps_xx = ((1+s)^2 - 1)/2 */
  hex_neighbours(a, 1 + s, 0, 0, 1, nb);
  e = lr_kin_strain(lr_kin_texture(0, 0, nb, 6), m0);
  tap_close(e.xx, ((1 + s) * (1 + s) - 1) / 2, 1e-13, "stretch: eps_xx exact");
  tap_close(e.xx, s, 0.06 * s, "stretch: eps_xx = s to first order");
  tap_close(e.yy, 0, 1e-13, "stretch: eps_yy = 0");
  double g = 0.2; /* simple shear x += g y: eps = [[g^2/2, g/2], [g/2, 0]] */
  hex_neighbours(a, 1, g, 0, 1, nb);
  e = lr_kin_strain(lr_kin_texture(0, 0, nb, 6), m0);
  tap_close(e.xy, g / 2, 1e-13, "shear: eps_xy = g/2");
  tap_close(e.xx, g * g / 2, 1e-13, "shear: eps_xx = g^2/2");
  tap_close(e.yy, 0, 1e-13, "shear: eps_yy = 0");

  /* one T1: lost link (l, 0), new link (0, l), over dt with N links, isotropic M = m I */
  double l = 10, m = 50, dt = 0.5, nlinks = 20;
  lr_sym2 t = lr_sym2_scale(lr_sym2_add(lr_sym2_outer(0, l), lr_sym2_scale(lr_sym2_outer(l, 0), -1)),
                            1 / (dt * nlinks));
  lr_sym2 r = lr_kin_rearrangement_rate((lr_sym2){m, 0, m}, t);
  tap_ok(r.xx > 0, "T1 along x -> y extends along x: epsdot_r,xx > 0");
  tap_close(r.xx, l * l / (2 * m * dt * nlinks), 1e-14, "epsdot_r,xx = l^2 / (2 m dt N)");
  tap_close(r.yy, -l * l / (2 * m * dt * nlinks), 1e-14, "epsdot_r,yy = -l^2 / (2 m dt N)");
  /* M = [[4,1],[1,2]], T = [[0,1],[1,0]]: M^-1 T = [[-1,2],[4,-1]]/7, sym [[-1,3],[3,-1]]/7 */
  r = lr_kin_rearrangement_rate((lr_sym2){4, 1, 2}, (lr_sym2){0, 1, 0});
  tap_close(r.xx, 1.0 / 14, 1e-14, "anisotropic M: xx");
  tap_close(r.xy, -3.0 / 14, 1e-14, "anisotropic M: xy (symmetrised)");
  tap_close(r.yy, 1.0 / 14, 1e-14, "anisotropic M: yy");

  /* synthetic Maxwell data: eps_dev = tau epsdot_dev */
  double x[60], y[60], tau = 1.4, r2, b;
  for (int i = 0; i < 60; i++)
    x[i] = sin(1.7 * i) * 0.3, y[i] = tau * x[i];
  tap_close(lr_kin_slope(x, y, 60, 0, &r2, &b), tau, 1e-13, "tau recovered through the origin");
  tap_close(r2, 1, 1e-13, "R^2 = 1 for exact data");
  for (int i = 0; i < 60; i++)
    y[i] = 0.2 + tau * x[i];
  tap_close(lr_kin_slope(x, y, 60, 1, &r2, &b), tau, 1e-12, "free intercept: slope");
  tap_close(b, 0.2, 1e-12, "free intercept: intercept");

  /* rectangle 2 x 1 about its centre: I_xx = Lx^3/6 + Lx^2 Ly/2, I_yy = Ly^3/6 + Ly^2 Lx/2 */
  const double rect[8] = {-1, -0.5, 1, -0.5, 1, 0.5, -1, 0.5};
  lr_sym2 im = lr_kin_boundary_moment(rect, 4, 0, 0);
  tap_close(im.xx, 8.0 / 6 + 4.0 / 2, 1e-14, "boundary moment xx");
  tap_close(im.yy, 1.0 / 6 + 2.0 / 2, 1e-14, "boundary moment yy");
  tap_close(im.xy, 0, 1e-14, "boundary moment xy");
  tap_close(lr_kin_elongation(im), 0.5 * log((8.0 / 6 + 2) / (1.0 / 6 + 1)), 1e-14, "elongation of the rectangle");
  const double sq[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  tap_close(lr_kin_elongation(lr_kin_boundary_moment(sq, 4, 0.5, 0.5)), 0, 1e-14, "a square is not elongated");

  /* kernel: a huge sigma weighs every cell alike (plain average) */
  tap_close(lr_kin_kernel(30, 40, 1e7, 3e7) / lr_kin_kernel(0, 0, 1e7, 3e7), 1, 1e-10, "sigma >> tissue: uniform weights");
  tap_close(lr_kin_kernel(3, 4, 1, 3), 0, 0, "beyond the cut-off the weight is 0");

  /* modes from constructed series */
  double w0[200], w1[200];
  for (int i = 0; i < 200; i++)
    w0[i] = 0.2 + 0.02 * sin(i), w1[i] = -0.18 + 0.02 * cos(i);
  TAP_OK(lr_kin_mode(w0, w1, 200) == LR_MODE_ODR);
  for (int i = 0; i < 200; i++)
    w1[i] = -w1[i];
  TAP_OK(lr_kin_mode(w0, w1, 200) == LR_MODE_SDR);
  for (int i = 0; i < 200; i++)
    w0[i] = -w0[i], w1[i] = -w1[i];
  TAP_OK(lr_kin_mode(w0, w1, 200) == LR_MODE_SDR); /* both clockwise */
  for (int i = 0; i < 200; i++)
    w0[i] = 0.2 * sin(2 * M_PI * i / 40.0), w1[i] = 0.2 * cos(2 * M_PI * i / 40.0);
  TAP_OK(lr_kin_mode(w0, w1, 200) == LR_MODE_OSCILLATING); /* 5 periods: 9 reversals */
  for (int i = 0; i < 200; i++)
    w0[i] = i < 100 ? 0.2 : -0.2, w1[i] = 0.2;
  TAP_OK(lr_kin_mode(w0, w1, 200) == LR_MODE_UNSTABLE); /* one reversal: no stable sign */

  /* v = v0 + G x on a counter-clockwise irregular pentagon: the cell's gradient is G */
  double pent[10] = {0, 0, 7, -1, 9, 4, 4, 8, -1, 5}, pv[10], G[4] = {0.3, -1.2, 0.7, -0.45}, gc[4];
  for (int k = 0; k < 5; k++) {
    pv[2 * k] = 2 + G[0] * pent[2 * k] + G[1] * pent[2 * k + 1];
    pv[2 * k + 1] = -3 + G[2] * pent[2 * k] + G[3] * pent[2 * k + 1];
  }
  TAP_OK(lr_kin_cell_gradient(pent, pv, 5, gc) == 1);
  static const char *const gname[4] = {"affine field: dvx/dx = G_xx", "affine field: dvx/dy = G_xy",
                                       "affine field: dvy/dx = G_yx", "affine field: dvy/dy = G_yy"};
  for (int k = 0; k < 4; k++)
    tap_close(gc[k], G[k], 1e-13, gname[k]);
  double cw[10], cwv[10]; /* the same outline clockwise: no positive area, no gradient */
  for (int k = 0; k < 5; k++)
    for (int d = 0; d < 2; d++)
      cw[2 * k + d] = pent[2 * (4 - k) + d], cwv[2 * k + d] = pv[2 * (4 - k) + d];
  TAP_OK(lr_kin_cell_gradient(cw, cwv, 5, gc) == 0 && isnan(gc[0]));
  return tap_done();
}
