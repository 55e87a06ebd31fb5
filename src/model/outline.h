/* Self-avoidance of each cell's outline: a vertex closer than delta to an edge of its own cell
   that does not end at it is pushed off with energy K/2 (delta - d)^2, and the edge the other
   way (the law of the tissue edge's contact, model/contact.h). Without it a squeezed cell can
   pinch (two parts of its outline meet) or fold a needle's tip onto its side; no move then
   keeps it simple and no new edge fits, so the fold guard holds it for good and the tissue
   around it jams. Near an edge shorter than delta whose T1 waits (a young edge), the same term
   keeps it from collapsing.
   Each cell keeps a clearance: at its last check, its smallest such distance less delta; each
   move then takes twice the cell's largest vertex move from it (a distance changes by at most
   the moves of its vertex and of one end of the edge). A cell is checked again once that runs
   out or its outline changed; until then it can have no pair within delta. */
#ifndef LR_OUTLINE_H
#define LR_OUTLINE_H

#include "mesh/mesh.h"

typedef struct {
  double delta, k; /* range (um) and stiffness (xi/h) */
  double *clear;   /* nc clearances (um); <= 0: check at the next call */
  int cap;
  int check_all;   /* 1: check every cell at every call (positions that lr_outline_moved does not see) */
  long checks;     /* cells checked */
} lr_outline;

void lr_outline_free(lr_outline *o);

/* Adds the forces to f (2 nv) and the energy of the checked cells to *energy (may be NULL; with
   check_all, the total); LR_ENOMEM when the clearances cannot grow. */
int lr_outline_forces(lr_outline *o, const lr_mesh *m, double *f, double *energy);

/* After a move in which cell c's vertices moved at most tick[c] (um). */
void lr_outline_moved(lr_outline *o, const lr_mesh *m, const double *tick);

/* Cell c's outline changed (a topological change): it is checked at the next call. */
static inline void lr_outline_changed(lr_outline *o, int c)
{
  if (c < o->cap)
    o->clear[c] = 0;
}

#endif
