/* A whole run: steps from t = 0 to t_end_h with a mesh check and a frame every t_out_h, the
   stiffest mode's rate at the end, and the warnings a finished run deserves. */
#ifndef LR_RUNLOOP_H
#define LR_RUNLOOP_H

#include "model/sim.h"

#include <signal.h>
#include <stddef.h>

/* Called with each frame (t = 0, every t_out_h and t_end_h); a non-zero status stops the run
   and is returned by lr_sim_run with err as the callback left it. */
typedef int (*lr_frame_fn)(lr_sim *s, void *user, lr_error *err);

typedef struct {
  lr_frame_fn on_frame;              /* may be NULL */
  void *user;
  const volatile sig_atomic_t *stop; /* non-zero: stop after the current step (may be NULL) */
} lr_run_hooks;

/* Runs s, freshly allocated, to t_end_h. Returns LR_OK when the run reached t_end_h (then
   s->stiffest_rate is measured) or was stopped (s->step < lr_sim_run_steps); otherwise the
   step's or the frame's error, or a broken mesh (LR_ENUM) with the step and time. */
int lr_sim_run(lr_sim *s, const lr_run_hooks *h, lr_error *err);

/* The number of steps of a whole run. */
long lr_sim_run_steps(const lr_params *p);

/* Whether a finished run ended past explicit Euler's limit or on a degenerate corner: writes
   the one-line warning into buf and returns 1, else returns 0. */
int lr_sim_run_warning(const lr_sim *s, char *buf, size_t len);

#endif
