/* The stiffest elastic mode: the power iteration against a dense eigensolver (GSL), its run
   left untouched, and explicit Euler unstable beyond dt lambda = 2. */
#include "simtest.h"

#include "model/stiffness.h"
#include "meshes.h"
#include "tap.h"
#include <gsl/gsl_eigen.h>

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
   eigenvalue of sum_edges t t^T (each edge stretches at unit rate), by symmetry an eigenvector.
   With the linearly implicit step (semi_implicit) H's Gauss-Newton part is all of it here, so
   H u = lambda' (A + dt H) u gives lambda' = lambda / (1 + dt lambda). */
static void test_stiffest_rate(void)
{
  const double r = 6, k_a = 3, k_p = 20;
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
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
  lr_forces_friction_weights(m, w);
  const double etas[2] = {0, 0.2};
  for (int k = 0; k < 4; k++) {
    s.p.xi = 1, s.p.eta = etas[k % 2], s.p.semi_implicit = k >= 2, s.p.dt_h = 0.001;
    double want = (0.75 * k_a * r * r + k_p) * 6 / (1.0 / 6 + etas[k % 2]);
    want = k >= 2 ? want / (1 + s.p.dt_h * want) : want;
    char name[160];
    snprintf(name, sizeof name, "stiffest rate of a regular hexagon, %s: (3/4 K_A r^2 + K_P) 6 / (xi/6 + eta)%s",
             k % 2 ? "wet" : "dry", k >= 2 ? ", implicit step: lambda / (1 + dt lambda)" : "");
    double got = NAN;
    lr_stiffness_rate(&s, 50, &got, NULL);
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
  former_wt(&p);
  p.geometry = LR_GEOM_DISK, p.r_out_um = 200, p.semi_implicit = 0;
  lr_sim s = {.p = p};
  lr_params_pattern(&p, &s.pattern);
  double a0[64], w[256], perimeter = 0; /* the patches: 30 cells, 56 vertices */
  if (!tap_ok(m->nc <= 64 && m->nv <= 256, "the two patches fit the dense test's arrays"))
    return;
  for (int c = 0; c < m->nc; c++)
    a0[c] = 1.1 * lr_mesh_area(m, c), perimeter += lr_mesh_perimeter(m, c) / m->nc;
  lr_forces_friction_weights(m, w);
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
    lr_forces_compute(m, &mech, &fw, fp, NULL, 0);
    m->x[j] = x[j] - 1e-5;
    lr_forces_compute(m, &mech, &fw, fm, NULL, 0);
    m->x[j] = x[j];
    for (int i = 0; i < n2; i++)
      gsl_matrix_set(h, i, j, -(fp[i] - fm[i]) / 2e-5);
  }
  lr_forces_compute(m, &mech, &fw, fp, NULL, 0); /* edge units at the positions */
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
    lr_stiffness_rate(&s, 2000, &got, NULL);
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
      st |= lr_stiffness_rate(b, 20, &rate, &err) || isnan(rate);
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
  s->p.semi_implicit = 0; /* explicit Euler's substeps are under test */
  /* the control below integrates the elastic forces alone */
  s->p.k_outline_per_h = s->outline.k = s->p.k_contact_per_h = s->contact.k = 0;
  double lambda = NAN;
  lr_stiffness_rate(s, 400, &lambda, NULL);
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
    lr_forces_compute(m, &mech, &fw, f, NULL, 0);
    lr_dissipation_velocity_dry(m, s->w, s->p.xi, f, v);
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
  double e0 = lr_forces_energy(m, &mech);
  int st = lr_sim_velocities(s, &err);
  start = rms_speed(m, s->v);
  for (k = 0; k < 400 && !st; k++)
    st = lr_sim_step(s, &err);
  st = st ? st : lr_sim_velocities(s, &err);
  end = rms_speed(m, s->v);
  printf("# rheo-sim's steps: rms vertex speed %.3g -> %.3g um/h in 400 steps, %ld substeps\n", start, end, s->count.substeps);
  double e1 = lr_forces_energy(m, &mech);
  printf("# energy %.6g -> %.6g\n", e0, e1);
  tap_ok(!st && end < start && e1 < e0, "and the simulator's steps relax the tissue (its speed and energy fall)");
  lr_force_work_free(&fw);
  free(x), free(x0), free(f), free(v);
  lr_sim_free(s);
}

int main(void)
{
  test_stiffest_rate();
  test_stiffest_rate_dense();
  test_stiffest_rate_keeps_run();
  test_beyond_stability();
  return tap_done();
}
