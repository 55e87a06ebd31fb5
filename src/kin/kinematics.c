/* Tissue kinematics: texture, strain, rearrangement rate, elongation, tau, flow modes. */
#include "kin/kinematics.h"

#include <math.h>

lr_sym2 lr_kin_texture(double cx, double cy, const double *nbr, int n)
{
  lr_sym2 m = {0, 0, 0};
  for (int k = 0; k < n; k++)
    m = lr_sym2_add(m, lr_sym2_outer(nbr[2 * k] - cx, nbr[2 * k + 1] - cy));
  return n > 0 ? lr_sym2_scale(m, 1.0 / n) : (lr_sym2){NAN, NAN, NAN};
}

lr_sym2 lr_kin_strain(lr_sym2 m, double m0)
{
  return (lr_sym2){(m.xx - m0) / (2 * m0), m.xy / (2 * m0), (m.yy - m0) / (2 * m0)};
}

double lr_kin_hex_m0(double a0) { return 0.5 * (2 * a0 / sqrt(3)); }

double lr_kin_kernel(double dx, double dy, double sigma, double cutoff)
{
  double d2 = dx * dx + dy * dy;
  if (d2 >= cutoff * cutoff)
    return 0;
  return exp(-0.5 * d2 / (sigma * sigma)) / (sqrt(2 * M_PI) * sigma);
}

lr_sym2 lr_kin_rearrangement_rate(lr_sym2 m, lr_sym2 t)
{
  return lr_sym2_scale(lr_sym2_solve_sym(m, t), -0.5);
}

lr_sym2 lr_kin_boundary_moment(const double *xy, int n, double cx, double cy)
{
  lr_sym2 s = {0, 0, 0};
  for (int k = 0; k < n; k++) {
    const double *p = xy + 2 * k, *q = xy + 2 * ((k + 1) % n);
    double ux = p[0] - cx, uy = p[1] - cy, dx = q[0] - p[0], dy = q[1] - p[1];
    double len = sqrt(dx * dx + dy * dy);
    lr_sym2 e = {ux * ux + ux * dx + dx * dx / 3, 0.5 * (ux * dy + uy * dx) + dx * dy / 3 + ux * uy,
                 uy * uy + uy * dy + dy * dy / 3};
    s = lr_sym2_add(s, lr_sym2_scale(e, len));
  }
  return s;
}

int lr_kin_cell_gradient(const double *xy, const double *v, int n, double g[4])
{
  double a = 0, s[4] = {0, 0, 0, 0};
  for (int k = 0; k < n; k++) {
    const double *p = xy + 2 * ((k + n - 1) % n), *x = xy + 2 * k, *q = xy + 2 * ((k + 1) % n), *vk = v + 2 * k;
    double cx = 0.5 * (q[1] - p[1]), cy = -0.5 * (q[0] - p[0]);
    s[0] += vk[0] * cx, s[1] += vk[0] * cy, s[2] += vk[1] * cx, s[3] += vk[1] * cy;
    a += x[0] * q[1] - q[0] * x[1];
  }
  a *= 0.5;
  int ok = a > 0 && isfinite(s[0] + s[1] + s[2] + s[3]);
  for (int k = 0; k < 4; k++)
    g[k] = ok ? s[k] / a : NAN;
  return ok;
}

double lr_kin_elongation(lr_sym2 i)
{
  double l1, l2;
  lr_sym2_eigen(i, &l1, &l2);
  return 0.5 * log(l1 / l2);
}

double lr_kin_slope(const double *x, const double *y, size_t n, int intercept, double *r2,
                    double *icept)
{
  double mx = 0, my = 0;
  for (size_t i = 0; i < n; i++)
    mx += x[i] / n, my += y[i] / n;
  double sxy = 0, sxx = 0, b = 0;
  for (size_t i = 0; i < n; i++) {
    double dx = intercept ? x[i] - mx : x[i], dy = intercept ? y[i] - my : y[i];
    sxy += dx * dy, sxx += dx * dx;
  }
  double slope = sxx > 0 ? sxy / sxx : NAN;
  if (intercept)
    b = my - slope * mx;
  double res = 0, tot = 0;
  for (size_t i = 0; i < n; i++) {
    double e = y[i] - (b + slope * x[i]);
    res += e * e, tot += (y[i] - my) * (y[i] - my);
  }
  if (r2)
    *r2 = tot > 0 ? 1 - res / tot : NAN;
  if (icept)
    *icept = b;
  return slope;
}

const char *lr_kin_mode_name(lr_mode m)
{
  static const char *names[] = {"ODR", "SDR", "unstable", "oscillating"};
  return names[m];
}

/* Sign of the mean, the share of frames agreeing with it, and the sign reversals. */
static void ring_signs(const double *w, size_t n, int *sign, double *agree, int *reversals)
{
  double mean = 0, rms = 0;
  for (size_t i = 0; i < n; i++)
    mean += w[i] / n, rms += w[i] * w[i] / n;
  rms = sqrt(rms);
  *sign = mean > 0 ? 1 : mean < 0 ? -1 : 0;
  size_t same = 0;
  int last = 0;
  *reversals = 0;
  for (size_t i = 0; i < n; i++) {
    same += (w[i] > 0 ? 1 : w[i] < 0 ? -1 : 0) == *sign;
    if (fabs(w[i]) < 0.1 * rms)
      continue;
    int s = w[i] > 0 ? 1 : -1;
    if (last != 0 && s != last)
      (*reversals)++;
    last = s;
  }
  *agree = n ? (double)same / n : 0;
}

double lr_kin_ring_agreement(const double *w, size_t n)
{
  int sign, reversals;
  double agree;
  ring_signs(w, n, &sign, &agree, &reversals);
  return agree;
}

lr_mode lr_kin_mode(const double *w0, const double *w1, size_t n)
{
  int s0, s1, r0, r1;
  double a0, a1;
  ring_signs(w0, n, &s0, &a0, &r0);
  ring_signs(w1, n, &s1, &a1, &r1);
  if (a0 >= 0.8 && a1 >= 0.8 && s0 != 0 && s1 != 0)
    return s0 != s1 ? LR_MODE_ODR : LR_MODE_SDR;
  return (r0 >= 3 || r1 >= 3) ? LR_MODE_OSCILLATING : LR_MODE_UNSTABLE;
}

int lr_kin_window(const double *time, int nf, double from, double to, int *f0, int *f1)
{
  *f0 = *f1 = -1;
  for (int f = 0; f < nf; f++)
    if (time[f] >= from - 1e-9 && time[f] <= to + 1e-9) {
      if (*f0 < 0)
        *f0 = f;
      *f1 = f;
    }
  return *f0 >= 0 && *f1 > *f0 ? 0 : -1;
}
