/* Invariants and queries of a mesh: simple counter-clockwise cells, overlapping cells, the cell
   that owns a point, the ring of a vertex. */
#ifndef LR_MESHCHECK_H
#define LR_MESHCHECK_H

#include "base/error.h"
#include "mesh/mesh.h"

/* Checks the invariants: each cell a simple counter-clockwise polygon with >= 3 vertices, each
   vertex in exactly three faces (at most one of them the exterior), the face lists of vertices
   and the vertex lists of cells agreeing, vertices of degree 3, no two cells sharing two edges,
   the edge and neighbour lists those the vertex lists imply, no cells overlapping. Returns 0
   or LR_EINVAL with the first violation in err. */
int lr_mesh_check(const lr_mesh *m, lr_error *err);

/* The ring (component) of vertex v: that of its first cell (the one whose confinement applies
   to it); -1 for an unused slot. */
int lr_mesh_vertex_ring(const lr_mesh *m, int v);

/* Whether some vertex lies strictly inside a cell that does not list it (cells overlap: the
   mesh is no longer planar; with rings_apart, a cell of the vertex's own ring): the first
   such pair in *vertex, *cell, else -1 in both; LR_ENOMEM when out of memory. Vertices are
   sorted by x once, so each cell tests only those under its box. */
int lr_mesh_overlap(const lr_mesh *m, int *vertex, int *cell);

/* The first cell not listing vertex v (v < 0: any cell) that holds point p strictly inside,
   or -1. O(nc). */
int lr_mesh_point_owner(const lr_mesh *m, const double *p, int v);

/* The first vertex not of cell c lying strictly inside it, or -1. O(nv). */
int lr_mesh_cell_covers(const lr_mesh *m, int c);

/* 1 when cell c's polygon is simple (no two non-adjacent edges cross) and counter-clockwise. */
int lr_mesh_cell_valid(const lr_mesh *m, int c);

/* The same for a cell of at least three vertices already known to have positive area. */
int lr_mesh_cell_simple(const lr_mesh *m, int c);

/* 1 when two non-adjacent edges of cell c cross (the pairwise test of lr_mesh_cell_simple,
   without its star-shaped shortcut). */
int lr_mesh_cell_crosses(const lr_mesh *m, int c);

#endif
