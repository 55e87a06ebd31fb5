/* Forces and dissipation by their laws: forces against central differences of the energy on a
   shaken tissue, viscous forces that vanish for rigid motions, eta = 0 giving the dry velocities,
   and the wet solve's residual; the cell viscosity's rate for affine flows in closed form, its
   force as minus the gradient of half its rate, and the wet solve with it. */
#include "mesh/meshcheck.h"
#include "simtest.h"

#include "gradient.h"
#include "meshes.h"
#include "tap.h"

/* |f - A v| / |f| for the wet operator A v = xi w v - eta sum_j t_ij (t_ij . (v_j - v_i)), with
   the viscous part from lr_dissipation_viscous_force (edge units taken from the positions), not from the
   solver's own edge loop. */
static double wet_residual(const lr_mesh *m, const double *w, double xi, double eta, const double *v,
                           const double *f)
{
  size_t n2 = (size_t)m->nv * 2;
  double *visc = malloc(n2 * sizeof *visc), rn = 0, fn = 0;
  lr_dissipation_viscous_force(m, eta, v, visc);
  for (size_t i = 0; i < n2; i++) {
    double r = f[i] - (xi * w[i / 2] * v[i] - visc[i]);
    rn += r * r, fn += f[i] * f[i];
  }
  free(visc);
  return sqrt(rn / fn);
}

static double mechanics_energy(lr_mesh *m, void *mech, double *scratch)
{
  (void)scratch;
  return lr_forces_energy(m, mech);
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
  double *f = malloc((size_t)m->nv * 2 * sizeof *f);
  lr_force_work fw = {0};
  lr_forces_compute(m, &mech, &fw, f, NULL, 0);
  lr_force_work_free(&fw);
  int outside = 0, spread = 0;
  for (int v = 0; v < m->nv; v++) {
    if (lr_mesh_vertex_free(m, v))
      continue;
    double gx, gy, d = lr_pattern_distance(&s->pattern, lr_mesh_vertex_ring(m, v), m->x[2 * v], m->x[2 * v + 1], &gx, &gy);
    outside += d > 0;
    spread += d < 0 && lr_mesh_vertex_on_edge(m, v);
  }
  char name[160];
  snprintf(name, sizeof name, "%s: vertices outside the pattern (%d), edge vertices inside it (%d), short edges (%d)",
           what, outside, spread, short_edges);
  tap_ok(outside > 10 && spread > 10 && short_edges > 10, name);
  double worst = worst_gradient_error(m, f, 1e-5, mechanics_energy, &mech);
  snprintf(name, sizeof name, "%s: forces = -grad E by central differences (area, perimeter, confinement, spreading, tension, short edges)", what);
  tap_close(worst, 0, 1e-5, name);
  free(f);
  lr_sim_free(s);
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
  lr_dissipation_viscous_force(m, 0.7, v, out);
  for (int i = 0; i < n2; i++)
    worst = fabs(out[i]) > worst ? fabs(out[i]) : worst;
  tap_close(worst, 0, 1e-10, "no viscous force for rigid translation plus rotation");
  for (int i = 0; i < m->nv; i++) /* a shear does dissipate */
    v[2 * i] = 0.5 * m->x[2 * i + 1], v[2 * i + 1] = 0;
  lr_dissipation_viscous_force(m, 0.7, v, out);
  worst = 0;
  for (int i = 0; i < n2; i++)
    worst = fabs(out[i]) > worst ? fabs(out[i]) : worst;
  tap_ok(worst > 0.1, "a shear flow feels junctional viscosity");

  /* the wet solve: residual below tolerance; eta = 0 reproduces the dry velocities */
  double *f = malloc((size_t)n2 * sizeof *f), *w = malloc((size_t)m->nv * sizeof *w);
  double *vd = malloc((size_t)n2 * sizeof *vd);
  shake(s, 1.0);
  lr_force_work fw = {0};
  lr_forces_compute(m, &mech, &fw, f, s->pol, 32.9);
  lr_forces_friction_weights(m, w);
  memset(v, 0, (size_t)n2 * sizeof *v);
  lr_wet_solver ws = {0};
  TAP_OK(lr_dissipation_velocity_wet(&ws, m, fw.edge_u, w, 1, 0.7, 0, NULL, f, 1e-10, v) == 0);
  tap_ok(wet_residual(m, w, 1, 0.7, v, f) <= 1e-10, "wet solve residual |F - A v| / |F| below its tolerance");
  printf("# CG iterations from rest: %d\n", ws.iterations);
  /* the preconditioner kept from that geometry (it is refreshed every LR_WET_REFRESH solves)
     on a shaken one: still to tolerance */
  double *keep = malloc((size_t)n2 * sizeof *keep);
  memcpy(keep, m->x, (size_t)n2 * sizeof *keep);
  shake(s, 1.0);
  lr_forces_compute(m, &mech, &fw, f, s->pol, 32.9);
  int age = ws.age;
  memset(v, 0, (size_t)n2 * sizeof *v);
  TAP_OK(lr_dissipation_velocity_wet(&ws, m, fw.edge_u, w, 1, 0.7, 0, NULL, f, 1e-10, v) == 0);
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
    TAP_OK(lr_dissipation_velocity_wet(&ws, m, fw.edge_u, w, 1, 0.7, 0, NULL, f, 1e-8, v) == 0);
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
  lr_forces_compute(m, &mech, &fw, f, s->pol, 32.9);
  lr_dissipation_velocity_dry(m, w, 1, f, vd);
  memset(v, 0, (size_t)n2 * sizeof *v);
  TAP_OK(lr_dissipation_velocity_wet(&ws, m, fw.edge_u, w, 1, 0, 0, NULL, f, 1e-13, v) == 0);
  worst = 0;
  for (int i = 0; i < n2; i++)
    worst = fmax(worst, fabs(v[i] - vd[i]) / (fabs(vd[i]) + 1));
  tap_close(worst, 0, 1e-11, "eta = 0 gives exactly the dry velocities");
  /* the traction (forces with traction minus without): F_a p_J / n_J from each cell J of a
     vertex, summed here over the cells' vertex lists */
  double *g = calloc((size_t)n2, sizeof *g), *want = calloc((size_t)n2, sizeof *want);
  lr_forces_compute(m, &mech, &fw, f, s->pol, 32.9);
  lr_forces_compute(m, &mech, &fw, g, NULL, 0);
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
  lr_forces_compute(m, &free_tissue, &fw, f, s->pol, 32.9);
  lr_dissipation_velocity_dry(m, w, 1, f, vd);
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

/* The cell viscosity by its laws. On the unit square, the flow v = L x gives grad v = L exactly
   (the divergence theorem is exact for affine flows), so the rate is eta_c A |sym L|^2: for the
   shear L = [[0, g], [0, 0]], eta_c g^2 / 2; rigid translations and rotations dissipate nothing.
   On a shaken tissue the force is minus the gradient of half the rate (a quadratic form), and
   the wet solve with it leaves the residual against these independent terms below tolerance. */
static void test_cell_viscosity(void)
{
  lr_mesh *sq = lr_mesh_alloc(4, 1);
  const double xy[8] = {0, 0, 1, 0, 1, 1, 0, 1};
  memcpy(sq->x, xy, sizeof xy);
  for (int k = 0; k < 4; k++)
    sq->cv[k] = k, sq->vf[3 * k] = 0, sq->vf[3 * k + 1] = sq->vf[3 * k + 2] = LR_OUT;
  sq->cn[0] = 4;
  double v[8], out[8], rate = -1, g = 0.7;
  for (int k = 0; k < 4; k++)
    v[2 * k] = g * xy[2 * k + 1], v[2 * k + 1] = 0;
  TAP_OK(lr_dissipation_cell_force(sq, 2.0, v, out, &rate) == LR_OK);
  tap_close(rate, 2.0 * g * g / 2, 1e-14, "cell viscosity: simple shear g of the unit square dissipates eta_c g^2 / 2");
  for (int k = 0; k < 4; k++) /* dilation L = I: |sym L|^2 = 2 */
    v[2 * k] = xy[2 * k], v[2 * k + 1] = xy[2 * k + 1];
  lr_dissipation_cell_force(sq, 2.0, v, out, &rate);
  tap_close(rate, 2.0 * 2, 1e-14, "... a uniform dilation dissipates 2 eta_c A");
  double worst = 0;
  for (int k = 0; k < 4; k++) /* rotation about (0.3, -0.2) plus a translation */
    v[2 * k] = -(xy[2 * k + 1] + 0.2) + 1.5, v[2 * k + 1] = xy[2 * k] - 0.3 - 0.4;
  lr_dissipation_cell_force(sq, 2.0, v, out, &rate);
  for (int i = 0; i < 8; i++)
    worst = fmax(worst, fabs(out[i]));
  tap_ok(fabs(rate) < 1e-14 && worst < 1e-14, "... a rigid motion: no dissipation, no force");
  lr_mesh_free(sq);

  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 2, 0.2);
  lr_mesh *m = s->mesh;
  shake(s, 1.0);
  int n2 = 2 * m->nv;
  double *u = malloc((size_t)n2 * sizeof *u), *f = malloc((size_t)n2 * sizeof *f);
  double *w = malloc((size_t)m->nv * sizeof *w), *vel = calloc((size_t)n2, sizeof *vel);
  double *cell = malloc((size_t)n2 * sizeof *cell), *edge = malloc((size_t)n2 * sizeof *edge);
  for (int i = 0; i < n2; i++)
    u[i] = sin(1.3 * i) + 0.5 * cos(0.7 * i * i);
  double eta_c = 30, h = 1e-4, rp, rm;
  lr_dissipation_cell_force(m, eta_c, u, cell, &rate);
  worst = 0;
  double scale = 0;
  for (int i = 0; i < n2; i += 7) {
    double keep = u[i];
    u[i] = keep + h, lr_dissipation_cell_force(m, eta_c, u, edge, &rp);
    u[i] = keep - h, lr_dissipation_cell_force(m, eta_c, u, edge, &rm);
    u[i] = keep;
    worst = fmax(worst, fabs(cell[i] + (rp - rm) / (4 * h)));
    scale = fmax(scale, fabs(cell[i]));
  }
  tap_ok(rate > 0 && worst < 1e-6 * scale, "cell viscosity force = -d(rate/2)/dv (central differences, a shaken tissue)");
  lr_mechanics mech = lr_sim_mechanics(s);
  lr_force_work fw = {0};
  lr_forces_compute(m, &mech, &fw, f, s->pol, 32.9);
  lr_forces_friction_weights(m, w);
  lr_wet_solver ws = {0};
  TAP_OK(lr_dissipation_velocity_wet(&ws, m, fw.edge_u, w, 1, 0.7, eta_c, NULL, f, 1e-10, vel) == LR_OK);
  lr_dissipation_viscous_force(m, 0.7, vel, edge);
  lr_dissipation_cell_force(m, eta_c, vel, cell, &rate);
  double rn = 0, fn = 0;
  for (int i = 0; i < n2; i++) {
    double r = f[i] - (w[i / 2] * vel[i] - edge[i] - cell[i]);
    rn += r * r, fn += f[i] * f[i];
  }
  printf("# wet solve with eta_c %g: %d CG iterations, residual %g\n", eta_c, ws.iterations, sqrt(rn / fn));
  tap_ok(sqrt(rn / fn) <= 1e-10, "wet solve with a cell viscosity: |F - A v| / |F| below its tolerance");
  lr_wet_solver_free(&ws), lr_force_work_free(&fw);
  free(u), free(f), free(w), free(vel), free(cell), free(edge);
  lr_sim_free(s);
}

int main(void)
{
  test_forces(LR_GEOM_SINGLE, 70, 100, "single ring");
  test_forces(LR_GEOM_DOUBLE, 90, 100, "double ring");
  test_viscous();
  test_cell_viscosity();
  return tap_done();
}
