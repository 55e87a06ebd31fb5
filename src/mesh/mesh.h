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



/* Adds `extra` unused vertex slots. LR_ENOMEM when out of memory. */
int lr_mesh_reserve(lr_mesh *m, int extra);

/* 1 when vertex slot v is unused. */
static inline int lr_mesh_vertex_free(const lr_mesh *m, int v) { return m->vf[3 * v] == LR_FREE; }

/* 1 when vertex v lies on the tissue edge (one of its faces is the exterior). */
static inline int lr_mesh_vertex_on_edge(const lr_mesh *m, int v)
{
  const int *f = m->vf + 3 * v;
  return (f[0] == LR_OUT) | (f[1] == LR_OUT) | (f[2] == LR_OUT);
}

/* (b - a) x (p - a), twice the signed area of the triangle a b p: > 0 when p lies left of
   a -> b. */
static inline double lr_mesh_orient(const double *a, const double *b, const double *p)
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









/* The cell whose counter-clockwise list has the edge a -> b, or LR_OUT. */
int lr_mesh_edge_face(const lr_mesh *m, int a, int b);

/* Position of vertex v in cell c's list, or -1. */
int lr_mesh_index(const lr_mesh *m, int c, int v);

#endif
