/* The fold guard's margin by closed forms: a unit square may move every vertex by 1 - 1/sqrt(2)
   and stay simple (its star-shaped bound: d^2 + 2 R d = 1/2 with R = 1/sqrt(2), beating the
   convex bound 4 d + 4 d^2 = 1, d = (sqrt(2) - 1) / 2); a 2 x 1 rectangle 3/2 - sqrt(5)/2, its
   star-shaped bound; a bow tie, a pentagram (left turns only, but turning twice) and a clockwise
   square are not valid cells and have no margin. In a simulation, a vertex pushed across its
   cell in many small moves or in one is stopped before the cell folds. */
#include "mesh/meshcheck.h"
#include "model/guard.h"
#include "simtest.h"
#include "tap.h"

#include <math.h>
#include <string.h>

/* A mesh of one cell with the n vertices xy (counter-clockwise). */
static lr_mesh *one_cell(const double *xy, int n)
{
  lr_mesh *m = lr_mesh_alloc(n, 1);
  for (int k = 0; k < n; k++)
    m->x[2 * k] = xy[2 * k], m->x[2 * k + 1] = xy[2 * k + 1], m->cv[k] = k;
  m->cn[0] = n;
  return m;
}

/* A cell's margin loses every move of its vertices. A vertex pushed across its cell in moves
   each within the margin, the margin not retaken meanwhile, must still be stopped before the
   cell stops being simple, and so must one push across the whole cell. */
static void test_stale_margins(int one_push)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0.2);
  lr_mesh *m = s->mesh;
  lr_error err;
  int c = m->nc / 2, v = m->cv[(size_t)c * LR_MESH_MAXV];
  double margin;
  lr_guard_cell_margin(m, c, &margin);
  s->guard.margin[c] = margin; /* taken now, kept unless checked */
  double cx, cy;
  lr_mesh_center(m, c, &cx, &cy);
  double dx = cx - m->x[2 * v], dy = cy - m->x[2 * v + 1], dist = hypot(dx, dy);
  double step = one_push ? 2.5 * dist : 0.9 * margin;
  int moves = 0, simple = 1;
  double x0 = m->x[2 * v], y0 = m->x[2 * v + 1], done = 0;
  for (; done < 2.5 * dist; done += step, moves++) {
    memcpy(s->guard.x_old, m->x, (size_t)m->nv * 2 * sizeof *m->x);
    m->x[2 * v] += step * dx / dist, m->x[2 * v + 1] += step * dy / dist;
    for (int i = 0; i < m->nv; i++)
      s->guard.move2[i] = i == v ? step * step : 0;
    if (lr_guard_folds(s, &err))
      simple = 0;
    for (int k = 0; k < 3; k++)
      simple &= m->vf[3 * v + k] < 0 || lr_mesh_cell_valid(m, m->vf[3 * v + k]);
  }
  double got = hypot(m->x[2 * v] - x0, m->x[2 * v + 1] - y0);
  printf("# cell %d: margin %.3g um; %d moves across %.3g um: the vertex got %.3g of the %.3g um it "
         "was pushed, cells simple: %d\n", c, margin, moves, dist, got, done, simple);
  tap_ok(margin > 0 && moves >= (one_push ? 1 : 4) && simple && got < done - 0.45 * step,
         one_push ? "a vertex pushed across its cell in one move is stopped before it folds"
                  : "margins count every move since: a vertex pushed across its cell is stopped before it folds");
  lr_sim_free(s);
}

int main(void)
{
  test_stale_margins(0);
  test_stale_margins(1);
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
  /* a pentagram (vertex j at angle 4 pi j / 5): every turn is to the left, yet the outline
     turns twice and crosses itself; and the fold of a rheo-sim run (WT set, k_spread_per_h 300,
     seed 11, t = 10.5795 h) that passed as convex: all six turns left, edges 0 and 2 crossing */
  double star5[10];
  for (int j = 0; j < 5; j++)
    star5[2 * j] = cos(4 * M_PI * j / 5), star5[2 * j + 1] = sin(4 * M_PI * j / 5);
  m = one_cell(star5, 5);
  TAP_OK(lr_guard_cell_margin(m, 0, &margin) == 0 && lr_mesh_cell_crosses(m, 0));
  tap_close(margin, 0, 0, "pentagram (left turns only, turning twice): no margin");
  lr_mesh_free(m);
  const double fold[12] = {-187.2410, -12.5886, -186.3173, -4.5552, -186.6243, -4.5434,
                           -185.9647, -4.6176,  -190.7619, -2.4555, -190.7482, -2.6509};
  m = one_cell(fold, 6);
  TAP_OK(lr_guard_cell_margin(m, 0, &margin) == 0 && lr_mesh_cell_crosses(m, 0));
  tap_close(margin, 0, 0, "a fold with left turns only (from a run): no margin");
  lr_mesh_free(m);
  const double cw[8] = {0, 0, 0, 1, 1, 1, 1, 0};
  m = one_cell(cw, 4);
  TAP_OK(lr_guard_cell_margin(m, 0, &margin) == 0); /* clockwise: negative area */
  lr_mesh_free(m);
  return tap_done();
}
