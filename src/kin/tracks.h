/* Tracked cells from experiments, as segmentation and tracking tools export them: a CELLS table
   (frame, cell, x, y: centroids in pixels) and a LINKS table (frame, cell_a, cell_b: neighbour
   pairs). Topological events are the links that appear or disappear between consecutive frames
   among cells present in both. */
#ifndef LR_TRACKS_H
#define LR_TRACKS_H

#include "base/error.h"
#include "kin/fields.h"

typedef struct {
  int nf;
  double *time;        /* h */
  lr_kin_frame *frame; /* centres in um */
  double *xy, *v;      /* storage: centres, velocities by finite differences of the tracks */
  int *nb_ptr, *nb;    /* storage */
  lr_kin_link *link;   /* link changes, each at its link's midpoint */
  double *link_time;
  long nlink;
} lr_tracks;

/* Reads the two tables (CSV or TSV); dt_min is the frame interval, um_per_px the pixel size.
   Errors name the file, line and column: frames out of order, a link to a cell absent from its
   frame, a cell listed twice in a frame. */
int lr_tracks_read(const char *cells, const char *links, double dt_min, double um_per_px,
                   lr_tracks *out, lr_error *err);
void lr_tracks_free(lr_tracks *t);

#endif
