/* The fold guard of a time step. */
#ifndef LR_GUARD_H
#define LR_GUARD_H

#include "base/error.h"
#include "model/sim.h"

/* The fold guard: an edge vertex that passed through an edge-edge is held, with that edge, at
   its previous position, and so are the vertices of a cell that the move made non-simple once
   halving their move four times did not help. Holding only moves back towards the previous,
   valid positions, so the checks end with every cell simple and the tissue edge planar; short
   edges are then left to the T1 pass. Its state is s->guard: x_old holds the positions before
   the move and move2 each vertex's squared move (um^2); the held vertices are marked in held. A
   cell whose vertices moved less than what is left of its margin (which the guard keeps: each
   move takes the cell's largest vertex move from it) is not checked. Fails (LR_ENUM, with the
   step in err) only if the mesh could not be kept planar. */
int lr_guard_folds(lr_sim *s, lr_error *err);

/* 1 when cell c is a simple counter-clockwise polygon (convex: left turns only and an outline
   that turns once; or star-shaped from its vertex mean k, winding once; with positive area;
   else the full test), with *margin how far every vertex may move with the cell surely
   staying simple: the larger of d with 4 d L + 4 d^2 = the smallest turn a_j x a_{j+1} over
   consecutive edge vectors (convex; L the longest edge) and d with d^2 + 2 R d = the smallest
   (p - k) x (q - k) over its edges (star-shaped; R the farthest vertex from k); 0 for any
   other cell. */
int lr_guard_cell_margin(const lr_mesh *m, int c, double *margin);

#endif
