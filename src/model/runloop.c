/* The run loop shared by rheo-sim, the sweep runner and the benchmark. */
#include "model/runloop.h"

#include "mesh/meshcheck.h"
#include "model/stiffness.h"

#include <math.h>
#include <stdio.h>

long lr_sim_run_steps(const lr_params *p) { return lrint(p->t_end_h / p->dt_h); }

int lr_sim_run(lr_sim *s, const lr_run_hooks *h, lr_error *err)
{
  const lr_params *p = &s->p;
  long nsteps = lr_sim_run_steps(p), every = lrint(p->t_out_h / p->dt_h);
  if (every < 1)
    every = 1;
  int st = h->on_frame ? h->on_frame(s, h->user, err) : LR_OK;
  for (long k = 1; k <= nsteps && !st; k++) {
    if (h->stop && *h->stop)
      return LR_OK;
    if ((st = lr_sim_step(s, err)))
      break;
    if (k % every && k != nsteps)
      continue;
    if ((st = lr_mesh_check(s->mesh, err))) {
      char msg[LR_ERRLEN];
      snprintf(msg, sizeof msg, "%s", err->msg);
      const char *why = p->k_contact_per_h > 0 ? "" : " (k_contact_per_h = 0: nothing keeps parts "
                                                      "of the tissue edge apart)";
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): broken mesh: %s%s", k, s->t, msg, why);
    }
    if (h->on_frame)
      st = h->on_frame(s, h->user, err);
  }
  /* how close dt came to the step's stability limit, at the end (100 power iterations: within ~1%) */
  if (!st)
    st = lr_stiffness_rate(s, 100, &s->stiffest_rate, err);
  return st;
}

int lr_sim_run_warning(const lr_sim *s, char *buf, size_t len)
{
  double dt_rate = s->stiffest_rate * s->p.dt_h;
  if (dt_rate > 20) { /* no cell shape relaxes that fast: a collapsed corner */
    snprintf(buf, len,
             "the stiffest mode at the end relaxes %.0f times faster than the step "
             "(lambda = %.3g /h): a near-degenerate edge or corner, not the time step; "
             "with %ld held and %ld capped moves, trust the late frames less%s",
             dt_rate, s->stiffest_rate, lr_sim_counts_of(s)->held_moves, lr_sim_counts_of(s)->capped_moves,
             s->p.k_short_edge > 0
                 ? ""
                 : " (k_short_edge_per_h = 300 keeps edges whose T1 is refused from collapsing)");
    return 1;
  }
  if (dt_rate > LR_EULER_LIMIT) { /* the run leant on its halved steps */
    snprintf(buf, len, "dt_h = %g is past the step's stability limit for the stiffest mode at "
                       "the end (2 / lambda = %.2g h; %ld substeps kept the run bounded): use dt_h <= %.2g",
             s->p.dt_h, LR_EULER_LIMIT / s->stiffest_rate, lr_sim_counts_of(s)->substeps, 1.5 / s->stiffest_rate);
    return 1;
  }
  return 0;
}
