/* The simulator by its laws: monotone passive relaxation, trains of cells on the rings, the
   single-ring law V1(r) = v_a mu_a r / sqrt(mu_a^2 r^2 + v_a^2) (paper Eq. vfinal), both flow
   modes on double rings, parameters that act, recorded velocities that are the cells' motion and
   the same bits for the same seed. */
#include "mesh/meshcheck.h"
#include "simtest.h"
#include "meshes.h"
#include "tap.h"


static void test_relaxation(void)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  /* explicit Euler is a gradient flow for small steps: dt well below the elastic time */
  p.geometry = LR_GEOM_DISK, p.r_out_um = 50, p.v_a_um_per_h = 0, p.dt_h = 0.0002, p.k_area = 1;
  p.cell_area_um2 = 100; /* the first defaults: T1s stay rare, so nearly every step is compared */
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 4, &err);
  lr_mechanics mech = lr_sim_mechanics(s);
  shake(s, 0.3);
  double e0 = lr_forces_energy(s->mesh, &mech), prev = e0;
  int monotone = 1, skipped = 0;
  long t1s = 0, held = 0;
  for (int k = 0; k < 2000; k++) {
    lr_sim_step(s, &err);
    double e = lr_forces_energy(s->mesh, &mech);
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
    former_wt(&p);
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
  former_wt(&p);
  p.cell_area_um2 = 800, p.t_relax_h = 0.05;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 3, &err);
  if (!s)
    printf("# %s\n", err.msg);
  tap_ok(s && lr_mesh_check(s->mesh, &err) == 0, "a double ring of cells seven times longer than its bands are wide builds");
  lr_sim_free(s);
}

/* Mean |omega| r over the last part of a single ring of mid-radius r, width 10 um. */
static double ring_speed(double r, double va, double mua, double *rms)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  p.geometry = LR_GEOM_SINGLE, p.r_in_um = r - 5, p.r_out_um = r + 5, p.eta = 0;
  p.v_a_um_per_h = va, p.mu_a_per_h = mua, p.cell_area_um2 = 100;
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
    double rms, v = ring_speed(radii[k], va, mua, &rms);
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
    former_wt(&p);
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

/* One source for each parameter: a parameter changed in s->p after the allocation acts at the
   next evaluation. With every force switched off there, nothing moves. */
static void test_parameters_act(void)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0.2);
  lr_error err;
  s->p.v_a_um_per_h = 0, s->p.k_area = s->p.k_perimeter = s->p.k_confine = s->p.k_spread = 0;
  s->p.k_contact_per_h = s->p.k_outline_per_h = 0;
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
    s->cmove[2 * c] = -w[m->ring[c]] * (cy - r->cy), s->cmove[2 * c + 1] = w[m->ring[c]] * (cx - r->cx);
  }
  tap_close(lr_sim_ring_omega(s, 0), w[0], 1e-12, "a rigid rotation of ring 0 gives its angular velocity");
  tap_close(lr_sim_ring_omega(s, 1), w[1], 1e-12, "... and of ring 1, about its own centre");
  lr_sim_free(s);
}

/* On the double ring's one tissue cells cross the neck: a cell counts for the ring it is in.
   Every third cell is labelled with the other ring (as if it had crossed) while each band
   still turns rigidly at its own rate: each ring's angular velocity stays its band's. */
static void test_ring_omega_crossed(void)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0.2);
  const double w[2] = {0.27, -0.41};
  lr_mesh *m = s->mesh;
  for (int c = 0; c < m->nc; c++) {
    double cx, cy;
    lr_mesh_center(m, c, &cx, &cy);
    int in = cx > 0; /* the rings' centres are (-100, 0) and (100, 0) */
    const lr_ring *r = &s->pattern.ring[in];
    s->cmove[2 * c] = -w[in] * (cy - r->cy), s->cmove[2 * c + 1] = w[in] * (cx - r->cx);
    if (c % 3 == 0)
      m->ring[c] = 1 - m->ring[c];
  }
  tap_close(lr_sim_ring_omega(s, 0), w[0], 1e-12, "cells labelled with the other ring count for the ring they are in");
  tap_close(lr_sim_ring_omega(s, 1), w[1], 1e-12, "... in both rings");
  lr_sim_free(s);
}

/* The recorded cell velocity is the motion of the last step: the solver's velocity where every
   move went through (no cap, no held move, no substep), and at most n max_move_um / dt where
   the cap binds (n the step's substeps, each moving a vertex at most the cap), whatever the
   solver's velocity. */
static void test_recorded_motion(void)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 2, 0.2);
  lr_error err;
  double worst = 0;
  int clean = 0;
  for (int k = 0; k < 200; k++) {
    long capped = s->count.capped_moves, held = s->count.held_moves, sub = s->count.substeps;
    if (lr_sim_step(s, &err))
      break;
    if (s->count.capped_moves != capped || s->count.held_moves != held || s->count.substeps != sub)
      continue;
    clean++;
    for (int i = 0; i < 2 * s->mesh->nc; i++) /* cvel: the solver's, at the step's start */
      worst = fmax(worst, fabs(s->cmove[i] - s->cvel[i]) / fmax(1, fabs(s->cvel[i])));
  }
  printf("# %d of 200 steps without a capped or held move: largest difference %.2g um/h\n", clean, worst);
  tap_ok(clean > 100 && worst < 1e-9, "steps whose moves all went through: the recorded velocity is the solver's");
  lr_sim_free(s);
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  p.max_move_um = 1e-4; /* every move capped: 0.2 um/h at most */
  s = lr_sim_alloc(&p, 2, &err);
  double over = 0, solver = 0; /* the recorded speed over its bound, the fastest solver cell */
  for (int k = 0; k < 20 && s; k++) {
    long sub = s->count.substeps;
    if (lr_sim_step(s, &err))
      break;
    double bound = (double)(s->count.substeps - sub + 1) * p.max_move_um / p.dt_h;
    for (int c = 0; c < s->mesh->nc; c++) {
      over = fmax(over, hypot(s->cmove[2 * c], s->cmove[2 * c + 1]) / bound);
      solver = fmax(solver, hypot(s->cvel[2 * c], s->cvel[2 * c + 1]));
    }
  }
  printf("# moves capped at 1e-4 um: recorded speeds reach %.3g of their bound; fastest solver cell %.3g um/h\n",
         over, solver);
  tap_ok(s && over <= 1 + 1e-9 && solver > 1, "capped moves: the recorded velocity is the motion, not the solver's");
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

int main(void)
{
  test_relaxation();
  test_initial_trains();
  test_long_cells_double();
  test_ring_omega();
  test_ring_omega_crossed();
  test_recorded_motion();
  test_parameters_act();
  test_determinism();
  test_v1();
  test_modes();
  return tap_done();
}
