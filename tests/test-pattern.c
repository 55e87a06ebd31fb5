/* Patterns: inside tests, the distance gradient against finite differences, the double ring's
   distance and the margins. */
#include "mesh/meshcheck.h"
#include "simtest.h"

#include "model/guard.h"
#include "tap.h"

/* The pattern of the default parameters with geometry g. */
static lr_pattern default_pattern(lr_geometry g)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  p.geometry = g;
  lr_pattern pat;
  lr_params_pattern(&p, &pat);
  return pat;
}

/* lr_pattern_inside never claims a point outside, and spares the distance for most inner points. */
static void test_inside(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  int wrong = 0, spared = 0, deep = 0;
  for (int k = 0; k < 4; k++) {
    lr_pattern pat = default_pattern((lr_geometry)k);
    for (int i = 0; i < 100000; i++) {
      int ring = (int)gsl_rng_uniform_int(r, (unsigned long)pat.nrings);
      double x = gsl_ran_flat(r, -400, 400), y = gsl_ran_flat(r, -400, 400), gx, gy;
      double d = lr_pattern_distance(&pat, ring, x, y, &gx, &gy);
      int in = lr_pattern_inside(&pat, ring, x, y);
      wrong += in && d > 0;
      int far = d < -1.25 * pat.fillet - 1e-9, clear = 1; /* smin >= min - fillet / 4 */
      if (pat.kind == LR_GEOM_DOUBLE) /* or a fillet clear of one of the disks */
        clear = hypot(x - pat.ring[0].cx, y - pat.ring[0].cy) > pat.ring[0].r_out + pat.fillet ||
                hypot(x - pat.ring[1].cx, y - pat.ring[1].cy) > pat.ring[1].r_out + pat.fillet;
      deep += d < -1e-9 && (far || clear);
      spared += in && d < -1e-9 && (far || clear);
    }
  }
  gsl_rng_free(r);
  tap_ok(wrong == 0, "the squared-radius test never calls an outside point inside");
  tap_ok(spared == deep, "and calls inside every inner point 1.25 fillets deep or a fillet clear of the other disk");
}

/* The gradient lr_pattern_distance returns against central differences of the distance, on
   all four patterns (random points: the kinks where the max switches have measure zero). */
static void test_pattern_gradient(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 5);
  double worst = 0;
  for (int k = 0; k < 4; k++) {
    lr_pattern pat = default_pattern((lr_geometry)k);
    for (int i = 0; i < 20000; i++) {
      int ring = (int)gsl_rng_uniform_int(r, (unsigned long)pat.nrings);
      double x = gsl_ran_flat(r, -300, 300), y = gsl_ran_flat(r, -300, 300), h = 1e-6, gx, gy, t;
      lr_pattern_distance(&pat, ring, x, y, &gx, &gy);
      double fx = (lr_pattern_distance(&pat, ring, x + h, y, &t, &t) - lr_pattern_distance(&pat, ring, x - h, y, &t, &t)) / (2 * h);
      double fy = (lr_pattern_distance(&pat, ring, x, y + h, &t, &t) - lr_pattern_distance(&pat, ring, x, y - h, &t, &t)) / (2 * h);
      worst = fmax(worst, fmax(fabs(fx - gx), fabs(fy - gy)));
    }
  }
  gsl_rng_free(r);
  tap_close(worst, 0, 1e-6, "pattern distance gradient = central differences (four patterns, the double ring's smooth neck)");
}

/* The double ring's distance against its definition, max(smin(o0, o1), h0, h1) with
   o_k = |r - c_k| - R_out, h_k = R_in - |r - c_k| and the polynomial smooth minimum
   smin(a, b) = min(a, b) - k w^2 / 4, w = max(k - |a - b|, 0) / k (Quilez, "smooth minimum"). */
static void test_double_distance(void)
{
  lr_pattern pat = default_pattern(LR_GEOM_DOUBLE);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 9);
  double worst = 0, k = pat.fillet;
  for (int i = 0; i < 200000; i++) {
    double x = gsl_ran_flat(r, -250, 250), y = gsl_ran_flat(r, -150, 150), gx, gy, o[2], h[2];
    for (int j = 0; j < 2; j++) {
      double rho = hypot(x - pat.ring[j].cx, y - pat.ring[j].cy);
      o[j] = rho - pat.ring[j].r_out, h[j] = pat.ring[j].r_in - rho;
    }
    double w = fmax(k - fabs(o[0] - o[1]), 0) / k, sm = fmin(o[0], o[1]) - k * w * w / 4;
    double want = fmax(sm, fmax(h[0], h[1]));
    worst = fmax(worst, fabs(lr_pattern_distance(&pat, (int)(i % 2), x, y, &gx, &gy) - want));
  }
  gsl_rng_free(r);
  tap_close(worst, 0, 1e-12, "double-ring distance = max(smin(o0, o1), h0, h1) at 200000 random points");
}

/* The fold guard skips a cell whose vertices moved less than its margin: random convex
   polygons and random concave star-shaped ones (the larger of d with 4 d L + 4 d^2 = smallest
   turn, if convex, and d with d^2 + 2 R d = smallest (p - k) x (q - k), if star-shaped from the
   vertex mean k), every vertex moved in a random direction by just under the margin, must all
   stay simple. */
static void test_margin(void)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 21);
  int bad = 0, checked = 0, concave = 0, wrong = 0;
  for (int trial = 0; trial < 40000; trial++) {
    int n = 3 + (int)gsl_rng_uniform_int(r, 10), star = trial % 2;
    lr_mesh *m = lr_mesh_alloc(n, 1);
    double ang[12];
    for (int j = 0; j < n; j++)
      ang[j] = gsl_rng_uniform(r) * 2 * M_PI;
    for (int j = 1; j < n; j++) /* sorted angles: on an ellipse a convex polygon, with random radii a star */
      for (int k = j; k > 0 && ang[k - 1] > ang[k]; k--) {
        double t = ang[k];
        ang[k] = ang[k - 1], ang[k - 1] = t;
      }
    double ax = gsl_ran_flat(r, 1, 10), by = gsl_ran_flat(r, 1, 10);
    for (int j = 0; j < n; j++) {
      double rho = star ? gsl_ran_flat(r, 0.3, 1) : 1;
      m->x[2 * j] = rho * ax * cos(ang[j]), m->x[2 * j + 1] = rho * by * sin(ang[j]);
      m->cv[j] = j, m->vf[3 * j] = 0, m->vf[3 * j + 1] = m->vf[3 * j + 2] = LR_OUT;
    }
    m->cn[0] = n;
    double margin;
    int simple = lr_mesh_cell_valid(m, 0), convex = 1;
    wrong += lr_guard_cell_margin(m, 0, &margin) != simple;
    for (int j = 0; j < n; j++) {
      const double *p = m->x + 2 * j, *q = m->x + 2 * ((j + 1) % n), *o = m->x + 2 * ((j + 2) % n);
      convex &= (q[0] - p[0]) * (o[1] - q[1]) - (q[1] - p[1]) * (o[0] - q[0]) > 0;
    }
    if (margin > 0) {
      double d = margin * (1 - 1e-9);
      for (int j = 0; j < n; j++) {
        double phi = gsl_rng_uniform(r) * 2 * M_PI;
        m->x[2 * j] += d * cos(phi), m->x[2 * j + 1] += d * sin(phi);
      }
      checked++;
      concave += !convex;
      bad += !lr_mesh_cell_valid(m, 0);
    }
    lr_mesh_free(m);
  }
  gsl_rng_free(r);
  printf("# %d polygons (%d concave) moved by their margin\n", checked, concave);
  tap_ok(checked > 20000 && concave > 5000 && bad == 0 && wrong == 0,
         "a cell within its margin (convex, or concave and star-shaped) stays simple (fold guard's skip)");
}

int main(void)
{
  test_inside();
  test_pattern_gradient();
  test_double_distance();
  test_margin();
  return tap_done();
}
