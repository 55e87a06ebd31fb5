/* Kinematic analysis of tracked cells (experiments): cell strain, rearrangement rate, tau and
   the link changes, from centroid and neighbour tables (rheo-kin --cells --links). */
#ifndef LR_TRACKED_H
#define LR_TRACKED_H

#include "kin/analysis.h"

/* Analyses CELLS (frame,cell,x,y in pixels) and LINKS (frame,cell_a,cell_b): frames dt_min
   apart, um_px micrometres a pixel, M0 = m0_um^2 and the cell length m0_um. The window defaults
   to the whole series; default sample points, a 5 x 5 grid over the first frame's cells. There
   are no rings (mode and speeds NaN) and no outlines (elongation NaN). out is released with
   lr_analysis_free, after a failure too. */
int lr_analysis_tracked(const char *cells, const char *links, double dt_min, double um_px, double m0_um,
                        const lr_analysis_options *o, lr_analysis *out, lr_error *err);

#endif
