/* The fold guard of a time step. */
#ifndef LR_GUARD_H
#define LR_GUARD_H

#include "base/error.h"
#include "model/sim.h"

/* The fold guard: an edge vertex that passed through an edge-edge is held, with that edge, at
   its previous position, and so are the vertices of a cell that the move made non-simple once
   halving their move four times did not help. Holding only moves back towards the previous,
   valid positions, so the checks end with every cell simple and the tissue edge planar; short
   edges are then left to the T1 pass. s->x_old holds the positions before the move and
   `moved` bounds every vertex's move (um); the held vertices are marked in s->held. Cells
   convex enough where lr_forces took the margins (s->margin) to stay convex after moves of
   s->margin_moved + moved are not checked; the guard adds `moved` to s->margin_moved. Fails
   (LR_ENUM, with the step in err) only if the mesh could not be kept planar. */
int lr_guard_folds(lr_sim *s, double moved, lr_error *err);

#endif
