/* The simulation: initial tissue, forces, dissipation, polarity, time steps (with substeps),
   blow-up detection; the fold guard and the topological changes have their own modules. */
#include "model/sim.h"

#include "base/vec2.h"
#include "mesh/voronoi.h"
#include "model/guard.h"
#include "model/implicit.h"
#include "model/remodel.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

void lr_sim_free(lr_sim *s)
{
  if (!s)
    return;
  lr_mesh_free(s->mesh);
  free(s->a0), free(s->theta), free(s->pol), free(s->f), free(s->v), free(s->integ.v_prev),
  free(s->integ.v_prev2), free(s->w), free(s->cvel), free(s->cmove);
  free(s->scratch), free(s->remodel.touched), free(s->guard.held), free(s->integ.flips),
  free(s->guard.queued), free(s->guard.guard_list), free(s->guard.margin), free(s->guard.move2),
  free(s->guard.cell_move), free(s->remodel.events), free(s->guard.x_old), free(s->remodel.born),
  free(s->remodel.partner);
  free(s->remodel.edge_next), free(s->remodel.edge_start);
  lr_wet_solver_free(&s->wet);
  lr_rank1_free(&s->stiff);
  lr_force_work_free(&s->fw);
  lr_contact_free(&s->contact);
  lr_outline_free(&s->outline);
  gsl_rng_free(s->rng);
  free(s);
}

static void cell_velocities(lr_sim *s)
{
  const lr_mesh *m = s->mesh;
  for (int c = 0; c < m->nc; c++) {
    const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
    lr_v2 sum = {0, 0};
    for (int j = 0; j < m->cn[c]; j++)
      sum += lr_v2_get(s->v, l[j]);
    lr_v2_set(s->cvel, c, sum / (double)m->cn[c]);
  }
}

/* Adds weight times each cell's mean vertex move since x_old over h to cmove. */
static void add_cell_moves(lr_sim *s, double h, double weight)
{
  const lr_mesh *m = s->mesh;
  for (int c = 0; c < m->nc; c++) {
    const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
    lr_v2 sum = {0, 0};
    for (int j = 0; j < m->cn[c]; j++)
      sum += lr_v2_get(m->x, l[j]) - lr_v2_get(s->guard.x_old, l[j]);
    lr_v2_set(s->cmove, c, lr_v2_get(s->cmove, c) + sum * (weight / (h * m->cn[c])));
  }
}

/* The contact's parameters from s->p; a change rebuilds its pair list (the cut-off depends on
   them). */
static void contact_params(lr_sim *s)
{
  lr_contact *c = &s->contact;
  const lr_params *p = &s->p;
  if (c->delta == p->contact_range_um && c->k == p->k_contact_per_h && c->max_move == p->max_move_um)
    return;
  c->delta = p->contact_range_um, c->k = p->k_contact_per_h, c->max_move = p->max_move_um;
  c->skin = 2 * p->max_move_um; /* rebuilt about every 2 max_move / (v dt) steps */
  c->stale = 1;
}

int lr_sim_velocities(lr_sim *s, lr_error *err)
{
  lr_mesh *m = s->mesh;
  lr_mechanics k = lr_sim_mechanics(s);
  if (lr_forces_compute(m, &k, &s->fw, s->f, s->active ? s->pol : NULL, s->p.xi * s->p.v_a_um_per_h))
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  const double *shape = s->fw.shape;
  for (int c = 0; c < m->nc; c++)
    if (!(shape[2 * c] > 0))
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): cell %d is %s (area %g)", s->step,
                          s->t, c, isnan(shape[2 * c]) ? "not a number" : "inverted or of zero area",
                          shape[2 * c]);
  contact_params(s);
  if (lr_contact_forces(&s->contact, m, s->f, NULL))
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  s->outline.delta = s->p.contact_range_um, s->outline.k = s->p.k_outline_per_h;
  if (lr_outline_forces(&s->outline, m, s->f, NULL))
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  const lr_rank1 *stiff = NULL;
  if (s->p.semi_implicit) {
    if (lr_implicit_terms(&s->stiff, m, &s->fw, &s->outline, &s->contact, s->p.k_area, s->p.k_perimeter,
                          s->p.dt_h))
      return lr_error_set(err, LR_ENOMEM, "out of memory");
    stiff = &s->stiff;
  }
  if (s->p.eta > 0 || s->p.eta_cell > 0 || stiff) {
    /* initial guess: the velocities extrapolated linearly from the last two solves (at the
       default step fewer CG iterations than a quadratic extrapolation, which overshoots the
       transients after topological changes, or the last velocities) */
    double *guess = s->integ.v_prev2; /* the oldest buffer takes the guess; the others shift */
    for (int i = 0; i < m->nv; i++)
      lr_v2_set(guess, i, 2 * lr_v2_get(s->v, i) - lr_v2_get(s->integ.v_prev, i));
    s->integ.v_prev2 = s->integ.v_prev, s->integ.v_prev = s->v, s->v = guess;
    int st = lr_dissipation_velocity_wet(&s->wet, m, s->fw.edge_u, s->w, s->p.xi, s->p.eta, s->p.eta_cell, stiff,
                                         s->f, s->p.cg_tol, s->v);
    s->count.cg_iterations += s->wet.iterations;
    s->count.relaxations += s->wet.relaxed;
    if (st)
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): the wet solve %s (residual %g)",
                          s->step, s->t, st == LR_ENOMEM ? "ran out of memory" : "did not converge",
                          s->wet.residual);
  } else {
    double *oldest = s->integ.v_prev2; /* the last two evaluations are kept (oscillation test) */
    s->integ.v_prev2 = s->integ.v_prev, s->integ.v_prev = s->v, s->v = oldest;
    lr_dissipation_velocity_dry(m, s->w, s->p.xi, s->f, s->v);
  }
  cell_velocities(s);
  s->evaluated = 1;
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
  const double *one_over = s->one_over; /* 1 / n for the neighbour counts: no division per cell */
  for (int c = 0; c < m->nc; c++) {
    const double *vc = s->cvel + 2 * c;
    double speed = sqrt(vc[0] * vc[0] + vc[1] * vc[1]), inv = speed > vmin ? 1 / speed : 0;
    dir[2 * c] = vc[0] * inv;
    dir[2 * c + 1] = vc[1] * inv;
  }
  for (int c = 0; c < m->nc; c++) {
    double px = s->pol[2 * c], py = s->pol[2 * c + 1], sum = 0;
    int n = m->nn[c];
    for (int k = 0; k < n; k++) {
      const double *uk = dir + 2 * m->nb[(size_t)c * LR_MESH_MAXV + k];
      sum += px * uk[1] - py * uk[0];
    }
    turn[c] = n > 0 ? dt * mu * sum * one_over[n] : 0;
  }
  for (int c = 0; c < m->nc; c++) {
    double a = turn[c] + (noise > 0 ? gsl_ran_gaussian_ziggurat(s->rng, noise) : 0);
    s->theta[c] += a;
    if (fabs(s->theta[c]) > M_PI)
      s->theta[c] = remainder(s->theta[c], 2 * M_PI);
    double ca, sa, a2 = a * a;
    if (fabs(a) < 1e-3)
      ca = 1 - a2 * 0.5 * (1 - a2 * (1.0 / 12)), sa = a * (1 - a2 * (1.0 / 6) * (1 - a2 * 0.05));
    else
      ca = cos(a), sa = sin(a);
    double px = s->pol[2 * c], py = s->pol[2 * c + 1];
    s->pol[2 * c] = ca * px - sa * py;
    s->pol[2 * c + 1] = sa * px + ca * py;
  }
}

/* Moves every vertex by h times its velocity (capped), then the fold guard and the topological
   changes. */
static int advance(lr_sim *s, double h, double weight, lr_error *err)
{
  lr_mesh *m = s->mesh;
  s->evaluated = 0;
  if (s->active)
    update_polarity(s, h);
  double cap = s->p.max_move_um, moved2 = 0;
  for (int i = 0; i < m->nv; i++) {
    lr_v2 at = lr_v2_get(m->x, i), dx = lr_v2_get(s->v, i) * h;
    double d2 = lr_v2_dot(dx, dx);
    lr_v2_set(s->guard.x_old, i, at);
    if (!isfinite(d2))
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): vertex %d (of cell %d) moved to NaN",
                          s->step, s->t, i, m->vf[3 * i] >= 0 ? m->vf[3 * i] : m->vf[3 * i + 1]);
    if (d2 > cap * cap) { /* Chaste's rule: no vertex moves more than half the T1 length per step */
      double d = sqrt(d2);
      dx *= cap / d, d2 = cap * cap;
      if (s->active)
        s->count.capped_moves++;
    }
    moved2 = d2 > moved2 ? d2 : moved2;
    s->guard.move2[i] = d2;
    lr_v2_set(m->x, i, at + dx);
  }
  int st = lr_guard_folds(s, err);
  if (st)
    return st;
  lr_outline_moved(&s->outline, m, s->guard.cell_move);
  add_cell_moves(s, h, weight);
  return lr_remodel(s, sqrt(moved2)) ? lr_error_set(err, LR_ENOMEM, "out of memory") : LR_OK;
}

int lr_sim_step(lr_sim *s, lr_error *err)
{
  lr_mesh *m = s->mesh;
  /* a frame's evaluation at these positions is this step's (evaluating twice would also spoil
     the wet solve's extrapolated guess, and the output rate would change the run) */
  int st = s->evaluated ? LR_OK : lr_sim_velocities(s, err);
  if (st)
    return st;
  /* Explicit Euler multiplies a mode of relaxation rate lambda by 1 - lambda dt per step: past
     lambda dt = 2 the mode flips sign every step and grows. The stiffest modes (the area modes
     of elongated cells on the tissue edge) stiffen as the trains stretch: in the dry double
     ring lambda dt passes 2 within hours at dt = 0.0005 h (2.2 at 8 h, 2.4 at 16 h; wet 1.4 and
     1.7), so the instability is watched for at every vertex, two ways:
     - growth: the velocity's change turned back (dv_n . dv_(n-1) < 0) and grew, above a floor
       of a thousandth of the cap per step, in about four steps running (a count per vertex
       that such a step raises and any other lowers: an unstable mode does it every step, the
       flows of a fluid tissue now and then, which at one step in a row would halve a fifth to
       half of a 1e3-cell disk's steps for nothing): the step is taken in two halves, which
       turns the factor to 1 - lambda dt / 2, inside (-1, 0) for lambda dt < 4;
     - a move beyond the cap by a vertex whose velocity turned back: substeps in which no vertex
       moves more than half the cap.
     A vertex that is fast without turning back (after a T1) or that the fold guard held last
     step (it turns back because it was held) is only capped, as in Chaste. */
  double dt = s->p.dt_h, cap = s->p.max_move_um, fastest = 0, t0 = s->t, lim = cap * cap / (dt * dt);
  double floor2 = 1e-6 * lim;
  int oscillates = 0, grows = 0;
  const double *vel = s->v, *vel1 = s->integ.v_prev, *vel2 = s->integ.v_prev2;
  const char *held = s->guard.held;
  unsigned char *flips = s->integ.flips; /* locals: its char stores could alias everything else */
  int flipping = s->integ.n_flipping;
  for (int i = 0; i < m->nv; i++) {
    lr_v2 v = lr_v2_get(vel, i), vp = lr_v2_get(vel1, i);
    lr_v2 d1 = v - vp, d0 = vp - lr_v2_get(vel2, i);
    double v2 = lr_v2_dot(v, v), turn = lr_v2_dot(d1, d0);
    fastest = v2 > fastest ? v2 : fastest;
    if (v2 > lim && lr_v2_dot(v, vp) < 0 && !held[i])
      oscillates = 1;
    if (turn < 0 || (flipping > 0 && flips[i])) { /* rare: 1 vertex-step in 1000 on the ring */
      double a2 = lr_v2_dot(d1, d1);
      int flip = turn < 0 && a2 > floor2 && a2 > lr_v2_dot(d0, d0) && !held[i];
      int count = flips[i] + (flip ? 1 : flips[i] > 0 ? -1 : 0);
      flipping += (count > 0) - (flips[i] > 0);
      flips[i] = (unsigned char)(count < LR_FLIPS_UNSTABLE ? count : LR_FLIPS_UNSTABLE);
      grows |= count >= LR_FLIPS_UNSTABLE;
    }
  }
  s->integ.n_flipping = flipping;
  fastest = sqrt(fastest) * dt;
  int n = oscillates ? (int)fmin(ceil(2 * fastest / cap), LR_MAX_SUBSTEPS) : grows ? 2 : 1;
  memset(s->cmove, 0, 2 * (size_t)m->nc * sizeof *s->cmove);
  for (int j = 0; j < n; j++) {
    if (j > 0 && (st = lr_sim_velocities(s, err)))
      return st;
    s->t = t0 + j * (dt / n);
    if ((st = advance(s, dt / n, 1.0 / n, err)))
      return st;
  }
  if (s->active)
    s->count.substeps += n - 1;
  s->step++;
  s->t = s->active ? s->step * dt : t0 + dt;
  return LR_OK;
}

lr_mechanics lr_sim_mechanics(const lr_sim *s)
{
  const lr_params *p = &s->p;
  return (lr_mechanics){&s->pattern, s->a0, p->shape_index * sqrt(p->cell_area_um2), p->k_area, p->k_perimeter,
                        p->edge_tension, p->k_confine, p->k_spread, p->k_short_edge, 0.5 * p->t1_length_um};
}

double lr_sim_ring_omega(const lr_sim *s, int k)
{
  const lr_mesh *m = s->mesh;
  double *center = malloc(2 * ((size_t)m->nc + 1) * sizeof *center);
  if (!center)
    return NAN;
  for (int c = 0; c < m->nc; c++)
    lr_mesh_center(m, c, &center[2 * c], &center[2 * c + 1]);
  double omega = lr_pattern_ring_omega(&s->pattern, k, m->ring, center, s->cmove, m->nc);
  free(center);
  return omega;
}

const lr_sim_counts *lr_sim_counts_of(const lr_sim *s) { return &s->count; }

void lr_sim_vertex_velocities(const lr_sim *s, double *v)
{
  const lr_mesh *m = s->mesh;
  for (int i = 0; i < m->nv; i++)
    lr_v2_set(v, i, lr_mesh_vertex_free(m, i) ? (lr_v2){NAN, NAN} : lr_v2_get(s->v, i));
}

const lr_event *lr_sim_events(const lr_sim *s, int *n)
{
  *n = s->remodel.nevents;
  return s->remodel.events;
}

void lr_sim_clear_events(lr_sim *s) { s->remodel.nevents = 0; }

#define LR_SEEDINGS 8 /* draws of the seed points before the initial tissue is given up */

/* The Voronoi tissue of the pattern's seed points; concentric rings, which do not interact, and
   the double ring's two tissues each on its own. Cells several times longer than the ring is
   wide can leave a seed point at the double ring's neck with a degenerate cell (2 vertices) for
   one draw of the lattice's phase and jitter and not for the next: up to LR_SEEDINGS draws are made (the first, whose
   random numbers every working seed already used, decides whenever it works). */
static lr_mesh *initial_mesh(const lr_pattern *pattern, double cell_area, gsl_rng *rng, lr_error *err)
{
  int parts = pattern->kind == LR_GEOM_CONCENTRIC || pattern->apart ? pattern->nrings : 1;
  lr_mesh *part[LR_MAXRINGS] = {NULL}, *m = NULL;
  int k = 0;
  for (; k < parts; k++) {
    for (int draw = 0; draw < LR_SEEDINGS && !part[k]; draw++) {
      double *pts;
      int *real, *ring, n;
      if (lr_pattern_seeds(pattern, parts > 1 ? k : -1, cell_area, 0.02, rng, &pts, &real, &ring, &n, err))
        break;
      part[k] = lr_mesh_voronoi(pts, real, ring, n, err);
      free(pts), free(real), free(ring);
    }
    const lr_ring *r = &pattern->ring[parts > 1 ? k : 0];
    double width = r->r_out - r->r_in, length = cell_area / width;
    if (!part[k] && r->r_in > 0 && length > 2 * width) { /* a hint for narrow rings */
      char msg[LR_ERRLEN];
      snprintf(msg, sizeof msg, "%s", err->msg);
      lr_error_set(err, LR_EINVAL, "%s, in each of %d seedings (cells %.3g um long in a %.3g um ring: try "
                   "smaller cells or a wider ring)", msg, LR_SEEDINGS, length, width);
    }
    if (!part[k])
      break;
  }
  if (k == parts) {
    m = parts > 1 ? lr_mesh_merge(part, parts) : part[0];
    if (!m)
      lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  for (int j = 0; j < parts && parts > 1; j++)
    lr_mesh_free(part[j]);
  return m;
}

/* The per-vertex and per-cell arrays of the state (their owners' and the simulator's). */
static int alloc_arrays(lr_sim *s, const lr_mesh *m)
{
  s->remodel.edge_next = malloc((size_t)m->nv * sizeof *s->remodel.edge_next);
  s->remodel.edge_start = malloc((size_t)m->nv * sizeof *s->remodel.edge_start);
  s->a0 = malloc((size_t)m->nc * sizeof *s->a0);
  s->theta = malloc((size_t)m->nc * sizeof *s->theta);
  s->pol = malloc((size_t)m->nc * 2 * sizeof *s->pol);
  s->cvel = calloc((size_t)m->nc * 2, sizeof *s->cvel);
  s->cmove = calloc((size_t)m->nc * 2, sizeof *s->cmove);
  s->scratch = malloc((size_t)m->nc * 3 * sizeof *s->scratch);
  s->remodel.touched = malloc((size_t)m->nc);
  s->guard.held = calloc((size_t)m->nv, 1);
  s->integ.flips = calloc((size_t)m->nv, 1);
  s->guard.queued = calloc((size_t)m->nc, 1);
  s->guard.guard_list = malloc((size_t)m->nc * 2 * sizeof *s->guard.guard_list);
  s->guard.margin = calloc((size_t)m->nc, sizeof *s->guard.margin); /* 0: checked at the first step */
  s->guard.move2 = malloc((size_t)m->nv * sizeof *s->guard.move2);
  s->guard.cell_move = malloc((size_t)m->nc * sizeof *s->guard.cell_move);
  s->guard.x_old = malloc((size_t)m->nv * 2 * sizeof *s->guard.x_old);
  s->remodel.born = malloc((size_t)m->nv * sizeof *s->remodel.born);
  s->remodel.partner = malloc((size_t)m->nv * sizeof *s->remodel.partner);
  s->f = malloc((size_t)m->nv * 2 * sizeof *s->f);
  s->v = calloc((size_t)m->nv * 2, sizeof *s->v);
  s->integ.v_prev = calloc((size_t)m->nv * 2, sizeof *s->integ.v_prev);
  s->integ.v_prev2 = calloc((size_t)m->nv * 2, sizeof *s->integ.v_prev2);
  s->w = malloc((size_t)m->nv * sizeof *s->w);
  return !s->a0 || !s->theta || !s->pol || !s->cvel || !s->scratch || !s->remodel.touched ||
         !s->guard.held || !s->integ.flips || !s->guard.queued || !s->guard.guard_list ||
         !s->guard.margin || !s->guard.move2 || !s->guard.cell_move || !s->guard.x_old ||
         !s->remodel.born || !s->remodel.partner || !s->remodel.edge_next ||
         !s->remodel.edge_start || !s->f || !s->v || !s->integ.v_prev || !s->integ.v_prev2 ||
         !s->w || !s->cmove ? LR_ENOMEM : LR_OK;
}

/* The passive relaxation before t = 0 (its rearrangements are not logged), then the polarities
   and the clock at t = 0. */
static int relax_and_start(lr_sim *s, lr_error *err)
{
  const lr_params *p = &s->p;
  lr_mesh *m = s->mesh;
  s->t = -p->t_relax_h;
  long nrelax = (long)ceil(p->t_relax_h / p->dt_h - 1e-9);
  for (long k = 0; k < nrelax; k++)
    if (lr_sim_step(s, err))
      return LR_ENUM;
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
  memset(&s->count, 0, sizeof s->count); /* t = 0: the relaxation is not counted */
  return LR_OK;
}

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
  s->stiffest_rate = NAN;
  s->rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (!s->rng) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    lr_sim_free(s);
    return NULL;
  }
  gsl_rng_set(s->rng, seed);
  lr_params_pattern(p, &s->pattern);
  s->mesh = initial_mesh(&s->pattern, p->cell_area_um2 / p->packing, s->rng, err);
  if (!s->mesh) {
    lr_sim_free(s);
    return NULL;
  }
  lr_mesh *m = s->mesh;
  /* spare vertex slots: a zip takes two, a split or a closing hole frees two (with no slot left
     a zip is refused and contact keeps the edges apart). Every vertex loop runs over the spares
     too: few of them. */
  if (lr_mesh_reserve(m, m->nv / 16 + 16) || alloc_arrays(s, m)) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    lr_sim_free(s);
    return NULL;
  }
  for (int k = 1; k <= LR_MESH_MAXV; k++)
    s->one_over[k] = 1.0 / k;
  for (int v = 0; v < m->nv; v++)
    s->remodel.partner[v] = -1, s->remodel.born[v] = -INFINITY, s->remodel.edge_next[v] = -1;
  lr_forces_friction_weights(m, s->w);
  s->remodel.holes_seen = 1; /* look once */
  for (int c = 0; c < m->nc; c++) {
    s->a0[c] = p->cell_area_um2 * (1 + gsl_ran_gaussian_ziggurat(s->rng, p->area_noise));
    if (s->a0[c] < 0.2 * p->cell_area_um2)
      s->a0[c] = 0.2 * p->cell_area_um2;
    s->theta[c] = gsl_rng_uniform(s->rng) * 2 * M_PI - M_PI;
  }
  contact_params(s);
  if (relax_and_start(s, err)) {
    lr_sim_free(s);
    return NULL;
  }
  return s;
}
