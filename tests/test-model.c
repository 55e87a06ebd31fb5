/* The model by its laws: forces against finite differences of the energy, viscous forces that
   vanish for rigid motions, eta = 0 giving the dry velocities, the wet solve's residual,
   monotone passive relaxation, invariants over a long run, the single-ring law
   V1(r) = v_a mu_a r / sqrt(mu_a^2 r^2 + v_a^2) (paper Eq. vfinal) and both flow modes on
   double rings. */
#include "model/guard.h"
#include "model/remodel.h"
#include "model/sim.h"
#include "model/stiffness.h"
#include "meshes.h"
#include "tap.h"

#include <gsl/gsl_eigen.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <stdlib.h>
#include <string.h>

static lr_sim *make(lr_geometry g, double r_in, double r_out, unsigned long seed, double eta)
{
  lr_params p;
  lr_params_default(&p);
  p.geometry = g, p.r_in_um = r_in, p.r_out_um = r_out, p.eta = eta;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, seed, &err);
  if (!s)
    printf("# %s\n", err.msg);
  return s;
}

/* Perturbs every vertex, some out of the pattern, so that every energy term acts. */
static void shake(lr_sim *s, double amp)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 3);
  for (int i = 0; i < 2 * s->mesh->nv; i++)
    s->mesh->x[i] += gsl_ran_flat(r, -amp, amp);
  gsl_rng_free(r);
}

/* Forces against central differences of the energy on a shaken tissue: vertices outside the
   pattern (confinement), edge vertices inside it (spreading), a line tension on the edge,
   edges below the short-edge length (6 um here, so that many are). */
static void test_forces(lr_geometry g, double r_in, double r_out, const char *what)
{
  lr_sim *s = make(g, r_in, r_out, 1, 0.2);
  shake(s, 2.0);
  s->p.edge_tension = 3; /* line tension on the tissue edge too */
  s->p.t1_length_um = 12, s->p.k_short_edge = 50; /* short edges below 6 um */
  lr_mechanics mech = lr_sim_mechanics(s);
  lr_mesh *m = s->mesh;
  int short_edges = 0;
  for (int e = 0; e < m->ne; e++) {
    const double *a = m->x + 2 * m->e[e].a, *b = m->x + 2 * m->e[e].b;
    short_edges += hypot(b[0] - a[0], b[1] - a[1]) < mech.l_short;
  }
  double *f = malloc((size_t)m->nv * 2 * sizeof *f), worst = 0;
  lr_force_work fw = {0};
  lr_forces(m, &mech, &fw, f, NULL, 0);
  lr_force_work_free(&fw);
  int outside = 0, spread = 0;
  for (int v = 0; v < m->nv; v++) {
    if (lr_mesh_vertex_free(m, v))
      continue;
    double gx, gy, d = lr_pattern_distance(&s->pattern, lr_mesh_vertex_ring(m, v), m->x[2 * v], m->x[2 * v + 1], &gx, &gy);
    outside += d > 0;
    spread += d < 0 && lr_vertex_on_edge(m, v);
  }
  char name[160];
  snprintf(name, sizeof name, "%s: vertices outside the pattern (%d), edge vertices inside it (%d), short edges (%d)",
           what, outside, spread, short_edges);
  tap_ok(outside > 10 && spread > 10 && short_edges > 10, name);
  for (int i = 0; i < 2 * m->nv; i++) {
    if (lr_mesh_vertex_free(m, i / 2))
      continue;
    double x = m->x[i], h = 1e-5;
    m->x[i] = x + h;
    double ep = lr_energy(m, &mech);
    m->x[i] = x - h;
    double em = lr_energy(m, &mech);
    m->x[i] = x;
    double fd = -(ep - em) / (2 * h), err = fabs(fd - f[i]) / (fabs(fd) + 1);
    worst = err > worst ? err : worst;
  }
  snprintf(name, sizeof name, "%s: forces = -grad E by central differences (area, perimeter, confinement, spreading, tension, short edges)", what);
  tap_close(worst, 0, 1e-5, name);
  free(f);
  lr_sim_free(s);
}

/* |f - A v| / |f| for the wet operator A v = xi w v - eta sum_j t_ij (t_ij . (v_j - v_i)), with
   the viscous part from lr_viscous_force (edge units taken from the positions), not from the
   solver's own edge loop. */
static double wet_residual(const lr_mesh *m, const double *w, double xi, double eta, const double *v,
                           const double *f)
{
  size_t n2 = (size_t)m->nv * 2;
  double *visc = malloc(n2 * sizeof *visc), rn = 0, fn = 0;
  lr_viscous_force(m, eta, v, visc);
  for (size_t i = 0; i < n2; i++) {
    double r = f[i] - (xi * w[i / 2] * v[i] - visc[i]);
    rn += r * r, fn += f[i] * f[i];
  }
  free(visc);
  return sqrt(rn / fn);
}

static void test_viscous(void)
{
  lr_sim *s = make(LR_GEOM_DISK, 0, 50, 2, 0.7);
  lr_mechanics mech = lr_sim_mechanics(s);
  lr_mesh *m = s->mesh;
  int n2 = 2 * m->nv;
  double *v = malloc((size_t)n2 * sizeof *v), *out = malloc((size_t)n2 * sizeof *out), worst = 0;
  for (int i = 0; i < m->nv; i++) /* translation + rotation about (3, -2) */
    v[2 * i] = 5 - 0.7 * (m->x[2 * i + 1] + 2), v[2 * i + 1] = -2 + 0.7 * (m->x[2 * i] - 3);
  lr_viscous_force(m, 0.7, v, out);
  for (int i = 0; i < n2; i++)
    worst = fabs(out[i]) > worst ? fabs(out[i]) : worst;
  tap_close(worst, 0, 1e-10, "no viscous force for rigid translation plus rotation");
  for (int i = 0; i < m->nv; i++) /* a shear does dissipate */
    v[2 * i] = 0.5 * m->x[2 * i + 1], v[2 * i + 1] = 0;
  lr_viscous_force(m, 0.7, v, out);
  worst = 0;
  for (int i = 0; i < n2; i++)
    worst = fabs(out[i]) > worst ? fabs(out[i]) : worst;
  tap_ok(worst > 0.1, "a shear flow feels junctional viscosity");

  /* the wet solve: residual below tolerance; eta = 0 reproduces the dry velocities */
  double *f = malloc((size_t)n2 * sizeof *f), *w = malloc((size_t)m->nv * sizeof *w);
  double *vd = malloc((size_t)n2 * sizeof *vd);
  shake(s, 1.0);
  lr_force_work fw = {0};
  lr_forces(m, &mech, &fw, f, s->pol, 32.9);
  lr_friction_weights(m, w);
  memset(v, 0, (size_t)n2 * sizeof *v);
  lr_wet_solver ws = {0};
  TAP_OK(lr_velocity_wet(&ws, m, fw.edge_u, w, 1, 0.7, f, 1e-10, v) == 0);
  tap_ok(wet_residual(m, w, 1, 0.7, v, f) <= 1e-10, "wet solve residual |F - A v| / |F| below its tolerance");
  printf("# CG iterations from rest: %d\n", ws.iterations);
  /* the preconditioner kept from that geometry (it is refreshed every LR_WET_REFRESH solves)
     on a shaken one: still to tolerance */
  double *keep = malloc((size_t)n2 * sizeof *keep);
  memcpy(keep, m->x, (size_t)n2 * sizeof *keep);
  shake(s, 1.0);
  lr_forces(m, &mech, &fw, f, s->pol, 32.9);
  int age = ws.age;
  memset(v, 0, (size_t)n2 * sizeof *v);
  TAP_OK(lr_velocity_wet(&ws, m, fw.edge_u, w, 1, 0.7, f, 1e-10, v) == 0);
  tap_ok(age == 1 && ws.age == 2 && wet_residual(m, w, 1, 0.7, v, f) <= 1e-10,
         "with the preconditioner of another geometry the residual is still below its tolerance");
  /* a guess wrong at one vertex only (as after a T1): the local relaxation mends it without
     iterating over the whole mesh; the same guess without it takes CG iterations */
  double *exact = malloc((size_t)n2 * sizeof *exact);
  memcpy(exact, v, (size_t)n2 * sizeof *exact);
  int bad = m->nv / 2, its[2];
  long relaxed[2];
  double res[2];
  for (int k = 0; k < 2; k++) {
    memcpy(v, exact, (size_t)n2 * sizeof *v);
    v[2 * bad] += 0.3, v[2 * bad + 1] -= 0.2;
    ws.no_relax = k;
    TAP_OK(lr_velocity_wet(&ws, m, fw.edge_u, w, 1, 0.7, f, 1e-8, v) == 0);
    its[k] = ws.iterations, relaxed[k] = ws.relaxed;
    res[k] = wet_residual(m, w, 1, 0.7, v, f);
  }
  ws.no_relax = 0;
  printf("# one wrong vertex: %d CG iterations after %ld local relaxations; %d without; residuals %g %g\n",
         its[0], relaxed[0], its[1], res[0], res[1]);
  tap_ok(res[0] <= 1e-8 && res[1] <= 1e-8, "one wrong vertex: the residual is below tolerance with and without local relaxation");
  tap_ok(its[0] == 0 && relaxed[0] > 0 && relaxed[0] < 10 && its[1] > 0,
         "one wrong vertex: mended by a few local relaxations, no CG iteration (CG alone iterates)");
  free(exact);
  memcpy(m->x, keep, (size_t)n2 * sizeof *keep);
  free(keep);
  lr_forces(m, &mech, &fw, f, s->pol, 32.9);
  lr_velocity_dry(m, w, 1, f, vd);
  memset(v, 0, (size_t)n2 * sizeof *v);
  TAP_OK(lr_velocity_wet(&ws, m, fw.edge_u, w, 1, 0, f, 1e-13, v) == 0);
  worst = 0;
  for (int i = 0; i < n2; i++)
    worst = fmax(worst, fabs(v[i] - vd[i]) / (fabs(vd[i]) + 1));
  tap_close(worst, 0, 1e-11, "eta = 0 gives exactly the dry velocities");
  /* the traction (forces with traction minus without): F_a p_J / n_J from each cell J of a
     vertex, summed here over the cells' vertex lists */
  double *g = calloc((size_t)n2, sizeof *g), *want = calloc((size_t)n2, sizeof *want);
  lr_forces(m, &mech, &fw, f, s->pol, 32.9);
  lr_forces(m, &mech, &fw, g, NULL, 0);
  for (int c = 0; c < m->nc; c++)
    for (int j = 0; j < m->cn[c]; j++) {
      int u = m->cv[(size_t)c * LR_MESH_MAXV + j];
      want[2 * u] += 32.9 * s->pol[2 * c] / m->cn[c], want[2 * u + 1] += 32.9 * s->pol[2 * c + 1] / m->cn[c];
    }
  worst = 0;
  for (int i = 0; i < n2; i++)
    worst = fmax(worst, fabs(f[i] - g[i] - want[i]));
  tap_close(worst, 0, 1e-9, "traction: F_a p_J / n_J on each vertex of each cell J");
  free(g), free(want);
  /* a uniformly polarised free tissue (no stiffness, no confinement) moves at v_a = F_a / xi */
  for (int c = 0; c < m->nc; c++)
    s->pol[2 * c] = cos(0.3), s->pol[2 * c + 1] = sin(0.3);
  lr_mechanics free_tissue = mech;
  free_tissue.k_area = free_tissue.k_perimeter = free_tissue.edge_tension = 0;
  free_tissue.k_confine = free_tissue.k_spread = 0;
  lr_forces(m, &free_tissue, &fw, f, s->pol, 32.9);
  lr_velocity_dry(m, w, 1, f, vd);
  tap_close(vd[0], 32.9 * cos(0.3), 1e-12, "free speed of a polarised tissue is v_a (x)");
  int last = m->nv - 1;
  while (lr_mesh_vertex_free(m, last)) /* spare slots (for zips) sit at the end */
    last--;
  tap_close(vd[2 * last + 1], 32.9 * sin(0.3), 1e-12, "free speed of a polarised tissue is v_a (y)");
  lr_wet_solver_free(&ws);
  lr_force_work_free(&fw);
  free(v), free(out), free(f), free(w), free(vd);
  lr_sim_free(s);
}

static void test_relaxation(void)
{
  lr_params p;
  lr_params_default(&p);
  /* explicit Euler is a gradient flow for small steps: dt well below the elastic time */
  p.geometry = LR_GEOM_DISK, p.r_out_um = 50, p.v_a_um_per_h = 0, p.dt_h = 0.0002, p.k_area = 1;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 4, &err);
  lr_mechanics mech = lr_sim_mechanics(s);
  shake(s, 0.3);
  double e0 = lr_energy(s->mesh, &mech), prev = e0;
  int monotone = 1, skipped = 0;
  long t1s = 0, held = 0;
  for (int k = 0; k < 2000; k++) {
    lr_sim_step(s, &err);
    double e = lr_energy(s->mesh, &mech);
    long now = s->count.n_t1[0] + s->count.n_t1[1] + s->count.n_t1[2] + s->count.n_t1[3] + s->count.n_t1[4] + s->count.holes_closed;
    /* a T1 is a jump between two energy landscapes, and a step the fold guard held back is
       constrained: neither is a step of the gradient flow */
    if (now != t1s || s->count.held_moves != held)
      skipped++;
    else
      monotone &= e <= prev * (1 + 1e-12);
    t1s = now, held = s->count.held_moves;
    prev = e;
  }
  printf("# %d of 2000 steps had a T1 or held moves and were not compared\n", skipped);
  tap_ok(skipped < 20, "fewer than 1% of the steps were not compared");
  tap_ok(monotone, "passive relaxation (F_a = 0, no noise) lowers the energy at every step without a T1");
  tap_ok(prev < e0, "and overall");
  lr_sim_free(s);
}

static double rms_speed(const lr_mesh *m, const double *v)
{
  double sum = 0;
  for (int i = 0; i < 2 * m->nv; i++)
    sum += v[i] * v[i];
  return sqrt(sum / m->nv);
}

/* One regular hexagon of circumradius r at A0 and P0 (so H = K_A g g^T + K_P h h^T, both along
   the breathing mode rho: g = sqrt(3) r / 2 rho, h = rho, |rho|^2 = 6), alone (w = 1/6 at each
   vertex): lambda = (3/4 K_A r^2 + K_P) |rho|^2 / (xi / 6 + eta mu), mu = 1 the breathing mode's
   eigenvalue of sum_edges t t^T (each edge stretches at unit rate), by symmetry an eigenvector. */
static void test_stiffest_rate(void)
{
  const double r = 6, k_a = 3, k_p = 20;
  lr_params p;
  lr_params_default(&p);
  p.geometry = LR_GEOM_DISK, p.r_out_um = 50;
  lr_sim s = {.p = p};
  lr_params_pattern(&p, &s.pattern);
  lr_mesh *m = lr_mesh_alloc(6, 1);
  for (int i = 0; i < 6; i++) {
    m->x[2 * i] = r * cos(M_PI / 3 * i), m->x[2 * i + 1] = r * sin(M_PI / 3 * i);
    m->cv[i] = i;
    m->vf[3 * i] = 0, m->vf[3 * i + 1] = LR_OUT, m->vf[3 * i + 2] = LR_OUT;
  }
  m->cn[0] = 6, m->ring[0] = 0;
  lr_mesh_update_topology(m);
  double a0 = 1.5 * sqrt(3) * r * r, w[6];
  s.mesh = m, s.w = w;
  s.a0 = &a0; /* the mechanics from the parameters: P0 = 6 r, only K_A and K_P */
  s.p.cell_area_um2 = 1, s.p.shape_index = 6 * r, s.p.k_area = k_a, s.p.k_perimeter = k_p;
  s.p.edge_tension = s.p.k_confine = s.p.k_spread = s.p.k_short_edge = 0;
  lr_friction_weights(m, w);
  const double etas[2] = {0, 0.2};
  for (int k = 0; k < 2; k++) {
    s.p.xi = 1, s.p.eta = etas[k];
    double want = (0.75 * k_a * r * r + k_p) * 6 / (1.0 / 6 + etas[k]);
    char name[128];
    snprintf(name, sizeof name, "stiffest rate of a regular hexagon, %s: (3/4 K_A r^2 + K_P) 6 / (xi/6 + eta)", k ? "wet" : "dry");
    double got = NAN;
    lr_stiffest_rate(&s, 50, &got, NULL);
    tap_close(got / want, 1, 1e-6, name);
  }
  lr_mesh_free(m);
}

/* The stiffest rate of two patches (tests/meshes.h) against the largest generalized eigenvalue of the
   dense problem H u = lambda A u (GSL's gsl_eigen_gensymm; H from central differences of the
   forces, one column per coordinate), dry and wet, with P0 so far above P (a fluid tissue) that
   the most negative rate outweighs the largest positive one. */
static void test_stiffest_rate_dense(void)
{
  lr_mesh *m = two_patches();
  lr_params p;
  lr_params_default(&p);
  p.geometry = LR_GEOM_DISK, p.r_out_um = 200;
  lr_sim s = {.p = p};
  lr_params_pattern(&p, &s.pattern);
  double a0[64], w[256], perimeter = 0; /* the patches: 30 cells, 56 vertices */
  if (!tap_ok(m->nc <= 64 && m->nv <= 256, "the two patches fit the dense test's arrays"))
    return;
  for (int c = 0; c < m->nc; c++)
    a0[c] = 1.1 * lr_mesh_area(m, c), perimeter += lr_mesh_perimeter(m, c) / m->nc;
  lr_friction_weights(m, w);
  s.mesh = m, s.w = w;
  s.a0 = a0; /* P0 = 3 times the mean perimeter: a fluid tissue; only K_A and K_P */
  s.p.cell_area_um2 = 1, s.p.shape_index = 3 * perimeter, s.p.k_area = 0.3, s.p.k_perimeter = 20;
  s.p.edge_tension = s.p.k_confine = s.p.k_spread = s.p.k_short_edge = 0;
  lr_mechanics mech = lr_sim_mechanics(&s);
  int n2 = 2 * m->nv;
  gsl_matrix *h = gsl_matrix_alloc(n2, n2), *a = gsl_matrix_alloc(n2, n2);
  gsl_vector *eval = gsl_vector_alloc(n2);
  gsl_eigen_gensymm_workspace *ws = gsl_eigen_gensymm_alloc(n2);
  double *x = malloc(n2 * sizeof *x), *fp = malloc(n2 * sizeof *fp), *fm = malloc(n2 * sizeof *fm);
  memcpy(x, m->x, n2 * sizeof *x);
  lr_force_work fw = {0};
  for (int j = 0; j < n2; j++) { /* column j of H */
    m->x[j] = x[j] + 1e-5;
    lr_forces(m, &mech, &fw, fp, NULL, 0);
    m->x[j] = x[j] - 1e-5;
    lr_forces(m, &mech, &fw, fm, NULL, 0);
    m->x[j] = x[j];
    for (int i = 0; i < n2; i++)
      gsl_matrix_set(h, i, j, -(fp[i] - fm[i]) / 2e-5);
  }
  lr_forces(m, &mech, &fw, fp, NULL, 0); /* edge units at the positions */
  int fluid = 0;
  for (int k = 0; k < 2; k++) {
    double eta = k ? 0.2 : 0;
    gsl_matrix *hs = gsl_matrix_alloc(n2, n2);
    for (int i = 0; i < n2; i++)
      for (int j = 0; j < n2; j++)
        gsl_matrix_set(hs, i, j, 0.5 * (gsl_matrix_get(h, i, j) + gsl_matrix_get(h, j, i)));
    gsl_matrix_set_zero(a);
    for (int v = 0; v < m->nv; v++)
      gsl_matrix_set(a, 2 * v, 2 * v, w[v]), gsl_matrix_set(a, 2 * v + 1, 2 * v + 1, w[v]);
    for (int e = 0; e < m->ne && eta > 0; e++) /* eta t t^T on (u_a - u_b) */
      for (int i = 0; i < 2; i++)
        for (int j = 0; j < 2; j++) {
          double tt = eta * fw.edge_u[2 * e + i] * fw.edge_u[2 * e + j];
          int ai = 2 * m->e[e].a + i, aj = 2 * m->e[e].a + j, bi = 2 * m->e[e].b + i, bj = 2 * m->e[e].b + j;
          gsl_matrix_set(a, ai, aj, gsl_matrix_get(a, ai, aj) + tt);
          gsl_matrix_set(a, bi, bj, gsl_matrix_get(a, bi, bj) + tt);
          gsl_matrix_set(a, ai, bj, gsl_matrix_get(a, ai, bj) - tt);
          gsl_matrix_set(a, bi, aj, gsl_matrix_get(a, bi, aj) - tt);
        }
    gsl_eigen_gensymm(hs, a, eval, ws); /* destroys hs and a */
    double top = gsl_vector_max(eval), bottom = gsl_vector_min(eval);
    fluid += -bottom > top;
    s.p.xi = 1, s.p.eta = eta;
    double got = NAN;
    lr_stiffest_rate(&s, 2000, &got, NULL);
    printf("# %s: largest rate %.6g /h, most negative %.6g; power iteration %.6g\n", k ? "wet" : "dry", top, bottom, got);
    char name[128];
    snprintf(name, sizeof name, "stiffest rate = largest eigenvalue of the dense problem (GSL), %s", k ? "wet" : "dry");
    tap_close(got / top, 1, 1e-4, name);
    gsl_matrix_free(hs);
  }
  tap_ok(fluid == 2, "... where a negative rate outweighs it (fluid tissue)");
  gsl_eigen_gensymm_free(ws);
  gsl_matrix_free(h), gsl_matrix_free(a), gsl_vector_free(eval);
  lr_force_work_free(&fw);
  free(x), free(fp), free(fm);
  lr_mesh_free(m);
}

/* Measuring the stiffest rate in the middle of a run leaves the run's bits. */
static void test_stiffest_rate_keeps_run(void)
{
  lr_sim *a = make(LR_GEOM_DOUBLE, 90, 100, 2, 0.2), *b = make(LR_GEOM_DOUBLE, 90, 100, 2, 0.2);
  lr_error err;
  int st = 0;
  for (int k = 0; k < 400 && !st; k++) {
    st |= lr_sim_step(a, &err) | lr_sim_step(b, &err);
    if (k == 200)
    {
      double rate;
      st |= lr_stiffest_rate(b, 20, &rate, &err) || isnan(rate);
    }
  }
  tap_ok(!st && a->mesh->nv == b->mesh->nv &&
             memcmp(a->mesh->x, b->mesh->x, (size_t)a->mesh->nv * 2 * sizeof(double)) == 0,
         "a run that measures its stiffest rate keeps its bits");
  lr_sim_free(a), lr_sim_free(b);
}

/* A time step beyond explicit Euler's stability limit (lambda dt = 2.5 > 2 in the stiffest
   mode, lambda measured here): plain Euler diverges from the relaxed tissue, the simulator's
   steps must still relax it as a gradient flow does (its velocities and energy fall; the
   old test, substeps only for moves beyond the cap, let the mode grow to 17 um/h rms). */
static void test_beyond_stability(void)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0);
  lr_mechanics mech = lr_sim_mechanics(s);
  lr_mesh *m = s->mesh;
  s->p.v_a_um_per_h = 0, s->p.mu_a_per_h = 0; /* passive from here on */
  double lambda = NAN;
  lr_stiffest_rate(s, 400, &lambda, NULL);
  double dt = 2.5 / lambda;
  printf("# dry double ring after the relaxation: lambda_max = %.0f /h, dt = %.6f h\n", lambda, dt);
  size_t n2 = 2 * (size_t)m->nv;
  double *x = malloc(n2 * sizeof *x), *f = malloc(n2 * sizeof *f), *v = malloc(n2 * sizeof *v);
  double *x0 = malloc(n2 * sizeof *x0);
  memcpy(x, m->x, n2 * sizeof *x);
  memcpy(x0, m->x, n2 * sizeof *x0);
  lr_force_work fw = {0};
  double start = 0, end = 0;
  int k = 0;
  for (; k < 200 && !(end > 1e3 * start); k++) {
    memcpy(m->x, x, n2 * sizeof *x);
    lr_forces(m, &mech, &fw, f, NULL, 0);
    lr_velocity_dry(m, s->w, s->p.xi, f, v);
    if (k == 0)
      start = rms_speed(m, v);
    end = rms_speed(m, v);
    for (size_t i = 0; i < n2; i++)
      x[i] += dt * v[i];
  }
  printf("# plain Euler: rms vertex speed %.3g -> %.3g um/h in %d steps\n", start, end, k);
  tap_ok(!(end <= 1e3 * start), "beyond dt = 2 / lambda_max plain explicit Euler diverges (control)");
  memcpy(m->x, x0, n2 * sizeof *x0); /* the relaxed tissue again */
  lr_error err;
  s->p.dt_h = dt;
  double e0 = lr_energy(m, &mech);
  int st = lr_sim_velocities(s, &err);
  start = rms_speed(m, s->v);
  for (k = 0; k < 400 && !st; k++)
    st = lr_sim_step(s, &err);
  st = st ? st : lr_sim_velocities(s, &err);
  end = rms_speed(m, s->v);
  printf("# rheo-sim's steps: rms vertex speed %.3g -> %.3g um/h in 400 steps, %ld substeps\n", start, end, s->count.substeps);
  double e1 = lr_energy(m, &mech);
  printf("# energy %.6g -> %.6g\n", e0, e1);
  tap_ok(!st && end < start && e1 < e0, "and the simulator's steps relax the tissue (its speed and energy fall)");
  lr_force_work_free(&fw);
  free(x), free(x0), free(f), free(v);
  lr_sim_free(s);
}

/* Initial tissues of rings narrower than their cells (trains one cell across) and of close
   concentric rings: each cell a valid polygon, every ring populated at about packing x area /
   A0 cells, no cell touching another ring's (seedings that failed before: a ghost row between
   consecutive centres left cells without vertices, one ring's ghosts among the next ring's
   centres). */
static void test_initial_trains(void)
{
  struct {
    lr_geometry g;
    double r_in, r_out, area, packing, gap;
    int rings;
    const char *what;
  } c[3] = {{LR_GEOM_SINGLE, 76, 80, 400, 1.0, 40, 1, "a 4 um ring of 400 um^2 cells"},
            {LR_GEOM_CONCENTRIC, 24, 30, 200, 1.0, 5, 4, "four 6 um rings 5 um apart, 200 um^2 cells"},
            {LR_GEOM_CONCENTRIC, 40, 50, 400, 1.3, 20, 3, "three 10 um rings 20 um apart, 400 um^2 cells"}};
  for (int k = 0; k < 3; k++) {
    lr_params p;
    lr_params_default(&p);
    p.geometry = c[k].g, p.r_in_um = c[k].r_in, p.r_out_um = c[k].r_out, p.cell_area_um2 = c[k].area;
    p.packing = c[k].packing, p.ring_gap_um = c[k].gap, p.n_rings = c[k].rings, p.t_relax_h = 0.05;
    lr_error err;
    lr_sim *s = lr_sim_alloc(&p, 3, &err);
    int ok = s && lr_mesh_check(s->mesh, &err) == 0, per_ring[LR_MAXRINGS] = {0}, mixed = 0;
    for (int i = 0; ok && i < s->mesh->nc; i++) {
      per_ring[s->mesh->ring[i]]++;
      for (int j = 0; j < s->mesh->nn[i]; j++)
        mixed += s->mesh->ring[s->mesh->nb[i * LR_MESH_MAXV + j]] != s->mesh->ring[i];
    }
    for (int r = 0; ok && r < c[k].rings; r++) {
      double ri = c[k].r_in + r * (c[k].r_out - c[k].r_in + c[k].gap), ro = ri + c[k].r_out - c[k].r_in;
      double want = c[k].packing * M_PI * (ro * ro - ri * ri) / c[k].area;
      ok &= fabs(per_ring[r] - want) <= 0.3 * want + 1;
    }
    if (!ok)
      printf("# %s\n", s ? err.msg : "no tissue");
    char name[160];
    snprintf(name, sizeof name, "initial tissue of %s: valid, each ring populated, rings apart", c[k].what);
    tap_ok(ok && mixed == 0, name);
    lr_sim_free(s);
  }
}

/* A double ring of cells 73 um long in its 10 um bands (800 um^2 at packing 1.1, seed 3): the
   first draw of the lattice leaves a seed point at the neck with a 2-vertex cell; the next
   draw builds. */
static void test_long_cells_double(void)
{
  lr_params p;
  lr_params_default(&p);
  p.cell_area_um2 = 800, p.t_relax_h = 0.05;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 3, &err);
  if (!s)
    printf("# %s\n", err.msg);
  tap_ok(s && lr_mesh_check(s->mesh, &err) == 0, "a double ring of cells seven times longer than its bands are wide builds");
  lr_sim_free(s);
}

/* Runs `hours` hours; the most held moves in one of them (-1 on a failed step, or when the
   mesh check fails or a cell is lost at an hourly check), and the shortest edge at the checks. */
static long most_held_in_an_hour(lr_sim *s, int hours, double *shortest)
{
  lr_error err;
  long steps = lrint(1 / s->p.dt_h), most = 0;
  int nc = s->mesh->nc;
  *shortest = INFINITY;
  for (int hour = 0; hour < hours; hour++) {
    long held0 = s->count.held_moves;
    for (long k = steps; k > 0; k--)
      if (lr_sim_step(s, &err)) {
        printf("# %s\n", err.msg);
        return -1;
      }
    if (lr_mesh_check(s->mesh, &err) || s->mesh->nc != nc) {
      printf("# t = %g h: %s\n", s->t, s->mesh->nc != nc ? "a cell was lost" : err.msg);
      return -1;
    }
    for (int e = 0; e < s->mesh->ne; e++)
      *shortest = fmin(*shortest, s->fw.edge_len[e]);
    most = s->count.held_moves - held0 > most ? s->count.held_moves - held0 : most;
  }
  return most;
}

/* A faster double ring (v_a 41.3 um/h, mu_a 0.549, eta 0.5, p0 3.75, seed 515755) forms a
   three-edge hole at the notch whose short edge cannot flip (its end cells already touch); the
   remodelling rules flip or close every edge below the T1 length, so none may stay collapsed
   and stall the steps: checked every hour for 40 h, no edge below an eighth of the T1 length,
   and in no hour more than two held moves a step (a stalled corner holds its three to five
   vertices at every step; the old rules: 1e-4 um edges from 36 h, 1e5 held moves an hour; a
   rule refusing to detach collapsed edges where the tissue edge receded: 7e-4 um from 12 h,
   1e4 an hour). */
static void test_collapsed_notch(void)
{
  lr_params p;
  lr_params_default(&p);
  p.v_a_um_per_h = 41.3, p.mu_a_per_h = 0.549, p.eta = 0.5, p.shape_index = 3.75;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 515755, &err);
  double shortest = 0;
  long steps = lrint(1 / p.dt_h), most = s ? most_held_in_an_hour(s, 40, &shortest) : -1;
  printf("# shortest edge at the hourly checks %.3g um, %ld held moves (at most %ld in an hour of %ld "
         "steps), %ld holes closed\n", shortest, s ? s->count.held_moves : -1, most, steps, s ? s->count.holes_closed : -1);
  tap_ok(most >= 0 && shortest >= p.t1_length_um / 8 && most <= 2 * steps,
         "a faster double ring keeps no collapsed edge at its notch (40 h) and no stalled corner");
  lr_sim_free(s);
}

/* A fluid, fast tissue on concentric rings (p0 4.0, v_a 56 um/h, seed 1) presses the two sides
   of a notch of exterior together at its mouth, where a zip cannot join them (the cell at the
   notch's tip already touches the far side's cell): the notch closes by a join, so that in no
   hour of 12 are there more than two held moves a step (without: from 6 h on, 5e3 to 5e4 held
   moves an hour, the notch's sides held at every step, and 2.8e6 in 48 h). */
static void test_notch_closes(void)
{
  lr_params p;
  lr_params_default(&p);
  p.geometry = LR_GEOM_CONCENTRIC, p.shape_index = 4.0, p.v_a_um_per_h = 56;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 1, &err);
  double shortest = 0;
  long steps = lrint(1 / p.dt_h), most = s ? most_held_in_an_hour(s, 12, &shortest) : -1;
  printf("# %ld held moves in 12 h (at most %ld in an hour), %ld joins\n", s ? s->count.held_moves : -1, most,
         s ? s->count.n_t1[LR_T1_JOIN] : -1);
  tap_ok(most >= 0 && most <= 2 * steps,
         "the pressed notch of a fluid fast tissue closes: no stalled sides, a valid mesh every hour");
  lr_sim_free(s);
}

/* 8 h of a double ring, the mesh checked every 0.2 h. `rough`: softer cells that do not spread
   to the border, so that cracks open and zip, junctions split and holes close (all three in
   seed 27, as in 3 of seeds 1-40: most notches now close by a join, and zipped junctions are
   not split again within the cooldown). */
static void test_long_run(int rough)
{
  lr_params p;
  lr_params_default(&p);
  p.eta = 0;
  if (rough)
    p.k_area = 1, p.k_spread = 0;
  const char *what = rough ? " (soft, no spreading)" : "";
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, rough ? 27 : 7, &err);
  int nc = s->mesh->nc, ok = 1, checks = 0, live0 = live_vertices(s->mesh), weights_ok = 1;
  long steps = lrint(8 / p.dt_h), every = lrint(0.2 / p.dt_h);
  double *w = malloc((size_t)s->mesh->nv * sizeof *w);
  for (long k = 0; k < steps && ok; k++) {
    if (lr_sim_step(s, &err)) {
      printf("# %s\n", err.msg);
      ok = 0;
    }
    if (k % every == every - 1) {
      checks++;
      if (lr_mesh_check(s->mesh, &err)) {
        printf("# t = %g: %s\n", s->t, err.msg);
        ok = 0;
      }
      lr_friction_weights(s->mesh, w); /* the updated weights against a fresh computation */
      for (int v = 0; v < s->mesh->nv; v++)
        weights_ok &= lr_mesh_vertex_free(s->mesh, v) || w[v] == s->w[v];
    }
  }
  free(w);
  long n = s->count.n_t1[0] + s->count.n_t1[1] + s->count.n_t1[2];
  printf("# 8 h double ring%s: T1 bulk %ld, detach %ld, join %ld; zips %ld, splits %ld, holes closed %ld; "
         "%ld held moves\n", what, s->count.n_t1[0], s->count.n_t1[1], s->count.n_t1[2], s->count.n_t1[LR_T1_ZIP],
         s->count.n_t1[LR_T1_SPLIT], s->count.holes_closed, s->count.held_moves);
  char name[160];
  snprintf(name, sizeof name, "vertex count: two more a zip, two fewer a split or a closed hole%s", what);
  tap_ok(live_vertices(s->mesh) == live0 + 2 * (s->count.n_t1[LR_T1_ZIP] - s->count.n_t1[LR_T1_SPLIT] - s->count.holes_closed), name);
  snprintf(name, sizeof name, "mesh invariants hold every 0.2 h over 8 h of a double ring%s", what);
  tap_ok(ok && checks == 40, name);
  snprintf(name, sizeof name, "friction weights updated after each change equal fresh ones%s", what);
  tap_ok(weights_ok, name);
  snprintf(name, sizeof name, "cell count conserved%s", what);
  tap_ok(s->mesh->nc == nc, name);
  if (rough) {
    tap_ok(s->count.n_t1[LR_T1_ZIP] > 0 && s->count.n_t1[LR_T1_SPLIT] > 0 && s->count.holes_closed > 0,
           "zips, splits and closing holes all happened (soft, no spreading)");
  } else {
    tap_ok(n > 0, "topological changes happened");
    tap_ok(s->count.held_moves == 0, "the fold guard never held a vertex (default parameters)");
  }
  lr_sim_free(s);
}

/* Mean |omega| r over the last part of a single ring of mid-radius r, width 10 um. */
static double ring_speed(double r, double *rms)
{
  lr_params p;
  lr_params_default(&p);
  p.geometry = LR_GEOM_SINGLE, p.r_in_um = r - 5, p.r_out_um = r + 5, p.eta = 0;
  p.polarity_tangential = 1;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 11, &err);
  double sum = 0;
  int n = 0;
  long steps = lrint(20 / p.dt_h), every = lrint(0.05 / p.dt_h); /* 20 h; mean over the last 10 */
  for (long k = 0; k < steps; k++) {
    lr_sim_step(s, &err);
    if (k >= steps / 2 && k % every == 0) {
      lr_sim_velocities(s, &err);
      sum += lr_sim_ring_omega(s, 0);
      n++;
    }
  }
  lr_sim_free(s);
  *rms = sqrt(((r - 5) * (r - 5) + (r + 5) * (r + 5)) / 2);
  return fabs(sum / n) * *rms;
}

static void test_v1(void)
{
  const double va = 32.9, mua = 0.265, rc = va / mua; /* paper: WT single-ring fit */
  const double radii[3] = {0.5 * rc, rc, 2 * rc};
  for (int k = 0; k < 3; k++) {
    double rms, v = ring_speed(radii[k], &rms);
    double v1 = va * mua * rms / sqrt(mua * mua * rms * rms + va * va);
    char name[96];
    snprintf(name, sizeof name, "single ring r = %.0f um: V = %.2f vs V1 = %.2f um/h (5%%)", rms, v, v1);
    tap_close(v / v1, 1, 0.05, name);
  }
}

/* The double ring's flow modes over eight seeds of the wet WT defaults, 24 h: a mode is a
   property of a run, not of a frame (the rule of rheo-kin and the paper: a ring is stable when
   >= 80% of the frames of 12-24 h share the sign of its mean angular velocity), so most runs
   (the paper: at least 70%) have both rings stable, and both modes, ODR and SDR, appear. */
static void test_modes(void)
{
  int odr = 0, sdr = 0, stable = 0, failed = 0;
  enum { SEEDS = 8, MAXF = 200 };
  for (unsigned long seed = 1; seed <= SEEDS; seed++) {
    lr_params p;
    lr_params_default(&p);
    lr_error err;
    lr_sim *s = lr_sim_alloc(&p, seed, &err);
    double w[2][MAXF], mean[2] = {0, 0};
    long steps = lrint(24 / p.dt_h), every = lrint(0.1 / p.dt_h);
    int n = 0, st = !s;
    for (long k = 1; k <= steps && !st; k++) {
      st = lr_sim_step(s, &err);
      if (!st && k >= steps / 2 && k % every == 0 && n < MAXF && !(st = lr_sim_velocities(s, &err))) {
        for (int r = 0; r < 2; r++)
          mean[r] += (w[r][n] = lr_sim_ring_omega(s, r));
        n++;
      }
    }
    failed += st != 0;
    int same[2] = {0, 0};
    for (int r = 0; r < 2; r++)
      for (int f = 0; f < n; f++)
        same[r] += (w[r][f] > 0) == (mean[r] > 0);
    int both = n > 0 && same[0] >= 0.8 * n && same[1] >= 0.8 * n;
    printf("# seed %lu: mean omega %.4f %.4f rad/h, sign shares %.2f %.2f%s\n", seed, mean[0] / n, mean[1] / n,
           (double)same[0] / n, (double)same[1] / n, both ? "" : " (not stable)");
    stable += both;
    odr += both && mean[0] * mean[1] < 0;
    sdr += both && mean[0] * mean[1] > 0;
    lr_sim_free(s);
  }
  tap_ok(failed == 0, "eight 24 h WT double rings run without a failure");
  tap_ok(stable >= 6, "at least 6 of 8 WT double rings are stable (both rings keep their sign)");
  tap_ok(odr > 0 && sdr > 0, "both modes appear among the stable ones (ODR and SDR)");
}

/* Two hexagonal patches pushed to within a fraction of the contact range of each other. */
static lr_mesh *touching_patches(void)
{
  lr_mesh *m = two_patches_apart(0.2);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 11);
  for (int i = 0; i < 2 * m->nv; i++)
    m->x[i] += gsl_ran_flat(r, -0.1, 0.1);
  gsl_rng_free(r);
  return m;
}

/* Self-avoidance: forces are -grad of the returned energy K/2 (delta - d)^2, and the Verlet list
   gives the forces of a fresh search after moves below half its skin. */
static void test_contact(void)
{
  lr_mesh *m = touching_patches();
  lr_contact c = {.delta = 0.5, .k = 200, .max_move = 0.25, .skin = 0};
  size_t n2 = (size_t)m->nv * 2;
  double *f = calloc(n2, sizeof *f), *g = calloc(n2, sizeof *g), worst = 0;
  double e, ep, em;
  lr_contact_forces(&c, m, f, &e);
  printf("# contact energy %g over %d candidate pairs\n", e, c.npairs);
  tap_ok(e > 1 && c.npairs > 10, "the patches touch: contact energy and candidate pairs");
  for (size_t i = 0; i < n2; i++) {
    double x = m->x[i], h = 1e-6;
    m->x[i] = x + h;
    lr_contact_forces(&c, m, g, &ep);
    m->x[i] = x - h;
    lr_contact_forces(&c, m, g, &em);
    m->x[i] = x;
    double fd = -(ep - em) / (2 * h), err = fabs(fd - f[i]) / (fabs(fd) + 1);
    worst = err > worst ? err : worst;
  }
  tap_close(worst, 0, 1e-6, "contact forces = -grad E by central differences");
  lr_contact v = {.delta = 0.5, .k = 200, .max_move = 0.25, .skin = 0.5};
  memset(f, 0, n2 * sizeof *f);
  lr_contact_forces(&v, m, f, NULL); /* builds the list */
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  double diff = 0;
  for (int round = 0; round < 20; round++) {
    for (size_t i = 0; i < n2; i++) /* drifts of at most 20 * 0.012 = 0.24 < skin / 2 */
      m->x[i] += gsl_ran_flat(r, -0.012, 0.012) / sqrt(2);
    memset(f, 0, n2 * sizeof *f), memset(g, 0, n2 * sizeof *g);
    lr_contact_forces(&v, m, f, NULL);
    lr_contact_forces(&c, m, g, NULL);
    for (size_t i = 0; i < n2; i++)
      diff = fmax(diff, fabs(f[i] - g[i]));
  }
  tap_ok(v.builds == 1, "the Verlet list is not rebuilt while every vertex stays within half its skin");
  tap_close(diff, 0, 1e-12, "and gives the forces of a fresh search");
  v.stale = 1;
  lr_contact_forces(&v, m, f, NULL);
  tap_ok(v.builds == 2, "a topological change (stale) rebuilds it");
  gsl_rng_free(r);
  lr_contact_free(&c), lr_contact_free(&v);
  free(f), free(g);
  lr_mesh_free(m);
}

/* The pattern of the default parameters with geometry g. */
static lr_pattern default_pattern(lr_geometry g)
{
  lr_params p;
  lr_params_default(&p);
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
    wrong += lr_cell_margin(m, 0, &margin) != simple;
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

/* One source for each parameter: a parameter changed in s->p after the allocation acts at the
   next evaluation. With every force switched off there, nothing moves. */
static void test_parameters_act(void)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0.2);
  lr_error err;
  s->p.v_a_um_per_h = 0, s->p.k_area = s->p.k_perimeter = s->p.k_confine = s->p.k_spread = 0;
  s->p.k_contact_per_h = 0;
  s->evaluated = 0;
  double vmax = 0;
  int st = lr_sim_velocities(s, &err);
  for (int i = 0; i < 2 * s->mesh->nv && !st; i++)
    if (!lr_mesh_vertex_free(s->mesh, i / 2))
      vmax = fmax(vmax, fabs(s->v[i]));
  tap_ok(st == 0 && vmax == 0, "parameters changed after allocation act: no force, no velocity");
  lr_sim_free(s);
}

/* Each ring of a double ring turned rigidly at its own rate about its own centre: the ring's
   angular velocity is that rate, whatever the other ring does. */
static void test_ring_omega(void)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0.2);
  const double w[2] = {0.27, -0.41};
  const lr_mesh *m = s->mesh;
  for (int c = 0; c < m->nc; c++) {
    const lr_ring *r = &s->pattern.ring[m->ring[c]];
    double cx, cy;
    lr_mesh_center(m, c, &cx, &cy);
    s->cvel[2 * c] = -w[m->ring[c]] * (cy - r->cy), s->cvel[2 * c + 1] = w[m->ring[c]] * (cx - r->cx);
  }
  tap_close(lr_sim_ring_omega(s, 0), w[0], 1e-12, "a rigid rotation of ring 0 gives its angular velocity");
  tap_close(lr_sim_ring_omega(s, 1), w[1], 1e-12, "... and of ring 1, about its own centre");
  lr_sim_free(s);
}

static void test_determinism(void)
{
  lr_sim *a = make(LR_GEOM_DOUBLE, 90, 100, 5, 0.2), *b = make(LR_GEOM_DOUBLE, 90, 100, 5, 0.2);
  lr_error err;
  int st = 0;
  for (int k = 0; k < 500 && !st; k++)
    st = lr_sim_step(a, &err) || lr_sim_step(b, &err);
  TAP_OK(st == 0 && memcmp(a->mesh->x, b->mesh->x, (size_t)a->mesh->nv * 2 * sizeof(double)) == 0);
  TAP_OK(st == 0 && memcmp(a->theta, b->theta, (size_t)a->mesh->nc * sizeof(double)) == 0);
  /* frames evaluate the velocities between steps: the output rate must not change the run */
  for (int k = 0; k < 500 && !st; k++) {
    if (k % 7 == 0)
      st = lr_sim_velocities(b, &err);
    st = st || lr_sim_step(a, &err) || lr_sim_step(b, &err);
  }
  tap_ok(st == 0 && memcmp(a->mesh->x, b->mesh->x, (size_t)a->mesh->nv * 2 * sizeof(double)) == 0,
         "velocities evaluated between steps (frames) leave the run bit for bit as it was");
  lr_sim_free(a), lr_sim_free(b);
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
  lr_cell_margin(m, c, &margin);
  s->margin[c] = margin; /* taken now, kept unless checked */
  double cx, cy;
  lr_mesh_center(m, c, &cx, &cy);
  double dx = cx - m->x[2 * v], dy = cy - m->x[2 * v + 1], dist = hypot(dx, dy);
  double step = one_push ? 2.5 * dist : 0.9 * margin;
  int moves = 0, simple = 1;
  double x0 = m->x[2 * v], y0 = m->x[2 * v + 1], done = 0;
  for (; done < 2.5 * dist; done += step, moves++) {
    memcpy(s->x_old, m->x, (size_t)m->nv * 2 * sizeof *m->x);
    m->x[2 * v] += step * dx / dist, m->x[2 * v + 1] += step * dy / dist;
    for (int i = 0; i < m->nv; i++)
      s->move2[i] = i == v ? step * step : 0;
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

/* A T1 changes four cells: their margins no longer hold, so the next fold guard checks them. */
static void test_margins_after_t1(void)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0.2);
  lr_mesh *m = s->mesh;
  lr_error err;
  int k = 0;
  while (m->e[k].right < 0 || lr_vertex_on_edge(m, m->e[k].a) || lr_vertex_on_edge(m, m->e[k].b))
    k++; /* a bulk edge */
  int a = m->e[k].a, b = m->e[k].b, cells[2] = {m->e[k].left, m->e[k].right};
  double mx = 0.5 * (m->x[2 * a] + m->x[2 * b]), my = 0.5 * (m->x[2 * a + 1] + m->x[2 * b + 1]);
  for (int j = 0; j < 2; j++) { /* shrink it to 5% */
    int v = j ? b : a;
    m->x[2 * v] = mx + 0.05 * (m->x[2 * v] - mx), m->x[2 * v + 1] = my + 0.05 * (m->x[2 * v + 1] - my);
  }
  lr_sim_velocities(s, &err); /* edge lengths of the shrunk mesh */
  for (int j = 0; j < 2; j++)
    lr_cell_margin(m, cells[j], &s->margin[cells[j]]);
  int valid_before = s->margin[cells[0]] > 0 && s->margin[cells[1]] > 0;
  long t1s = s->count.n_t1[0];
  lr_remodel(s, 0);
  tap_ok(valid_before && s->count.n_t1[0] == t1s + 1 && s->margin[cells[0]] == -INFINITY &&
             s->margin[cells[1]] == -INFINITY,
         "after a T1 the changed cells' margins are void (the fold guard checks them)");
  lr_sim_free(s);
}

static int by_triple(const void *x, const void *y)
{
  const int *a = x, *b = y;
  for (int k = 0; k < 3; k++)
    if (a[k] != b[k])
      return a[k] < b[k] ? -1 : 1;
  return 0;
}

/* A bulk T1 renumbers the edges but cannot change the tissue edge: the contact pairs and the
   confinement's vertex lists kept across it are those a fresh build finds, and give the same
   forces. */
static void test_lists_after_bulk_t1(void)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0.2);
  lr_mesh *m = s->mesh;
  lr_error err;
  for (int step = 0; step < 4000; step++) /* 2 h: the two tissues press together at the neck */
    lr_sim_step(s, &err);
  int k = 0;
  while (m->e[k].right < 0 || lr_vertex_on_edge(m, m->e[k].a) || lr_vertex_on_edge(m, m->e[k].b))
    k++; /* a bulk edge, shrunk to 5% so that it flips */
  int a = m->e[k].a, b = m->e[k].b;
  double mx = 0.5 * (m->x[2 * a] + m->x[2 * b]), my = 0.5 * (m->x[2 * a + 1] + m->x[2 * b + 1]);
  for (int j = 0; j < 2; j++) {
    int v = j ? b : a;
    m->x[2 * v] = mx + 0.05 * (m->x[2 * v] - mx), m->x[2 * v + 1] = my + 0.05 * (m->x[2 * v + 1] - my);
  }
  lr_sim_velocities(s, &err); /* builds both lists */
  long before[5], builds = s->contact.builds;
  memcpy(before, s->count.n_t1, sizeof before);
  lr_remodel(s, 0);
  int flipped = s->count.n_t1[0] > before[0]; /* and nothing on the tissue edge */
  for (int kind = 1; kind < 5; kind++)
    flipped &= s->count.n_t1[kind] == before[kind];
  size_t n2 = (size_t)m->nv * 2;
  double *f = calloc(n2, sizeof *f), *g = calloc(n2, sizeof *g);
  lr_force_work fresh = {0};
  lr_mechanics mech = lr_sim_mechanics(s);
  lr_forces(m, &mech, &s->fw, f, s->pol, 32.9); /* the kept confinement list */
  lr_forces(m, &mech, &fresh, g, s->pol, 32.9);
  int same_forces = memcmp(f, g, n2 * sizeof *f) == 0 && !s->fw.stale;
  lr_contact kept = s->contact, built = {.delta = kept.delta, .k = kept.k, .max_move = kept.max_move,
                                         .skin = kept.skin};
  lr_contact_forces(&s->contact, m, f, NULL); /* no rebuild: the kept list */
  lr_contact_forces(&built, m, g, NULL);
  kept = s->contact;
  int same_pairs = kept.builds == builds && kept.npairs == built.npairs && kept.npairs > 0;
  qsort(kept.pairs, (size_t)kept.npairs, 3 * sizeof *kept.pairs, by_triple);
  qsort(built.pairs, (size_t)built.npairs, 3 * sizeof *built.pairs, by_triple);
  same_pairs = same_pairs && memcmp(kept.pairs, built.pairs, 3 * (size_t)kept.npairs * sizeof *kept.pairs) == 0;
  printf("# bulk T1: %d; %d contact pairs kept, %d found afresh\n", flipped, kept.npairs, built.npairs);
  tap_ok(flipped && same_pairs, "after a bulk T1 the kept contact pairs are those of a fresh search");
  tap_ok(flipped && same_forces, "and the kept confinement list gives the forces of a fresh one");
  lr_contact_free(&built), lr_force_work_free(&fresh);
  free(f), free(g);
  lr_sim_free(s);
}

int main(void)
{
  test_forces(LR_GEOM_SINGLE, 70, 100, "single ring");
  test_forces(LR_GEOM_DOUBLE, 90, 100, "double ring");
  test_contact();
  test_lists_after_bulk_t1();
  test_inside();
  test_pattern_gradient();
  test_double_distance();
  test_margin();
  test_viscous();
  test_relaxation();
  test_initial_trains();
  test_long_cells_double();
  test_stiffest_rate();
  test_stiffest_rate_dense();
  test_stiffest_rate_keeps_run();
  test_beyond_stability();
  test_ring_omega();
  test_parameters_act();
  test_determinism();
  test_stale_margins(0);
  test_stale_margins(1);
  test_margins_after_t1();
  test_collapsed_notch();
  test_notch_closes();
  test_long_run(0);
  test_long_run(1);
  test_v1();
  test_modes();
  return tap_done();
}
