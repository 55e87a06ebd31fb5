/* The remodelling by its laws: mesh invariants, the vertex count and the friction weights across
   every kind of topological change over long runs; no collapsed edge or stalled notch; a T1
   voids the changed cells' fold-guard margins and keeps the contact and confinement lists a
   fresh build would find. */
#include "mesh/meshcheck.h"
#include "model/contact.h"
#include "model/forces.h"
#include "model/guard.h"
#include "model/remodel.h"
#include "simtest.h"
#include "meshes.h"
#include "tap.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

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
  former_wt(&p);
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
   hour of 12 are there more than two held moves a step. */
static void test_notch_closes(void)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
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
   in seed 12). */
static void test_long_run(int rough)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  p.eta = 0;
  p.cell_area_um2 = 100, p.v_a_um_per_h = 32.9, p.mu_a_per_h = 0.265; /* the first defaults */
  /* on the overlapping rings, filled neck and outline of the set seed 12 was chosen in */
  p.center_distance_um = 196, p.neck_fillet_um = 20, p.k_perimeter = 20, p.k_outline_per_h = 200, p.dt_h = 0.0005;
  if (rough)
    p.k_area = 1, p.k_spread = 0;
  const char *what = rough ? " (soft, no spreading)" : "";
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, rough ? 12 : 7, &err);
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
    tap_ok(s->count.held_moves == 0, "the fold guard never held a vertex (cells of 100 um^2)");
  }
  lr_sim_free(s);
}

/* The number of (cell, neighbour) pairs whose cells belong to different rings. */
static int cross_neighbours(const lr_mesh *m)
{
  int n = 0;
  for (int c = 0; c < m->nc; c++)
    for (int k = 0; k < m->nn[c]; k++)
      n += m->ring[m->nb[c * LR_MESH_MAXV + k]] != m->ring[c];
  return n;
}

/* The double ring's two tissues (double_tissues = 2): each starts on its own side of the
   bisector of the centres (x = 0), and over 4 h no cell gains a neighbour of the other ring
   (zips across are refused) while the mesh invariants hold. */
static void test_two_tissues(void)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  p.double_tissues = 2;
  p.t_relax_h = 0; /* the seeding's sides, before the two press on each other */
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 1, &err);
  if (!s) {
    printf("# %s\n", err.msg);
    tap_ok(0, "two tissues: the double ring builds");
    return;
  }
  const lr_mesh *m = s->mesh;
  int sides = 1, ok = 1, cross = cross_neighbours(m);
  for (int v = 0; v < m->nv; v++)
    if (!lr_mesh_vertex_free(m, v))
      sides &= lr_mesh_vertex_ring(m, v) == 0 ? m->x[2 * v] < 0 : m->x[2 * v] > 0;
  tap_ok(sides, "two tissues: each ring's vertices start on its side of the bisector");
  long steps = lrint(4 / p.dt_h), every = lrint(0.2 / p.dt_h);
  for (long k = 0; k < steps && ok; k++) {
    if (lr_sim_step(s, &err))
      printf("# %s\n", err.msg), ok = 0;
    if (k % every == every - 1) {
      if (lr_mesh_check(s->mesh, &err))
        printf("# t = %g: %s\n", s->t, err.msg), ok = 0;
      cross += cross_neighbours(s->mesh);
    }
  }
  tap_ok(ok, "two tissues: 4 h of steps, the mesh invariants holding every 0.2 h");
  tap_ok(cross == 0, "two tissues: no cell ever has a neighbour of the other ring");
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
  s->contact.stale = 1; /* the contact list built here, at these positions, as a fresh search's */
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
  test_margins_after_t1();
  test_collapsed_notch();
  test_notch_closes();
  test_long_run(0);
  test_long_run(1);
  test_two_tissues();
  return tap_done();
}
