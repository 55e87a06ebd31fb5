/* A snapshot of a simulated tissue (the paper's Fig. 3D-E): the cells of a run's last frame,
   coloured by their elongation (log sqrt(l1/l2) of the outline's second moment) and by the
   rearrangements they took part in over the last hours, as a gnuplot figure. */
#ifndef LR_SNAPSHOT_H
#define LR_SNAPSHOT_H

#include "base/error.h"

/* Writes OUT/NAME.dat and OUT/NAME.gp from run file run: two panels, elongation and the number of
   topological changes each cell took part in during the last window_h hours. */
int lr_snapshot_write(const char *run, const char *out, const char *name, double window_h, lr_error *err);

#endif
