/* The simulator by its laws: monotone passive relaxation, trains of cells on the rings, the fold
   guard on collapsed notches, invariants over a long run and across topological changes, the
   single-ring law V1(r) = v_a mu_a r / sqrt(mu_a^2 r^2 + v_a^2) (paper Eq. vfinal), both flow
   modes on double rings, parameters that act and the same bits for the same seed. */
#include "mesh/meshcheck.h"
#include "simtest.h"
#include "model/guard.h"
#include "model/remodel.h"
#include "meshes.h"
#include "tap.h"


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
   vertices at every step). */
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
   to the border, so that cracks open and zip, junctions split and holes close (all three happen
   in seed 27). */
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
      lr_forces_friction_weights(s->mesh, w); /* the updated weights against a fresh computation */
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

/* A T1 changes four cells: their margins no longer hold, so the next fold guard checks them. */
static void test_margins_after_t1(void)
{
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0.2);
  lr_mesh *m = s->mesh;
  lr_error err;
  int k = 0;
  while (m->e[k].right < 0 || lr_mesh_vertex_on_edge(m, m->e[k].a) || lr_mesh_vertex_on_edge(m, m->e[k].b))
    k++; /* a bulk edge */
  int a = m->e[k].a, b = m->e[k].b, cells[2] = {m->e[k].left, m->e[k].right};
  double mx = 0.5 * (m->x[2 * a] + m->x[2 * b]), my = 0.5 * (m->x[2 * a + 1] + m->x[2 * b + 1]);
  for (int j = 0; j < 2; j++) { /* shrink it to 5% */
    int v = j ? b : a;
    m->x[2 * v] = mx + 0.05 * (m->x[2 * v] - mx), m->x[2 * v + 1] = my + 0.05 * (m->x[2 * v + 1] - my);
  }
  lr_sim_velocities(s, &err); /* edge lengths of the shrunk mesh */
  for (int j = 0; j < 2; j++)
    lr_guard_cell_margin(m, cells[j], &s->guard.margin[cells[j]]);
  int valid_before = s->guard.margin[cells[0]] > 0 && s->guard.margin[cells[1]] > 0;
  long t1s = s->count.n_t1[0];
  lr_remodel(s, 0);
  tap_ok(valid_before && s->count.n_t1[0] == t1s + 1 && s->guard.margin[cells[0]] == -INFINITY &&
             s->guard.margin[cells[1]] == -INFINITY,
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
  while (m->e[k].right < 0 || lr_mesh_vertex_on_edge(m, m->e[k].a) || lr_mesh_vertex_on_edge(m, m->e[k].b))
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
  lr_forces_compute(m, &mech, &s->fw, f, s->pol, 32.9); /* the kept confinement list */
  lr_forces_compute(m, &mech, &fresh, g, s->pol, 32.9);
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
  test_lists_after_bulk_t1();
  test_relaxation();
  test_initial_trains();
  test_long_cells_double();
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
