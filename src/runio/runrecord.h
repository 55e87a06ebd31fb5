/* A run kept in memory as it is made, in the form lr_run_read gives back, so that a sweep's
   kinematics need not read the run file it has just written. */
#ifndef LR_RUNRECORD_H
#define LR_RUNRECORD_H

#include "runio/runread.h"
#include "model/sim.h"

typedef struct {
  lr_run run;
  size_t cap_frames, cap_index, cap_events;
} lr_run_record;

/* Starts an empty record of s's run: geometry, sizes, rings, cells. */
int lr_run_record_init(lr_run_record *r, const lr_sim *s, lr_error *err);

/* Appends the current frame (its velocities evaluated unless they are, as lr_runfile_frame
   does) and the events logged since the last frame. Call it before lr_runfile_frame, which
   clears the events. */
int lr_run_record_frame(lr_run_record *r, lr_sim *s, lr_error *err);

void lr_run_record_free(lr_run_record *r);

#endif
