/* Self-avoidance of the tissue edge: a vertex on the edge closer than delta to an edge-edge that
   does not end at it is pushed off with energy K/2 (delta - d)^2 (and the edge the other way),
   so that two parts of the tissue edge meeting across a thin exterior (the notches of the
   double ring) cannot pass through each other. A uniform grid finds the near pairs. */
#ifndef LR_CONTACT_H
#define LR_CONTACT_H

#include "mesh/mesh.h"

typedef struct {
  double delta, k;   /* range (um) and stiffness (xi/h) */
  double max_move;   /* largest vertex move per step (um): reach of the crossing candidates */
  double x0, y0, h, inv_h; /* grid origin and bin size */
  int nx, ny;
  int *head, *next, *item; /* bins: linked lists of edge-edge indices */
  int cap_items, cap_bins;
  int *pairs, npairs, cap_pairs; /* (vertex, edge) pairs near enough to cross in one step */
} lr_contact;

void lr_contact_free(lr_contact *c);

/* Adds the contact forces to f (2 nv); returns the contact energy, or NaN when out of memory. */
double lr_contact_forces(lr_contact *c, const lr_mesh *m, double *f);

/* After a move from x_old: 1 when an edge vertex passed through a nearby edge-edge (among the
   candidate pairs of the last lr_contact_forces call), with the vertex and the edge's index. */
int lr_contact_crossing(const lr_contact *c, const lr_mesh *m, const double *x_old, int *vertex,
                        int *edge);

#endif
