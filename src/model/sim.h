/* The simulation: an active (polar), dry or wet vertex model confined on a pattern, stepped by
   explicit (or linearly implicit) Euler, with T1 transitions in the bulk and on the tissue edge logged as events. */
#ifndef LR_SIM_H
#define LR_SIM_H

#include "base/error.h"
#include "mesh/mesh.h"
#include "mesh/pattern.h"
#include "mesh/topo.h"
#include "model/contact.h"
#include "model/outline.h"
#include "model/dissipation.h"
#include "model/forces.h"
#include "model/params.h"

#include <gsl/gsl_rng.h>

/* One topological change: time, kind, the pair losing contact, the pair gaining it (LR_OUT is
   the exterior) and the four cells' centres at that time (NaN for the exterior). */
typedef struct {
  double t;
  int kind; /* lr_t1_kind */
  int lost_a, lost_b, gained_a, gained_b;
  double center[8]; /* lost_a, lost_b, gained_a, gained_b: x, y each */
} lr_event;

/* What a run did since t = 0: its topological changes and how hard the integration worked (the
   run file's /numerics and rheo-sim's summary). */
typedef struct {
  long n_t1[5];       /* by lr_t1_kind (a zip counts once) */
  long holes_closed;
  long refused_t1;
  long refused_by[6]; /* by lr_t1_refusal; [0]: detachments that would wound the tissue */
  long capped_moves;
  long substeps;      /* extra substeps: halved steps where a vertex's oscillation grew, and
                         substeps where one oscillated beyond the cap */
  long held_moves;    /* vertices held back because their move would fold a cell */
  long cg_iterations;
  long relaxations;   /* local relaxations of the wet solves (vertices) */
} lr_sim_counts;

#define LR_MAX_SUBSTEPS 64 /* most substeps one step is split into */
#define LR_FLIPS_UNSTABLE 4 /* flips (see lr_sim) that mark a vertex oscillating unstably */

/* The fold guard's state (model/guard). */
typedef struct {
  double *margin;    /* nc: how far each cell's vertices may still move before it could fold */
  double *move2;     /* nv: squared move of each vertex in the last move */
  double *cell_move; /* nc: each cell's largest vertex move in it (scratch) */
  double *x_old;    /* 2nv positions before the last move */
  char *held;       /* nv: vertex held back by the fold guard this step */
  char *queued;     /* nc: cell queued for the fold guard's next pass */
  int *guard_list;  /* 2nc: the fold guard's cells to check, this pass and the next */
} lr_guard_state;

/* The remodelling's state (model/remodel): T1 ages, the tissue edge for the hole search, the
   event log (read it with the run file's writer or lr_run_record). */
typedef struct {
  double *born;     /* nv: time of the T1 that made the vertex's newest edge */
  int *partner;     /* nv: the other end of that edge (-1: none) */
  char *touched;    /* nc: cell changed topology this step */
  int *edge_next;   /* nv: the next vertex along the tissue edge (hole search; -1 between) */
  int *edge_start;  /* nv: the tissue-edge vertices (hole search) */
  lr_event *events;
  int nevents, cap_events;
  int holes_seen;   /* three-edge holes open after the last hole search */
} lr_remodel_state;

/* The integrator's history (model/sim): the last velocities and the oscillation counts. */
typedef struct {
  double *v_prev;   /* 2nv velocities of the evaluation before the last (wet initial guess,
                       oscillation test) */
  double *v_prev2;  /* 2nv those of the one before (wet initial guess, oscillation test) */
  unsigned char *flips; /* nv: a count of recent steps in which the vertex's velocity change
                           turned back and grew (one up for such a step, one down for any other) */
  int n_flipping;   /* vertices with flips > 0 */
} lr_integrator_state;

typedef struct {
  lr_params p;
  unsigned long seed;
  lr_pattern pattern;
  lr_mesh *mesh;
  double *a0;       /* nc preferred areas */
  double *theta;    /* nc polarity angles */
  double *pol;      /* 2nc: (cos, sin) of theta, turned with it */
  double *f, *v, *w; /* 2nv forces, 2nv velocities, nv friction weights */
  int evaluated;    /* f, v, cvel are those of the current positions */
  lr_force_work fw; /* areas, perimeters, edge units of the last force evaluation; the
                       confinement's vertex list */
  double *cvel;     /* 2nc cell velocities (mean of their vertices'), which the polarity follows */
  double *cmove;    /* 2nc the cells' velocities over the last step: the mean of their vertices'
                       moves, as the cap and the fold guard let them through, over dt (what the
                       run files record: where the guard holds moves, cvel overstates them) */
  double one_over[LR_MESH_MAXV + 1]; /* 1 / n (the polarity's neighbour counts) */
  double *scratch;  /* 3nc */
  lr_wet_solver wet;
  lr_rank1 stiff;   /* the linearly implicit step's terms (p.semi_implicit), of the last evaluation */
  lr_contact contact;
  lr_outline outline;
  gsl_rng *rng;
  double t;         /* h; negative during the relaxation */
  long step;
  int active;       /* 0 during the passive relaxation */
  lr_sim_counts count; /* what the run did since t = 0 (read it with lr_sim_counts_of) */
  double stiffest_rate; /* 1/h, the stiffest mode's relaxation rate where the caller measured it
                           (lr_stiffness_rate, the run file's /numerics); NaN until then */
  lr_guard_state guard;
  lr_remodel_state remodel;
  lr_integrator_state integ;
} lr_sim;

/* Builds the initial tissue (seed points, Voronoi, A0 noise, random polarities) and relaxes it
   passively for t_relax_h. Same parameters and seed, same bits. */
lr_sim *lr_sim_alloc(const lr_params *p, unsigned long seed, lr_error *err);
void lr_sim_free(lr_sim *s);

/* The mechanics of the current parameters (s->p), cell areas and pattern: built at each force
   evaluation, so a parameter changed in s->p acts from the next step on. */
lr_mechanics lr_sim_mechanics(const lr_sim *s);

/* One time step. Fails with the step and cell in err on a blow-up (NaN, an inverted or
   zero-area cell) or a wet solve that does not converge. */
int lr_sim_step(lr_sim *s, lr_error *err);

/* Evaluates forces and velocities at the current positions without moving (fills f, v, cvel);
   the next lr_sim_step uses this evaluation, so the positions must not change in between. */
int lr_sim_velocities(lr_sim *s, lr_error *err);

/* Angular velocity (rad/h) of ring k about its centre: lr_pattern_ring_omega of the cells'
   centres and their velocity over the last step (NaN when out of memory). */
double lr_sim_ring_omega(const lr_sim *s, int k);

/* Each vertex's velocity from the last step's force balance (um/h) into v (2 nv); NaN for an
   unused slot, as its position. */
void lr_sim_vertex_velocities(const lr_sim *s, double *v);

/* The run's counts so far. */
const lr_sim_counts *lr_sim_counts_of(const lr_sim *s);

/* The topological changes logged since the log was last cleared (the run file's writer clears it
   after each frame); their number in *n. */
const lr_event *lr_sim_events(const lr_sim *s, int *n);

/* Removes the logged events (after they were written). */
void lr_sim_clear_events(lr_sim *s);

#endif
