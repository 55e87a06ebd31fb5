/* The simulation: initial tissue, forces, dissipation, polarity, T1s, blow-up detection. */
#include "model/sim.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void lr_sim_free(lr_sim *s)
{
  if (!s)
    return;
  lr_mesh_free(s->mesh);
  free(s->a0), free(s->theta), free(s->pol), free(s->f), free(s->v), free(s->v_prev), free(s->v_prev2), free(s->w), free(s->area), free(s->cvel);
  free(s->scratch), free(s->touched), free(s->held), free(s->queued), free(s->guard_list), free(s->margin), free(s->events), free(s->x_old), free(s->born), free(s->partner);
  free(s->edge_next);
  lr_wet_solver_free(&s->wet);
  lr_contact_free(&s->contact);
  gsl_rng_free(s->rng);
  free(s);
}

static void cell_velocities(lr_sim *s)
{
  const lr_mesh *m = s->mesh;
  for (int c = 0; c < m->nc; c++) {
    const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
    double vx = 0, vy = 0;
    for (int j = 0; j < m->cn[c]; j++)
      vx += s->v[2 * l[j]], vy += s->v[2 * l[j] + 1];
    s->cvel[2 * c] = vx / m->cn[c];
    s->cvel[2 * c + 1] = vy / m->cn[c];
  }
}

int lr_sim_velocities(lr_sim *s, lr_error *err)
{
  lr_mesh *m = s->mesh;
  lr_forces(m, &s->mech, s->f, s->area, s->margin);
  for (int c = 0; c < m->nc; c++)
    if (!(s->area[c] > 0))
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): cell %d is %s (area %g)", s->step,
                          s->t, c, isnan(s->area[c]) ? "not a number" : "inverted or of zero area",
                          s->area[c]);
  if (isnan(lr_contact_forces(&s->contact, m, s->f)))
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  if (s->active)
    lr_active_forces(m, s->pol, s->p.xi * s->p.v_a_um_per_h, s->f);
  if (s->weights_stale) {
    lr_friction_weights(m, s->w);
    s->weights_stale = 0;
  }
  if (s->p.eta > 0) {
    /* initial guess: the velocities extrapolated quadratically from the last three solves
       (1.3 CG iterations a step against 1.7 for a linear extrapolation on the double ring) */
    for (int i = 0; i < 2 * m->nv; i++) {
      double v = s->v[i];
      s->v[i] = 3 * (v - s->v_prev[i]) + s->v_prev2[i];
      s->v_prev2[i] = s->v_prev[i];
      s->v_prev[i] = v;
    }
    int st = lr_velocity_wet(&s->wet, m, s->w, s->p.xi, s->p.eta, s->f, s->p.cg_tol, s->v);
    s->cg_iterations += s->wet.iterations;
    if (st)
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): the wet solve %s (residual %g)",
                          s->step, s->t, st == LR_ENOMEM ? "ran out of memory" : "did not converge",
                          s->wet.residual);
  } else {
    memcpy(s->v_prev, s->v, (size_t)m->nv * 2 * sizeof *s->v);
    lr_velocity_dry(m, s->w, s->p.xi, s->f, s->v);
  }
  cell_velocities(s);
  return LR_OK;
}

static void polarity_vectors(lr_sim *s)
{
  for (int c = 0; c < s->mesh->nc; c++)
    s->pol[2 * c] = cos(s->theta[c]), s->pol[2 * c + 1] = sin(s->theta[c]);
}

/* d th_J / dt = mu_a / n_J sum_K sin(th_K^vel - th_J) + sqrt(2 D_r) xi(t), with
   sin(th_K^vel - th_J) = p_J x v_K / |v_K|; a resting neighbour (|v_K| ~ 0) does not pull.
   p_J is turned by the same angle, by Taylor series for the small angles of a step (below
   1e-3 rad the first terms left out, x^6 / 720 and x^7 / 5040, are under 1e-20). */
static void update_polarity(lr_sim *s, double dt)
{
  const lr_mesh *m = s->mesh;
  double mu = s->p.mu_a_per_h, vmin = 1e-9 * (s->p.v_a_um_per_h + 1);
  double noise = s->p.noise_rot_per_h > 0 ? sqrt(2 * s->p.noise_rot_per_h * dt) : 0;
  double *dir = s->scratch, *turn = s->scratch + 2 * m->nc; /* unit cell velocities (0: at rest) */
  for (int c = 0; c < m->nc; c++) {
    const double *vc = s->cvel + 2 * c;
    double speed = sqrt(vc[0] * vc[0] + vc[1] * vc[1]);
    dir[2 * c] = speed > vmin ? vc[0] / speed : 0;
    dir[2 * c + 1] = speed > vmin ? vc[1] / speed : 0;
  }
  for (int c = 0; c < m->nc; c++) {
    double px = s->pol[2 * c], py = s->pol[2 * c + 1], sum = 0;
    int n = m->nn[c];
    for (int k = 0; k < n; k++) {
      const double *uk = dir + 2 * m->nb[(size_t)c * LR_MESH_MAXV + k];
      sum += px * uk[1] - py * uk[0];
    }
    turn[c] = n > 0 ? dt * mu * sum / n : 0;
  }
  for (int c = 0; c < m->nc; c++) {
    double a = turn[c] + (noise > 0 ? gsl_ran_gaussian_ziggurat(s->rng, noise) : 0);
    s->theta[c] += a;
    if (fabs(s->theta[c]) > M_PI)
      s->theta[c] = remainder(s->theta[c], 2 * M_PI);
    double ca, sa, a2 = a * a;
    if (fabs(a) < 1e-3)
      ca = 1 - a2 / 2 * (1 - a2 / 12), sa = a * (1 - a2 / 6 * (1 - a2 / 20));
    else
      ca = cos(a), sa = sin(a);
    double px = s->pol[2 * c], py = s->pol[2 * c + 1];
    s->pol[2 * c] = ca * px - sa * py;
    s->pol[2 * c + 1] = sa * px + ca * py;
  }
}

/* 1 when edge (a, b) was born in a T1 less than the cooldown ago: flipping it back now would
   be a flip-flop. */
static int young(const lr_sim *s, int a, int b)
{
  return s->partner[a] == b && s->partner[b] == a && s->t - s->born[a] < s->p.t1_cooldown_h;
}

/* A detachment opens the exterior between two cells; inside the pattern, away from its edge,
   that would be a wound in a tissue that adheres everywhere on the pattern, so it is refused
   when the edge's midpoint lies deeper than a quarter of a cell length inside the pattern. */
static int wound(const lr_sim *s, int left, int a, int b)
{
  const lr_mesh *m = s->mesh;
  int right, pa, pb;
  lr_topo_faces(m, left, a, b, &right, &pa, &pb);
  if (pa != LR_OUT && pb != LR_OUT)
    return 0;
  double mx = 0.5 * (m->x[2 * a] + m->x[2 * b]), my = 0.5 * (m->x[2 * a + 1] + m->x[2 * b + 1]), gx, gy;
  double d = lr_pattern_distance(&s->pattern, m->ring[left], mx, my, &gx, &gy);
  return d < -0.25 * sqrt(s->p.cell_area_um2);
}

/* Records the edge a T1 made. */
static void birth(lr_sim *s, const lr_t1 *t1)
{
  if (t1->va < 0)
    return; /* a split makes no edge */
  s->partner[t1->va] = t1->vb, s->partner[t1->vb] = t1->va;
  s->born[t1->va] = s->born[t1->vb] = s->t;
}

static int log_event(lr_sim *s, const lr_t1 *t1)
{
  if (s->nevents == s->cap_events) {
    int cap = s->cap_events ? 2 * s->cap_events : 256;
    lr_event *e = realloc(s->events, (size_t)cap * sizeof *e);
    if (!e)
      return LR_ENOMEM;
    s->events = e;
    s->cap_events = cap;
  }
  lr_event *e = &s->events[s->nevents++];
  e->t = s->t;
  e->kind = t1->kind;
  int cells[4] = {t1->lost_a, t1->lost_b, t1->gained_a, t1->gained_b};
  e->lost_a = cells[0], e->lost_b = cells[1], e->gained_a = cells[2], e->gained_b = cells[3];
  for (int k = 0; k < 4; k++) {
    if (cells[k] == LR_OUT)
      e->center[2 * k] = e->center[2 * k + 1] = NAN;
    else
      lr_mesh_center(s->mesh, cells[k], &e->center[2 * k], &e->center[2 * k + 1]);
  }
  return LR_OK;
}

static int touched_any(const lr_sim *s, const int *cells, int n)
{
  for (int k = 0; k < n; k++)
    if (cells[k] != LR_OUT && s->touched[cells[k]])
      return 1;
  return 0;
}

/* Two parts of the tissue edge that meet (an edge vertex within the contact range of an
   edge-edge, on its exterior side) zip together: the tissue adheres wherever it touches. The
   candidates are the contact pairs found before the move; skipped after a T1 changed the edge
   list this step. */
static int do_zips(lr_sim *s, int *changed)
{
  lr_mesh *m = s->mesh;
  const lr_contact *c = &s->contact;
  double reach = s->p.contact_range_um, h = s->p.t1_length_um * s->p.t1_new_factor;
  for (int i = 0; i < c->npairs; i++) {
    int v = c->pairs[2 * i], k = c->pairs[2 * i + 1];
    const lr_edge e = m->e[k];
    if (e.right != LR_OUT || e.a == v || e.b == v || !lr_vertex_on_edge(m, v))
      continue;
    double t, dx, dy;
    if (lr_point_segment(m->x + 2 * v, m->x + 2 * e.a, m->x + 2 * e.b, &t, &dx, &dy) >= reach)
      continue;
    int cells[4] = {m->vf[3 * v], m->vf[3 * v + 1], m->vf[3 * v + 2], e.left};
    if (touched_any(s, cells, 4))
      continue;
    lr_t1 z[2];
    if (lr_topo_zip(m, v, e.a, e.b, h, z) != LR_T1_OK)
      continue;
    for (int j = 0; j < 4; j++)
      if (cells[j] != LR_OUT)
        s->touched[cells[j]] = 1;
    if (s->active) {
      s->n_t1[LR_T1_ZIP]++;
      if (log_event(s, &z[0]) || log_event(s, &z[1]))
        return LR_ENOMEM;
    }
    *changed = 1;
  }
  return LR_OK;
}

/* A hole of three edges (exterior enclosed by three cells, left by a zip) whose perimeter is
   below six new-edge lengths closes into one vertex. Counts the three-edge holes it saw. */
static void close_holes(lr_sim *s, int *changed)
{
  lr_mesh *m = s->mesh;
  s->holes_seen = 0;
  for (int v = 0; v < m->nv; v++)
    s->edge_next[v] = -1;
  for (int k = 0; k < m->ne; k++)
    if (m->e[k].right == LR_OUT)
      s->edge_next[m->e[k].a] = m->e[k].b;
  double most = 6 * s->p.t1_length_um * s->p.t1_new_factor;
  for (int a = 0; a < m->nv; a++) {
    int b = s->edge_next[a], c = b >= 0 ? s->edge_next[b] : -1;
    if (c < 0 || s->edge_next[c] != a || a > b || a > c)
      continue; /* not a three-edge loop, or not its smallest vertex */
    s->holes_seen++;
    const double *xa = m->x + 2 * a, *xb = m->x + 2 * b, *xc = m->x + 2 * c;
    double per = hypot(xb[0] - xa[0], xb[1] - xa[1]) + hypot(xc[0] - xb[0], xc[1] - xb[1]) +
                 hypot(xa[0] - xc[0], xa[1] - xc[1]);
    if (per >= most)
      continue;
    int cells[3] = {lr_mesh_edge_face(m, a, b), lr_mesh_edge_face(m, b, c), lr_mesh_edge_face(m, c, a)};
    if (touched_any(s, cells, 3) || lr_topo_close_hole(m, a, b, c) != LR_T1_OK)
      continue;
    for (int j = 0; j < 3; j++)
      s->touched[cells[j]] = 1;
    s->edge_next[a] = s->edge_next[b] = s->edge_next[c] = -1;
    s->holes_closed++;
    *changed = 1;
  }
}

/* Flips every edge shorter than the T1 length, at most one change per cell per step. */
static int do_t1s(lr_sim *s)
{
  lr_mesh *m = s->mesh;
  double l1 = s->p.t1_length_um, l2 = l1 * l1, ln2 = l2 * s->p.t1_new_factor * s->p.t1_new_factor;
  int changed = 0;
  memset(s->touched, 0, (size_t)m->nc);
  for (int k = 0; k < m->ne; k++) {
    const lr_edge e = m->e[k];
    if (lr_mesh_vertex_free(m, e.a) || lr_mesh_vertex_free(m, e.b))
      continue; /* removed by a split earlier in this pass */
    const double *a = m->x + 2 * e.a, *b = m->x + 2 * e.b;
    double dx = b[0] - a[0], dy = b[1] - a[1];
    /* an edge the fold guard holds cannot shrink further (a needle-shaped corner that would
       fold): it flips from three new-edge lengths; a young edge flips back only when it has
       collapsed (below a quarter of the T1 length): that flip did not take */
    int held = s->held[e.a] || s->held[e.b];
    double len2 = dx * dx + dy * dy;
    if (len2 >= (held ? 9 * ln2 : l2) || (young(s, e.a, e.b) && len2 >= l2 / 16))
      continue;
    int right, pa, pb;
    lr_topo_faces(m, e.left, e.a, e.b, &right, &pa, &pb);
    int faces[4] = {e.left, right, pa, pb}, busy = 0;
    for (int f = 0; f < 4; f++)
      busy |= faces[f] != LR_OUT && s->touched[faces[f]];
    if (busy)
      continue;
    if (wound(s, e.left, e.a, e.b)) {
      s->refused_t1++;
      s->refused_by[0]++;
      continue;
    }
    lr_t1 t1;
    lr_t1_refusal why = lr_topo_t1(m, e.a, e.b, l1 * s->p.t1_new_factor, &t1);
    if (why == LR_T1_SPLITS_TISSUE) /* a junction between two parts of the edge: cut it */
      why = lr_topo_split(m, e.a, e.b, &t1);
    if (why != LR_T1_OK) {
      s->refused_t1++;
      s->refused_by[why]++;
      continue;
    }
    for (int f = 0; f < 4; f++)
      if (faces[f] != LR_OUT)
        s->touched[faces[f]] = 1;
    birth(s, &t1);
    changed = 1;
    if (s->active) {
      s->n_t1[t1.kind]++;
      if (log_event(s, &t1))
        return LR_ENOMEM;
    }
  }
  if (!changed && do_zips(s, &changed))
    return LR_ENOMEM;
  if (changed && lr_mesh_update_cells(m, s->touched))
    return LR_ENOMEM;
  int closed = 0;
  if (changed || s->holes_seen) /* only a topological change makes a new hole */
    close_holes(s, &closed);
  s->contact.stale |= changed | closed; /* edge indices and positions changed */
  s->weights_stale |= changed | closed;
  return closed ? lr_mesh_update_cells(m, s->touched) : LR_OK;
}

/* Fast test: positive area and only left turns (convex) implies simple, for a cell that was
   simple a step ago; anything else gets the full test. */
static int cell_ok(const lr_mesh *m, int c)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c], convex = 1;
  double X[LR_MESH_MAXV + 2], Y[LR_MESH_MAXV + 2], a = 0;
  for (int j = 0; j < n; j++)
    X[j + 1] = m->x[2 * l[j]], Y[j + 1] = m->x[2 * l[j] + 1];
  X[0] = X[n], Y[0] = Y[n], X[n + 1] = X[1], Y[n + 1] = Y[1];
  for (int j = 1; j <= n; j++) {
    double turn = (X[j] - X[j - 1]) * (Y[j + 1] - Y[j]) - (Y[j] - Y[j - 1]) * (X[j + 1] - X[j]);
    convex &= turn > 0;
    a += X[j] * Y[j + 1] - X[j + 1] * Y[j];
  }
  if (!(a > 0))
    return 0;
  return convex || lr_mesh_cell_valid(m, c);
}

/* Queues the cells of vertex v for the next pass of the fold guard. */
static void requeue(lr_sim *s, int v, int *next, int *nnext)
{
  for (int k = 0; k < 3; k++) {
    int c = s->mesh->vf[3 * v + k];
    if (c >= 0 && !s->queued[c])
      s->queued[c] = 1, next[(*nnext)++] = c;
  }
}

/* The fold guard: an edge vertex that passed through an edge-edge is held, with that edge, at
   its previous position, and so are the vertices of a cell that the move made non-simple once
   halving their move four times did not help. Holding only moves back towards the previous,
   valid positions, so the checks end with every cell simple and the tissue edge planar; short
   edges are then left to the T1 pass. */
static int guard_folds(lr_sim *s, double moved, lr_error *err)
{
  lr_mesh *m = s->mesh;
  memset(s->held, 0, (size_t)m->nv);
  memset(s->queued, 0, (size_t)m->nc);
  /* the first pass checks every cell but those convex enough, before the move, to stay convex
     after a move of at most `moved` per vertex (lr_forces' margins); later passes the cells
     whose vertices the last pass moved */
  int *list = s->guard_list, *next = s->guard_list + m->nc, nlist = 0, nnext = 0;
  for (int c = 0; c < m->nc; c++)
    if (!(s->margin[2 * c] > 4 * moved * s->margin[2 * c + 1] + 4 * moved * moved))
      list[nlist++] = c;
  for (int pass = 0; nlist > 0 || pass == 0; pass++) { /* restores only move towards the valid old state */
    if (pass == 1000)
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): the mesh could not be kept planar",
                          s->step, s->t);
    int cv, ce;
    while (lr_contact_crossing(&s->contact, m, s->x_old, &cv, &ce)) {
      /* an edge vertex went through an edge-edge: hold all three where they were */
      int vs[3] = {cv, m->e[ce].a, m->e[ce].b};
      for (int j = 0; j < 3; j++) {
        m->x[2 * vs[j]] = s->x_old[2 * vs[j]];
        m->x[2 * vs[j] + 1] = s->x_old[2 * vs[j] + 1];
        s->held[vs[j]] = 1;
        requeue(s, vs[j], next, &nnext);
      }
      if (s->active)
        s->held_moves += 3;
    }
    for (int i = 0; i < nlist; i++) {
      int c = list[i];
      if (cell_ok(m, c))
        continue;
      /* the first passes halve the move of the cell's vertices (a short step may be valid and
         lets a squeezed cell go on deforming); then they are held */
      double keep = pass < 4 ? 0.5 : 0;
      const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
      for (int j = 0; j < m->cn[c]; j++) {
        int v = l[j];
        double *x = m->x + 2 * v, *x0 = s->x_old + 2 * v;
        if (x[0] != x0[0] || x[1] != x0[1]) {
          x[0] = x0[0] + keep * (x[0] - x0[0]);
          x[1] = x0[1] + keep * (x[1] - x0[1]);
          if (keep == 0)
            s->held[v] = 1, s->held_moves += s->active;
          requeue(s, v, next, &nnext);
        }
      }
    }
    int *t = list;
    list = next, next = t, nlist = nnext, nnext = 0;
    for (int i = 0; i < nlist; i++)
      s->queued[list[i]] = 0;
  }
  return LR_OK;
}

/* Moves every vertex by h times its velocity (capped), then the fold guard and the topological
   changes. */
static int advance(lr_sim *s, double h, lr_error *err)
{
  lr_mesh *m = s->mesh;
  if (s->active)
    update_polarity(s, h);
  double cap = s->p.max_move_um, moved2 = 0;
  memcpy(s->x_old, m->x, (size_t)m->nv * 2 * sizeof *m->x);
  for (int i = 0; i < m->nv; i++) {
    double dx = s->v[2 * i] * h, dy = s->v[2 * i + 1] * h, d2 = dx * dx + dy * dy;
    if (!isfinite(d2))
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): vertex %d (of cell %d) moved to NaN",
                          s->step, s->t, i, m->vf[3 * i] >= 0 ? m->vf[3 * i] : m->vf[3 * i + 1]);
    if (d2 > cap * cap) { /* Chaste's rule: no vertex moves more than half the T1 length per step */
      double d = sqrt(d2);
      dx *= cap / d, dy *= cap / d, d2 = cap * cap;
      if (s->active)
        s->capped_moves++;
    }
    moved2 = d2 > moved2 ? d2 : moved2;
    m->x[2 * i] += dx;
    m->x[2 * i + 1] += dy;
  }
  int st = guard_folds(s, sqrt(moved2), err);
  if (st)
    return st;
  return do_t1s(s) ? lr_error_set(err, LR_ENOMEM, "out of memory") : LR_OK;
}

int lr_sim_step(lr_sim *s, lr_error *err)
{
  lr_mesh *m = s->mesh;
  int st = lr_sim_velocities(s, err);
  if (st)
    return st;
  /* explicit Euler oscillates in the stiffest elastic modes once dt exceeds about 2 xi / K (the
     dry model's narrow trains at dt = 0.0005 h); the oscillation shows as moves beyond the
     cap by a vertex whose velocity turned back since the last step (period 2); such a step is
     taken in substeps in which no vertex moves more than half the cap. A vertex that is fast
     without turning back (after a T1) or that the fold guard held last step (it turns back
     because it was held) is only capped, as in Chaste. */
  double dt = s->p.dt_h, cap = s->p.max_move_um, fastest = 0, t0 = s->t, lim = cap * cap / (dt * dt);
  int oscillates = 0;
  for (int i = 0; i < m->nv; i++) {
    const double *v = s->v + 2 * i, *u = s->v_prev + 2 * i;
    double v2 = v[0] * v[0] + v[1] * v[1];
    fastest = v2 > fastest ? v2 : fastest;
    oscillates |= v2 > lim && v[0] * u[0] + v[1] * u[1] < 0 && !s->held[i];
  }
  fastest = sqrt(fastest) * dt;
  int n = oscillates ? (int)fmin(ceil(2 * fastest / cap), LR_MAX_SUBSTEPS) : 1;
  for (int j = 0; j < n; j++) {
    if (j > 0 && (st = lr_sim_velocities(s, err)))
      return st;
    s->t = t0 + j * (dt / n);
    if ((st = advance(s, dt / n, err)))
      return st;
  }
  if (s->active)
    s->substeps += n - 1;
  s->step++;
  s->t = s->active ? s->step * dt : t0 + dt;
  return LR_OK;
}

double lr_sim_ring_omega(const lr_sim *s, int k)
{
  const lr_mesh *m = s->mesh;
  const lr_ring *r = &s->pattern.ring[k];
  double sum = 0;
  int n = 0;
  for (int c = 0; c < m->nc; c++) {
    if (m->ring[c] != k)
      continue;
    double cx, cy;
    lr_mesh_center(m, c, &cx, &cy);
    double dx = cx - r->cx, dy = cy - r->cy, d2 = dx * dx + dy * dy;
    if (d2 > 0) {
      sum += (dx * s->cvel[2 * c + 1] - dy * s->cvel[2 * c]) / d2;
      n++;
    }
  }
  return n ? sum / n : NAN;
}

void lr_sim_clear_events(lr_sim *s) { s->nevents = 0; }

lr_sim *lr_sim_alloc(const lr_params *p, unsigned long seed, lr_error *err)
{
  if (lr_params_check(p, err))
    return NULL;
  lr_sim *s = calloc(1, sizeof *s);
  if (!s) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    return NULL;
  }
  s->p = *p;
  s->seed = seed;
  s->rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (!s->rng) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    lr_sim_free(s);
    return NULL;
  }
  gsl_rng_set(s->rng, seed);
  lr_params_pattern(p, &s->pattern);
  double *pts;
  int *real, *ring, n;
  if (lr_pattern_seeds(&s->pattern, p->cell_area_um2 / p->packing, 0.02, s->rng, &pts, &real, &ring, &n, err)) {
    lr_sim_free(s);
    return NULL;
  }
  s->mesh = lr_mesh_voronoi(pts, real, ring, n, err);
  free(pts), free(real), free(ring);
  if (!s->mesh) {
    lr_sim_free(s);
    return NULL;
  }
  lr_mesh *m = s->mesh;
  /* spare vertex slots: a zip adds two vertices, a split or a closing hole removes two */
  if (lr_mesh_reserve(m, m->nv / 4 + 16)) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    lr_sim_free(s);
    return NULL;
  }
  s->edge_next = malloc((size_t)m->nv * sizeof *s->edge_next);
  s->a0 = malloc((size_t)m->nc * sizeof *s->a0);
  s->theta = malloc((size_t)m->nc * sizeof *s->theta);
  s->pol = malloc((size_t)m->nc * 2 * sizeof *s->pol);
  s->area = malloc((size_t)m->nc * sizeof *s->area);
  s->cvel = calloc((size_t)m->nc * 2, sizeof *s->cvel);
  s->scratch = malloc((size_t)m->nc * 3 * sizeof *s->scratch);
  s->touched = malloc((size_t)m->nc);
  s->held = calloc((size_t)m->nv, 1);
  s->queued = calloc((size_t)m->nc, 1);
  s->guard_list = malloc((size_t)m->nc * 2 * sizeof *s->guard_list);
  s->margin = malloc((size_t)m->nc * 2 * sizeof *s->margin);
  s->x_old = malloc((size_t)m->nv * 2 * sizeof *s->x_old);
  s->born = malloc((size_t)m->nv * sizeof *s->born);
  s->partner = malloc((size_t)m->nv * sizeof *s->partner);
  s->f = malloc((size_t)m->nv * 2 * sizeof *s->f);
  s->v = calloc((size_t)m->nv * 2, sizeof *s->v);
  s->v_prev = calloc((size_t)m->nv * 2, sizeof *s->v_prev);
  s->v_prev2 = calloc((size_t)m->nv * 2, sizeof *s->v_prev2);
  s->w = malloc((size_t)m->nv * sizeof *s->w);
  if (!s->a0 || !s->theta || !s->pol || !s->area || !s->cvel || !s->scratch || !s->touched || !s->held || !s->queued || !s->guard_list || !s->margin || !s->x_old || !s->born || !s->partner || !s->edge_next || !s->f || !s->v || !s->v_prev || !s->v_prev2 || !s->w) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    lr_sim_free(s);
    return NULL;
  }
  for (int v = 0; v < m->nv; v++)
    s->partner[v] = -1, s->born[v] = -INFINITY;
  s->weights_stale = 1;
  s->holes_seen = 1; /* look once */
  for (int c = 0; c < m->nc; c++) {
    s->a0[c] = p->cell_area_um2 * (1 + gsl_ran_gaussian_ziggurat(s->rng, p->area_noise));
    if (s->a0[c] < 0.2 * p->cell_area_um2)
      s->a0[c] = 0.2 * p->cell_area_um2;
    s->theta[c] = gsl_rng_uniform(s->rng) * 2 * M_PI - M_PI;
  }
  s->contact.delta = p->contact_range_um;
  s->contact.k = p->k_contact_per_h;
  s->contact.max_move = p->max_move_um;
  s->contact.skin = 2 * p->max_move_um; /* rebuilt about every 2 max_move / (v dt) steps */
  s->mech = (lr_mechanics){&s->pattern, s->a0, p->shape_index * sqrt(p->cell_area_um2),
                           p->k_area, p->k_perimeter, p->edge_tension, p->k_confine, p->k_spread};
  /* passive relaxation; its rearrangements are not logged */
  s->t = -p->t_relax_h;
  long nrelax = (long)ceil(p->t_relax_h / p->dt_h - 1e-9);
  for (long k = 0; k < nrelax; k++)
    if (lr_sim_step(s, err)) {
      lr_sim_free(s);
      return NULL;
    }
  if (p->polarity_tangential)
    for (int c = 0; c < m->nc; c++) {
      double cx, cy;
      lr_mesh_center(m, c, &cx, &cy);
      const lr_ring *r = &s->pattern.ring[m->ring[c]];
      s->theta[c] = atan2(cx - r->cx, -(cy - r->cy)); /* direction of (-(y - cy), x - cx) */
    }
  polarity_vectors(s);
  s->active = 1;
  s->t = 0;
  s->step = 0;
  s->capped_moves = 0;
  s->substeps = 0;
  s->held_moves = 0;
  s->refused_t1 = 0;
  memset(s->refused_by, 0, sizeof s->refused_by);
  s->cg_iterations = 0;
  memset(s->n_t1, 0, sizeof s->n_t1);
  s->holes_closed = 0;
  return s;
}
