/* Symmetric 2x2 tensors. */
#include "kin/tensor.h"

#include <math.h>

lr_sym2 lr_sym2_outer(double ax, double ay) { return (lr_sym2){ax * ax, ax * ay, ay * ay}; }

lr_sym2 lr_sym2_add(lr_sym2 a, lr_sym2 b) { return (lr_sym2){a.xx + b.xx, a.xy + b.xy, a.yy + b.yy}; }

lr_sym2 lr_sym2_scale(lr_sym2 a, double s) { return (lr_sym2){a.xx * s, a.xy * s, a.yy * s}; }

lr_sym2 lr_sym2_dev(lr_sym2 a)
{
  double h = 0.5 * (a.xx + a.yy);
  return (lr_sym2){a.xx - h, a.xy, a.yy - h};
}

lr_sym2 lr_sym2_solve_sym(lr_sym2 a, lr_sym2 b)
{
  double det = a.xx * a.yy - a.xy * a.xy;
  if (det == 0)
    return (lr_sym2){NAN, NAN, NAN};
  /* A^-1 = [[yy, -xy], [-xy, xx]] / det; C = A^-1 B (not symmetric in general) */
  double c11 = (a.yy * b.xx - a.xy * b.xy) / det, c12 = (a.yy * b.xy - a.xy * b.yy) / det;
  double c21 = (-a.xy * b.xx + a.xx * b.xy) / det, c22 = (-a.xy * b.xy + a.xx * b.yy) / det;
  return (lr_sym2){c11, 0.5 * (c12 + c21), c22};
}

void lr_sym2_eigen(lr_sym2 a, double *l1, double *l2)
{
  double m = 0.5 * (a.xx + a.yy), d = sqrt(0.25 * (a.xx - a.yy) * (a.xx - a.yy) + a.xy * a.xy);
  *l1 = m + d;
  *l2 = m - d;
}
