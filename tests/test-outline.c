/* Self-avoidance of each cell's outline: closed forms on a regular hexagon, forces against
   central differences of the energy, and the clearances that let cells go unchecked. */
#include "model/outline.h"

#include "gradient.h"
#include "meshes.h"
#include "tap.h"

/* One regular hexagon of side a = 10 / sqrt(3) centred at the origin, alone (the outline reads
   only the cells' vertex lists and positions). */
static lr_mesh *hexagon(void)
{
  lr_mesh *m = lr_mesh_alloc(6, 1);
  for (int i = 0; i < 6; i++) {
    double phi = M_PI / 6 + i * M_PI / 3, a = 10 / sqrt(3);
    m->x[2 * i] = a * cos(phi), m->x[2 * i + 1] = a * sin(phi);
    m->cv[i] = i;
  }
  m->cn[0] = 6;
  return m;
}

/* One regular hexagon of side a = 10 / sqrt(3), vertices v_i: within delta > a each vertex
   has two edges of its cell not ending at it at distance a (their ends v_{i+-1}, closest), the
   others at 10 um or more. So E = 6 * 2 * K/2 (delta - a)^2, and each edge's two pairs push its
   ends apart by 2 K (delta - a) along it: a radial force of 2 K (delta - a) (unit vectors at
   120 degrees sum to one). */
static void test_hexagon(void)
{
  lr_mesh *m = hexagon();
  double a = 10 / sqrt(3), K = 200;
  lr_outline o = {.delta = 6, .k = K, .check_all = 1};
  size_t n2 = (size_t)m->nv * 2;
  double *f = calloc(n2, sizeof *f), e, worst = 0;
  lr_outline_forces(&o, m, f, &e);
  tap_close(e, 6 * K * (6 - a) * (6 - a), 1e-12, "hexagon, delta > side: E = 6 K (delta - a)^2");
  for (int v = 0; v < m->nv; v++) {
    double r = hypot(m->x[2 * v], m->x[2 * v + 1]);
    double fr = (f[2 * v] * m->x[2 * v] + f[2 * v + 1] * m->x[2 * v + 1]) / r;
    double ft = (f[2 * v + 1] * m->x[2 * v] - f[2 * v] * m->x[2 * v + 1]) / r;
    worst = fmax(worst, fmax(fabs(fr - 2 * K * (6 - a)), fabs(ft)));
  }
  tap_close(worst, 0, 1e-9, "and each vertex is pushed out radially by 2 K (delta - a)");
  tap_close(o.clear[0], a - 6, 1e-12, "its clearance is a - delta");
  lr_outline q = {.delta = 0.5, .k = K, .check_all = 1};
  memset(f, 0, n2 * sizeof *f);
  lr_outline_forces(&q, m, f, &e);
  double fmax_ = 0;
  for (size_t i = 0; i < n2; i++)
    fmax_ = fmax(fmax_, fabs(f[i]));
  tap_ok(e == 0 && fmax_ == 0, "delta = 0.5 < side: no energy, no force");
  tap_close(q.clear[0], a - 0.5, 1e-12, "and a clearance of a - delta");
  lr_outline_free(&o), lr_outline_free(&q);
  free(f);
  lr_mesh_free(m);
}

/* A patch whose vertices are moved at random by up to 1.5 um: within delta = 4 um, many pairs. */
static lr_mesh *rough_patch(void)
{
  lr_mesh *m = hex_patch(32);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 5);
  for (int i = 0; i < 2 * m->nv; i++)
    m->x[i] += gsl_ran_flat(r, -1.5, 1.5);
  gsl_rng_free(r);
  return m;
}

static double outline_energy(lr_mesh *m, void *o, double *scratch)
{
  double e;
  lr_outline_forces(o, m, scratch, &e);
  return e;
}

static void test_gradient(void)
{
  lr_mesh *m = rough_patch();
  lr_outline o = {.delta = 4, .k = 200, .check_all = 1};
  size_t n2 = (size_t)m->nv * 2;
  double *f = calloc(n2, sizeof *f), e;
  lr_outline_forces(&o, m, f, &e);
  printf("# outline energy %g over %d cells\n", e, m->nc);
  tap_ok(e > 10, "the rough patch has pairs within delta");
  tap_close(worst_gradient_error(m, f, 1e-6, outline_energy, &o), 0, 1e-6,
            "outline forces = -grad E by central differences");
  lr_outline_free(&o);
  free(f);
  lr_mesh_free(m);
}

/* Clearances: a cell is skipped only while no pair can be within delta, so the forces over
   random moves (ticks: each cell's largest vertex move) are those of checking every cell. */
static void test_clearance(void)
{
  lr_mesh *m = rough_patch();
  size_t n2 = (size_t)m->nv * 2;
  lr_outline o = {.delta = 4, .k = 200}, all = {.delta = 4, .k = 200, .check_all = 1};
  double *f = calloc(n2, sizeof *f), *g = calloc(n2, sizeof *g), *dx = calloc(n2, sizeof *dx);
  double *tick = calloc((size_t)m->nc, sizeof *tick), diff = 0;
  lr_outline_forces(&o, m, f, NULL);
  tap_ok(o.checks == m->nc, "the first call checks every cell");
  long before = o.checks;
  lr_outline_forces(&o, m, f, NULL);
  long close = 0;
  for (int c = 0; c < m->nc; c++)
    close += !(o.clear[c] > 0);
  tap_ok(o.checks - before == close && close < m->nc, "unmoved, only cells with a pair within delta are checked again");
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 9);
  before = o.checks;
  for (int round = 0; round < 40; round++) {
    for (size_t i = 0; i < n2; i++)
      dx[i] = gsl_ran_flat(r, -0.05, 0.05);
    for (int c = 0; c < m->nc; c++) {
      const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
      tick[c] = 0;
      for (int j = 0; j < m->cn[c]; j++)
        tick[c] = fmax(tick[c], hypot(dx[2 * l[j]], dx[2 * l[j] + 1]));
    }
    for (size_t i = 0; i < n2; i++)
      m->x[i] += dx[i];
    lr_outline_moved(&o, m, tick);
    memset(f, 0, n2 * sizeof *f), memset(g, 0, n2 * sizeof *g);
    lr_outline_forces(&o, m, f, NULL);
    lr_outline_forces(&all, m, g, NULL);
    for (size_t i = 0; i < n2; i++)
      diff = fmax(diff, fabs(f[i] - g[i]));
  }
  printf("# %ld cell checks in 40 moves of %d cells\n", o.checks - before, m->nc);
  tap_ok(o.checks - before < 40L * m->nc, "cells with clearance left are skipped");
  tap_close(diff, 0, 0, "and the forces are those of checking every cell");
  int far = -1;
  for (int c = 0; c < m->nc && far < 0; c++)
    if (o.clear[c] > 1)
      far = c;
  before = o.checks;
  lr_outline_forces(&o, m, f, NULL);
  long unchanged = o.checks - before;
  before = o.checks;
  lr_outline_changed(&o, far);
  lr_outline_forces(&o, m, f, NULL);
  tap_ok(far >= 0 && o.clear[far] > 1 && o.checks - before == unchanged + 1,
         "a changed outline is checked at the next call");
  gsl_rng_free(r);
  lr_outline_free(&o), lr_outline_free(&all);
  free(f), free(g), free(dx), free(tick);
  lr_mesh_free(m);
}

int main(void)
{
  test_hexagon();
  test_gradient();
  test_clearance();
  return tap_done();
}
