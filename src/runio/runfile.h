/* Run files: the simulator's HDF5 output (schema in src/runio/runfile-schema.md). Frames are
   appended and the file flushed after the first frame and then at most every half second, so a
   run killed part-way leaves a readable file (holding the frames of its last flush) whose root
   attribute `complete` is 0. */
#ifndef LR_RUNFILE_H
#define LR_RUNFILE_H

#include "base/error.h"
#include "model/sim.h"

typedef struct lr_runfile lr_runfile;

/* Creates path (truncating it) and writes the parameters, seed, version, rings and cells. */
lr_runfile *lr_runfile_create(const char *path, const lr_sim *s, const char *version, lr_error *err);

/* Appends the current frame, with the velocities at its positions (evaluated unless they are,
   and then reused by the next step), and the events logged since the last call (then clears
   them). Fails with lr_sim_velocities' error when that evaluation fails. The frame is copied
   and written by a writer thread while the run goes on: a failed write is reported by the next
   call or by lr_runfile_close, naming the frame. */
int lr_runfile_frame(lr_runfile *f, lr_sim *s, lr_error *err);

/* Waits for the writer's last frame, writes the integration counts of s (when s is not NULL)
   to /numerics, with s->stiffest_rate when it was measured, marks the file complete (when complete != 0 and
   every frame was written) and closes it; f is freed either way. */
int lr_runfile_close(lr_runfile *f, const lr_sim *s, int complete, lr_error *err);

#endif
