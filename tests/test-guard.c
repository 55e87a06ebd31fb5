/* The fold guard's margin by closed forms: a unit square may move every vertex by 1 - 1/sqrt(2)
   and stay simple (its star-shaped bound: d^2 + 2 R d = 1/2 with R = 1/sqrt(2), beating the
   convex bound 4 d + 4 d^2 = 1, d = (sqrt(2) - 1) / 2); a 2 x 1 rectangle 3/2 - sqrt(5)/2, its
   star-shaped bound; a bow tie and a clockwise square are not valid cells and have no margin. */
#include "model/guard.h"
#include "tap.h"

#include <math.h>

/* A mesh of one cell with the n vertices xy (counter-clockwise). */
static lr_mesh *one_cell(const double *xy, int n)
{
  lr_mesh *m = lr_mesh_alloc(n, 1);
  for (int k = 0; k < n; k++)
    m->x[2 * k] = xy[2 * k], m->x[2 * k + 1] = xy[2 * k + 1], m->cv[k] = k;
  m->cn[0] = n;
  return m;
}

int main(void)
{
  double margin;
  const double square[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  lr_mesh *m = one_cell(square, 4);
  TAP_OK(lr_guard_cell_margin(m, 0, &margin) == 1);
  tap_close(margin, 1 - 1 / sqrt(2), 1e-12, "unit square: margin 1 - 1/sqrt(2) (the star-shaped bound)");
  lr_mesh_free(m);
  /* 2 x 1: turns a_j x a_{j+1} = 2, L = 2, so 8 d + 4 d^2 = 2: d = (-8 + sqrt(96)) / 8;
     star: (p - k) x (q - k) = 1 over every edge (twice the triangle k p q), R = sqrt(5)/2:
     d = -R + sqrt(R^2 + 1) = 3/2 - sqrt(5)/2 */
  const double rect[8] = {0, 0, 2, 0, 2, 1, 0, 1};
  m = one_cell(rect, 4);
  double convex = (-8 + sqrt(96)) / 8, r = sqrt(5) / 2, star = -r + sqrt(r * r + 1);
  TAP_OK(lr_guard_cell_margin(m, 0, &margin) == 1);
  tap_close(margin, fmax(convex, star), 1e-12, "2 x 1 rectangle: the larger of the convex and star-shaped bounds");
  lr_mesh_free(m);
  const double bowtie[8] = {0, 0, 1, 1, 1, 0, 0, 1};
  m = one_cell(bowtie, 4);
  TAP_OK(lr_guard_cell_margin(m, 0, &margin) == 0);
  tap_close(margin, 0, 0, "bow tie: no margin");
  lr_mesh_free(m);
  const double cw[8] = {0, 0, 0, 1, 1, 1, 1, 0};
  m = one_cell(cw, 4);
  TAP_OK(lr_guard_cell_margin(m, 0, &margin) == 0); /* clockwise: negative area */
  lr_mesh_free(m);
  return tap_done();
}
