/* Self-avoidance of the tissue edge: a vertex on the edge closer than delta to an edge-edge that
   does not end at it is pushed off with energy K/2 (delta - d)^2 (and the edge the other way),
   so that two parts of the tissue edge meeting across a thin exterior (the notches of the
   double ring) cannot pass through each other. A uniform grid finds the near pairs once, with a
   skin, and the list is reused until a vertex has moved half the skin or the tissue edge changed
   (a Verlet list). Pairs name vertices, not edge indices, so a change in the bulk (which
   renumbers the edges but keeps the tissue edge) leaves the list valid. */
#ifndef LR_CONTACT_H
#define LR_CONTACT_H

#include "mesh/mesh.h"

#include <math.h>

typedef struct {
  double delta, k;   /* range (um) and stiffness (xi/h) */
  double max_move;   /* largest vertex move per step (um): reach of the crossing candidates */
  double x0, y0, h, inv_h; /* grid origin and bin size */
  int nx, ny;
  int *head, *next, *item; /* bins: linked lists of edge-edge indices */
  int cap_items, cap_bins;
  int *pairs, npairs, cap_pairs; /* (vertex, a, b): a vertex and an edge-edge a -> b within
                                    delta + 2 max_move + skin of each other at x_ref */
  double skin;       /* um; 0 rebuilds the list at every call */
  double *x_ref;     /* 2 nv positions at the last build (of the edge vertices) */
  int *verts, nverts; /* the tissue-edge vertices at the last build */
  int cap_ref, built_nv, built_ne;
  int stale;         /* set by the caller when the tissue edge changed */
  long builds;       /* number of list builds */
} lr_contact;

/* Distance from p to the segment a-b; *s in [0, 1] is the closest point's position along it and
   (dx, dy) = p minus that point. */
static inline double lr_contact_point_segment(const double *p, const double *a, const double *b, double *s,
                                      double *dx, double *dy)
{
  double ex = b[0] - a[0], ey = b[1] - a[1], l2 = ex * ex + ey * ey;
  double t = l2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / l2 : 0;
  t = t < 0 ? 0 : t > 1 ? 1 : t;
  *s = t, *dx = p[0] - a[0] - t * ex, *dy = p[1] - a[1] - t * ey;
  return sqrt(*dx * *dx + *dy * *dy);
}

/* The push of E = K/2 (delta - d)^2 between vertex v, at d < delta from the segment a-b (s, dx,
   dy as lr_contact_point_segment gives them): v along (dx, dy)/d, the segment's ends back by
   their shares (1 - s, s) of the closest point. Adds it to f (2 nv) and returns the energy. */
static inline double lr_contact_push(double *f, int v, int a, int b, double s, double dx, double dy, double d,
                                     double k, double delta)
{
  double mag = k * (delta - d), fx = mag * dx / d, fy = mag * dy / d;
  f[2 * v] += fx, f[2 * v + 1] += fy;
  f[2 * a] -= (1 - s) * fx, f[2 * a + 1] -= (1 - s) * fy;
  f[2 * b] -= s * fx, f[2 * b + 1] -= s * fy;
  return 0.5 * k * (delta - d) * (delta - d);
}

void lr_contact_free(lr_contact *c);

/* Adds the contact forces to f (2 nv) and puts the contact energy in *energy (may be NULL);
   LR_ENOMEM when the pair list cannot grow. */
int lr_contact_forces(lr_contact *c, const lr_mesh *m, double *f, double *energy);

/* After a move from x_old: 1 when an edge vertex passed through a nearby edge-edge (among the
   candidate pairs of the last lr_contact_forces call), with the vertex and the edge's ends in
   hit[0..2]. The caller sets stale before calling it again after the tissue edge changed. */
int lr_contact_crossing(const lr_contact *c, const lr_mesh *m, const double *x_old, int *hit);

#endif
