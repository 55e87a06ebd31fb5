/* A planar vertex mesh of cells over shared vertices. Every vertex touches exactly three faces,
   a face being a cell or the exterior (LR_OUT): tricellular junctions in the bulk, junctions of
   two cells on the tissue edge. Cells are counter-clockwise vertex lists. */
#ifndef LR_MESH_H
#define LR_MESH_H

#include "base/error.h"

#include <stddef.h>

#define LR_OUT (-1)     /* the exterior face */
#define LR_FREE (-2)    /* face list of an unused vertex slot (position NaN) */
#define LR_MESH_MAXV 24 /* most vertices a cell may have */

typedef struct {
  int a, b;       /* vertices, the edge runs a -> b counter-clockwise in cell `left` */
  int left, right; /* faces on either side; right may be LR_OUT */
} lr_edge;

typedef struct {
  int nv, nc;  /* nv: vertex slots; a slot with faces LR_FREE is unused (the tissue edge's zips
                  and splits change the number of vertices) */
  double *x;   /* 2 nv vertex positions (um) */
  int *cv;     /* nc x LR_MESH_MAXV vertex lists, counter-clockwise */
  int *cn;     /* nc vertex counts */
  int *vf;     /* 3 nv faces around each vertex (cells or LR_OUT) */
  int *ring;   /* nc ring (component) of each cell, fixed */
  /* derived by lr_mesh_update_topology (or lr_mesh_update_cells) */
  int ne;
  lr_edge *e;  /* an edge runs counter-clockwise in `left`: the exterior or the higher-numbered
                  cell is on its right */
  int *nb;     /* nc x LR_MESH_MAXV neighbour cells (those sharing an edge) */
  int *nn;     /* nc neighbour counts */
  int cap_e;
  int rings_apart; /* the rings are separate tissues (concentric): their cells may overlap */
} lr_mesh;

/* Allocates a mesh for nv vertices and nc cells, all lists empty. NULL when out of memory. */
lr_mesh *lr_mesh_alloc(int nv, int nc);
void lr_mesh_free(lr_mesh *m);

/* Builds the mesh of the Voronoi cells of the points flagged `real` among n points (2 n
   coordinates), the others being ghosts that bound the tissue (qhull Delaunay triangulation; a
   Voronoi vertex is a Delaunay circumcentre). Vertices touching a single real cell are dropped
   from it, so that every remaining vertex touches three faces. ring[k] labels real point k. */
lr_mesh *lr_mesh_voronoi(const double *pts, const int *real, const int *ring, int n, lr_error *err);

/* One mesh of n separate meshes (concentric rings), their vertices and cells in turn, with
   rings_apart set. NULL when out of memory. */
lr_mesh *lr_mesh_merge(lr_mesh *const *parts, int n);

/* Adds `extra` unused vertex slots. LR_ENOMEM when out of memory. */
int lr_mesh_reserve(lr_mesh *m, int extra);

/* 1 when vertex slot v is unused. */
static inline int lr_mesh_vertex_free(const lr_mesh *m, int v) { return m->vf[3 * v] == LR_FREE; }

/* (b - a) x (p - a), twice the signed area of the triangle a b p: > 0 when p lies left of
   a -> b. */
static inline double lr_orient(const double *a, const double *b, const double *p)
{
  return (b[0] - a[0]) * (p[1] - a[1]) - (b[1] - a[1]) * (p[0] - a[0]);
}

/* Takes n unused slots into out[]; LR_ENOMEM (nothing taken) when fewer are left. */
int lr_mesh_take_slots(lr_mesh *m, int n, int *out);

/* Marks slot v unused. */
void lr_mesh_release_slot(lr_mesh *m, int v);

/* Recomputes edges and neighbour lists after the vertex lists changed. */
int lr_mesh_update_topology(lr_mesh *m);

/* The same after only the cells flagged in changed (nc flags) changed their vertex lists: the
   edges with a changed cell or the exterior on both sides are derived again, the others kept
   (in their order, the new ones appended). A pass over the edges plus work in the changed
   cells, where lr_mesh_update_topology searches every cell. */
int lr_mesh_update_cells(lr_mesh *m, const char *changed);

/* Signed area (> 0 counter-clockwise), perimeter and vertex centre (mean of the vertices, the
   paper's r_J) of cell c. */
double lr_mesh_area(const lr_mesh *m, int c);
double lr_mesh_perimeter(const lr_mesh *m, int c);
void lr_mesh_center(const lr_mesh *m, int c, double *cx, double *cy);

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

/* The cell whose counter-clockwise list has the edge a -> b, or LR_OUT. */
int lr_mesh_edge_face(const lr_mesh *m, int a, int b);

/* Position of vertex v in cell c's list, or -1. */
int lr_mesh_index(const lr_mesh *m, int c, int v);

#endif
