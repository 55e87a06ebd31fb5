/* The linearly implicit step by its laws: its terms are the Gauss-Newton parts of the energy's
   Hessian (each g the gradient of a cell's area or perimeter or of a contact pair's distance,
   by central differences; at A = A0 the area term is the whole Hessian, against central
   differences of the forces), the wet solve with them against a dense Cholesky solve (GSL), the
   confinement's terms against the disk's distance in closed form, a
   double ring held past explicit Euler's limit, and the single-ring law V1 at ten times the
   explicit WT step (0.0002 h). */
#include "model/implicit.h"
#include "model/stiffness.h"
#include "simtest.h"

#include "tap.h"

#include <gsl/gsl_linalg.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The largest |g - grad q| / (|grad q| + 1) over part `part` of term k's entries, q(m) a
   cell's area or perimeter or a pair's distance, by central differences. */
static double worst_term_error(lr_mesh *m, const lr_rank1 *h, int k, int part,
                               double (*q)(const lr_mesh *, const int *), const int *arg)
{
  double worst = 0, step = 1e-6;
  for (int e = h->start[k]; e < h->start[k + 1]; e++)
    for (int d = 0; d < 2; d++) {
      double *x = m->x + 2 * h->vertex[e] + d, x0 = *x;
      *x = x0 + step;
      double qp = q(m, arg);
      *x = x0 - step;
      double qm = q(m, arg);
      *x = x0;
      double fd = (qp - qm) / (2 * step), err = fabs(h->g[4 * e + 2 * part + d] - fd) / (fabs(fd) + 1);
      worst = err > worst ? err : worst;
    }
  return worst;
}

static double cell_area(const lr_mesh *m, const int *c) { return lr_mesh_area(m, *c); }
static double cell_perimeter(const lr_mesh *m, const int *c) { return lr_mesh_perimeter(m, *c); }
static double pair_distance(const lr_mesh *m, const int *p)
{
  double s, dx, dy;
  return lr_contact_point_segment(m->x + 2 * p[0], m->x + 2 * p[1], m->x + 2 * p[2], &s, &dx, &dy);
}

static void test_terms(void)
{
  lr_sim *s = make(LR_GEOM_DISK, 0, 40, 1, 0);
  shake(s, 1.0);
  lr_mesh *m = s->mesh;
  lr_rank1 h = {0};
  TAP_OK(lr_implicit_terms(&h, m, NULL, NULL, NULL, 3, 10, 0.002) == LR_OK);
  TAP_OK(h.n == m->nc);
  double wa = 0, wp = 0, kappa = 0;
  for (int c = 0; c < m->nc; c++) {
    double ea = worst_term_error(m, &h, c, 0, cell_area, &c), ep = worst_term_error(m, &h, c, 1, cell_perimeter, &c);
    wa = ea > wa ? ea : wa, wp = ep > wp ? ep : wp;
    kappa = fmax(kappa, fmax(fabs(h.kappa[2 * c] - 0.006), fabs(h.kappa[2 * c + 1] - 0.02)));
  }
  tap_close(wa, 0, 1e-6, "each cell's area term: g = grad A by central differences");
  tap_close(wp, 0, 1e-6, "each cell's perimeter term: g = grad P by central differences");
  tap_close(kappa, 0, 1e-15, "the terms' coefficients are dt K_A and dt K_P");

  /* a vertex pushed to 0.2 um of its own cell's opposite edge: one outline pair */
  int c = m->nc / 2, n = m->cn[c];
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  double *v = m->x + 2 * l[0], *a = m->x + 2 * l[n / 2], *b = m->x + 2 * l[(n / 2 + 1) % n];
  double mx = 0.5 * (a[0] + b[0]), my = 0.5 * (a[1] + b[1]), dx = v[0] - mx, dy = v[1] - my, d = hypot(dx, dy);
  v[0] = mx + 0.2 * dx / d, v[1] = my + 0.2 * dy / d;
  lr_outline o = {.delta = 0.5, .k = 1000, .check_all = 1};
  double *f = calloc(2 * (size_t)m->nv, sizeof *f);
  lr_outline_forces(&o, m, f, NULL);
  TAP_OK(lr_implicit_terms(&h, m, NULL, &o, NULL, 0, 0, 0.002) == LR_OK);
  int found = -1;
  for (int k = 0; k < h.n && found < 0; k++)
    if (h.start[k + 1] - h.start[k] == 3 && h.vertex[h.start[k]] == l[0] && h.vertex[h.start[k] + 1] == l[n / 2])
      found = k;
  tap_ok(found >= 0, "the vertex pushed near its cell's edge makes an outline term");
  int pair[3] = {l[0], l[n / 2], l[(n / 2 + 1) % n]};
  tap_close(found >= 0 ? worst_term_error(m, &h, found, 0, pair_distance, pair) : 1, 0, 1e-6,
            "the outline term: g = grad d (vertex, edge ends) by central differences");
  tap_close(found >= 0 ? h.kappa[2 * found] + h.kappa[2 * found + 1] : 0, 2, 1e-15, "its coefficient is dt k_outline");
  /* the same pair as a tissue-edge contact pair (its list as lr_contact_forces leaves it) */
  lr_contact contact = {.delta = 0.5, .k = 200, .pairs = pair, .npairs = 1};
  TAP_OK(lr_implicit_terms(&h, m, NULL, NULL, &contact, 0, 0, 0.002) == LR_OK && h.n == 1);
  tap_close(h.n == 1 ? worst_term_error(m, &h, 0, 0, pair_distance, pair) : 1, 0, 1e-6,
            "the contact term: g = grad d (vertex, edge ends) by central differences");
  tap_close(h.n == 1 ? h.kappa[0] + h.kappa[1] : 0, 0.4, 1e-15, "its coefficient is dt k_contact");
  free(f);
  lr_outline_free(&o);
  lr_rank1_free(&h);
  lr_sim_free(s);
}

/* The wet solve of (A + dt H) v = f against a dense Cholesky solve of the same matrix built from
   the definitions (xi w, eta t t^T per edge, dt H by central differences of the forces). Two
   energies whose Hessian the terms hold whole: the area's at A_J = A0_J (its Gauss-Newton
   part; then dt H u from the terms must match -(F(x + e u) - F(x - e u)) / (2 e) dt too), and the
   perimeter's with every P_J > P0 (its Gauss-Newton part and the pulls' T/l n n^T across the
   edges: without those the solve must miss). */
static void test_solve(int perimeter)
{
  lr_sim *s = make(LR_GEOM_DISK, 0, 25, 2, 0.7);
  shake(s, 1.0);
  lr_mesh *m = s->mesh;
  for (int c = 0; c < m->nc; c++)
    s->a0[c] = lr_mesh_area(m, c);
  lr_mechanics mech = lr_sim_mechanics(s);
  mech.k_confine = 0, mech.k_spread = 0, mech.edge_tension = 0, mech.k_short = 0;
  if (perimeter) {
    mech.k_area = 0, mech.p0 = INFINITY;
    for (int c = 0; c < m->nc; c++)
      mech.p0 = fmin(mech.p0, 0.5 * lr_mesh_perimeter(m, c));
  } else
    mech.k_perimeter = 0;
  double dt = 0.01, eps = 1e-6;
  int n2 = 2 * m->nv;
  lr_rank1 h = {0};
  lr_force_work fw = {0};
  double *f = malloc((size_t)n2 * sizeof *f);
  lr_forces_compute(m, &mech, &fw, f, NULL, 0); /* the edges' pulls at the positions */
  lr_implicit_terms(&h, m, perimeter ? &fw : NULL, NULL, NULL, mech.k_area, mech.k_perimeter, dt);
  gsl_matrix *dense = gsl_matrix_calloc((size_t)n2, (size_t)n2);
  double *fp = malloc((size_t)n2 * sizeof *fp), *fm = malloc((size_t)n2 * sizeof *fm);
  double *hu = calloc((size_t)n2, sizeof *hu), *x0 = malloc((size_t)n2 * sizeof *x0), worst = 0;
  memcpy(x0, m->x, (size_t)n2 * sizeof *x0);
  for (int j = 0; j < n2; j++) { /* column j of dt H by central differences of the forces */
    m->x[j] = x0[j] + eps;
    lr_forces_compute(m, &mech, &fw, fp, NULL, 0);
    m->x[j] = x0[j] - eps;
    lr_forces_compute(m, &mech, &fw, fm, NULL, 0);
    m->x[j] = x0[j];
    /* lr_rank1_apply leaves out the terms across the edges, which hold the perimeter's T/l n n^T */
    if (!perimeter) {
      memset(hu, 0, (size_t)n2 * sizeof *hu);
      double *unit = calloc((size_t)n2, sizeof *unit);
      unit[j] = 1;
      lr_rank1_apply(&h, unit, hu);
      free(unit);
    }
    for (int i = 0; i < n2; i++) {
      double fd = -dt * (fp[i] - fm[i]) / (2 * eps);
      gsl_matrix_set(dense, (size_t)i, (size_t)j, fd);
      if (!perimeter)
        worst = fmax(worst, fabs(hu[i] - fd));
    }
  }
  if (!perimeter)
    tap_close(worst, 0, 1e-6, "at A = A0 the area terms are dt times the Hessian (central differences of the forces)");
  double xi = s->p.xi, eta = s->p.eta, *t = malloc(2 * (size_t)m->ne * sizeof *t);
  double *v = calloc((size_t)n2, sizeof *v);
  lr_forces_compute(m, &mech, &fw, f, s->pol, 30); /* traction, so that f is not zero */
  memcpy(t, fw.edge_u, 2 * (size_t)m->ne * sizeof *t);
  for (int i = 0; i < m->nv; i++)
    for (int d = 0; d < 2; d++)
      *gsl_matrix_ptr(dense, 2 * (size_t)i + d, 2 * (size_t)i + d) += xi * s->w[i];
  for (int k = 0; k < m->ne; k++) {
    int ends[2] = {m->e[k].a, m->e[k].b};
    for (int p = 0; p < 2; p++)
      for (int q = 0; q < 2; q++)
        for (int d = 0; d < 2; d++)
          for (int e = 0; e < 2; e++)
            *gsl_matrix_ptr(dense, 2 * (size_t)ends[p] + d, 2 * (size_t)ends[q] + e) +=
                (p == q ? 1 : -1) * eta * t[2 * k + d] * t[2 * k + e];
  }
  for (int i = 0; i < n2; i++) /* symmetrise the differences' round-off */
    for (int j = 0; j < i; j++) {
      double mean = 0.5 * (gsl_matrix_get(dense, (size_t)i, (size_t)j) + gsl_matrix_get(dense, (size_t)j, (size_t)i));
      gsl_matrix_set(dense, (size_t)i, (size_t)j, mean), gsl_matrix_set(dense, (size_t)j, (size_t)i, mean);
    }
  gsl_vector_view fv = gsl_vector_view_array(f, (size_t)n2);
  gsl_vector *ref = gsl_vector_alloc((size_t)n2);
  int chol = gsl_linalg_cholesky_decomp1(dense) || gsl_linalg_cholesky_solve(dense, &fv.vector, ref);
  lr_wet_solver ws = {0};
  int st = lr_dissipation_velocity_wet(&ws, m, t, s->w, xi, eta, 0, &h, f, 1e-12, v);
  double dv = 0, vn = 0;
  for (int i = 0; i < n2; i++)
    dv += pow(v[i] - gsl_vector_get(ref, (size_t)i), 2), vn += v[i] * v[i];
  const char *energy = perimeter ? "perimeter, P > P0" : "area, A = A0";
  char name[160];
  snprintf(name, sizeof name, "%s: the wet solve with the terms converges (no local relaxation)", energy);
  tap_ok(!chol && st == LR_OK && ws.relaxed == 0, name);
  snprintf(name, sizeof name, "%s: (xi W + eta L + dt H) v = f, the wet solve against a dense Cholesky solve (GSL)", energy);
  tap_close(sqrt(dv / vn), 0, 1e-6, name);
  if (perimeter) { /* the same without the terms across the edges */
    h.n_edges = 0;
    memset(v, 0, (size_t)n2 * sizeof *v);
    lr_dissipation_velocity_wet(&ws, m, t, s->w, xi, eta, 0, &h, f, 1e-12, v);
    dv = 0;
    for (int i = 0; i < n2; i++)
      dv += pow(v[i] - gsl_vector_get(ref, (size_t)i), 2);
    snprintf(name, sizeof name, "%s: without the terms across the edges the solve is off (%.1e > 1e-3)", energy, sqrt(dv / vn));
    tap_ok(sqrt(dv / vn) > 1e-3, name);
  }
  lr_wet_solver_free(&ws);
  gsl_vector_free(ref);
  gsl_matrix_free(dense);
  lr_force_work_free(&fw);
  lr_rank1_free(&h);
  free(fp), free(fm), free(hu), free(x0), free(t), free(f), free(v);
  lr_sim_free(s);
}

/* On a disk about c: dt k at x (k_confine outside, k_spread inside) and g = grad d = (x - c) /
   |x - c| in closed form. */
static double disk_term(const lr_ring *disk, const double *x, const lr_mechanics *mech, double dt, double g[2])
{
  double rho = hypot(x[0] - disk->cx, x[1] - disk->cy);
  g[0] = (x[0] - disk->cx) / rho, g[1] = (x[1] - disk->cy) / rho;
  return dt * (rho > disk->r_out ? mech->k_confine : mech->k_spread);
}

/* The confinement's terms on a disk of radius R about c, where d = |x - c| - R and grad d = (x -
   c) / |x - c| in closed form: every tissue-edge vertex pushed 0.3 um out (k_confine) or pulled
   0.3 um in (k_spread) gets dt k g g^T, and with those terms alone (eta 0) the wet solve is the
   blocks' own, v_i = (f_i - dt k (g . f_i) / (xi w_i + dt k) g) / (xi w_i) (Sherman-Morrison). */
static void test_confinement(void)
{
  lr_sim *s = make(LR_GEOM_DISK, 0, 40, 1, 0);
  lr_mesh *m = s->mesh;
  const lr_ring *disk = &s->pattern.ring[0];
  int n2 = 2 * m->nv, n_out = 0, n_in = 0;
  for (int v = 0; v < m->nv; v++)
    if (!lr_mesh_vertex_free(m, v) && lr_mesh_vertex_on_edge(m, v)) {
      double *x = m->x + 2 * v, dx = x[0] - disk->cx, dy = x[1] - disk->cy, rho = hypot(dx, dy);
      double to = disk->r_out + (v % 2 ? 0.3 : -0.3); /* alternately out and in */
      x[0] = disk->cx + dx * to / rho, x[1] = disk->cy + dy * to / rho;
      n_out += v % 2, n_in += !(v % 2);
    }
  lr_mechanics mech = lr_sim_mechanics(s);
  mech.k_confine = 100, mech.k_spread = 40;
  double dt = 0.005, worst = 0, *f = malloc((size_t)n2 * sizeof *f), *v = calloc((size_t)n2, sizeof *v);
  lr_rank1 h = {0};
  lr_force_work fw = {0};
  lr_forces_compute(m, &mech, &fw, f, s->pol, 30);
  lr_implicit_terms(&h, m, &fw, NULL, NULL, 0, 0, dt);
  h.n_edges = 0; /* the sites alone */
  char *seen = calloc((size_t)m->nv, 1);
  for (int k = 0; k < h.n_sites; k++) {
    int i = h.site[k];
    const double *b = h.site_k + 3 * k;
    double g[2], kk = disk_term(disk, m->x + 2 * i, &mech, dt, g);
    worst = fmax(worst, fmax(fabs(b[0] - kk * g[0] * g[0]), fmax(fabs(b[1] - kk * g[0] * g[1]), fabs(b[2] - kk * g[1] * g[1]))));
    seen[i]++;
  }
  int missed = 0;
  for (int i = 0; i < m->nv; i++)
    missed += !lr_mesh_vertex_free(m, i) && lr_mesh_vertex_on_edge(m, i) && seen[i] != 1;
  char name[160];
  snprintf(name, sizeof name, "a term at each of the %d tissue-edge vertices (%d out, %d in), once", n_out + n_in, n_out, n_in);
  tap_ok(h.n_sites == n_out + n_in && missed == 0, name);
  tap_close(worst, 0, 1e-15, "each is dt k g g^T, g = (x - c) / |x - c|, k = k_confine out, k_spread in");
  lr_wet_solver ws = {0};
  int st = lr_dissipation_velocity_wet(&ws, m, fw.edge_u, s->w, s->p.xi, 0, 0, &h, f, 1e-12, v);
  double dv = 0, vn = 0;
  for (int i = 0; i < m->nv; i++) {
    if (lr_mesh_vertex_free(m, i))
      continue;
    const double *fi = f + 2 * i;
    double g[2] = {0, 0}, kk = lr_mesh_vertex_on_edge(m, i) ? disk_term(disk, m->x + 2 * i, &mech, dt, g) : 0;
    double a = s->p.xi * s->w[i];
    double c = kk * (g[0] * fi[0] + g[1] * fi[1]) / (a + kk), ref[2] = {(fi[0] - c * g[0]) / a, (fi[1] - c * g[1]) / a};
    dv += pow(v[2 * i] - ref[0], 2) + pow(v[2 * i + 1] - ref[1], 2), vn += ref[0] * ref[0] + ref[1] * ref[1];
  }
  tap_ok(st == LR_OK, "the wet solve with the confinement's terms alone converges");
  tap_close(sqrt(dv / vn), 0, 1e-9, "(xi W + dt k g g^T) v = f against the blocks' closed form (Sherman-Morrison)");
  lr_wet_solver_free(&ws);
  lr_force_work_free(&fw);
  lr_rank1_free(&h);
  free(f), free(v), free(seen);
  lr_sim_free(s);
}

/* The WT double ring after 2 h at dt 0.003 h: its stiffest mode is past explicit Euler's limit
   (dt lambda > 2), while the implicit step's dissipation holds it (the rate of A^-1 H with
   A + dt H: below 2 / dt); run on, it stays bounded with few substeps. */
static void test_stiff_ring(void)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  p.semi_implicit = 1, p.dt_h = 0.003;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 1, &err);
  int st = !s;
  while (!st && s->t < 2)
    st = lr_sim_step(s, &err);
  double implicit = NAN, explicit = NAN;
  if (!st) {
    st = lr_stiffness_rate(s, 200, &implicit, &err);
    s->p.semi_implicit = 0;
    st |= lr_stiffness_rate(s, 200, &explicit, &err);
    s->p.semi_implicit = 1;
  }
  char name[160];
  snprintf(name, sizeof name, "dt %g h: explicit Euler's dt lambda = %.2f > 2, the implicit step's %.2f < 2", p.dt_h,
           explicit * p.dt_h, implicit * p.dt_h);
  tap_ok(!st && explicit * p.dt_h > 2 && implicit * p.dt_h < 2, name);
  long sub = s ? s->count.substeps : 0;
  while (!st && s->t < 4)
    st = lr_sim_step(s, &err);
  snprintf(name, sizeof name, "2 h more at dt %g h: no blow-up, %ld substeps (under 5%% of the steps)", p.dt_h, s ? s->count.substeps - sub : -1L);
  tap_ok(!st && s->count.substeps - sub < 0.05 * 2 / p.dt_h, name);
  lr_sim_free(s);
}

/* V1(r) = v_a mu_a r / sqrt(mu_a^2 r^2 + v_a^2) (paper Eq. vfinal) on a dry single ring at
   r = r_c, with the step ten times the explicit WT step. */
static void test_v1(void)
{
  const double va = 32.9, mua = 0.265, r = va / mua; /* paper: WT single-ring fit */
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  p.geometry = LR_GEOM_SINGLE, p.r_in_um = r - 5, p.r_out_um = r + 5, p.eta = 0;
  p.v_a_um_per_h = va, p.mu_a_per_h = mua, p.cell_area_um2 = 100, p.polarity_tangential = 1;
  p.semi_implicit = 1, p.dt_h = 0.002;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 11, &err);
  double sum = 0;
  int n = 0, st = !s;
  long steps = lrint(20 / p.dt_h), every = lrint(0.05 / p.dt_h); /* 20 h; mean over the last 10 */
  for (long k = 0; k < steps && !st; k++) {
    st = lr_sim_step(s, &err);
    if (!st && k >= steps / 2 && k % every == 0 && !(st = lr_sim_velocities(s, &err))) {
      sum += lr_sim_ring_omega(s, 0);
      n++;
    }
  }
  lr_sim_free(s);
  double rms = sqrt(((r - 5) * (r - 5) + (r + 5) * (r + 5)) / 2), v = n ? fabs(sum / n) * rms : NAN;
  double v1 = va * mua * rms / sqrt(mua * mua * rms * rms + va * va);
  char name[120];
  snprintf(name, sizeof name, "dt 0.002 h, single ring r = %.0f um: V = %.2f vs V1 = %.2f um/h (5%%)", rms, v, v1);
  tap_close(st ? NAN : v / v1, 1, 0.05, name);
}

int main(void)
{
  test_terms();
  test_solve(0);
  test_solve(1);
  test_confinement();
  test_stiff_ring();
  test_v1();
  return tap_done();
}
