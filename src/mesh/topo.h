/* Topological changes of the vertex mesh: T1 neighbour exchanges in the bulk and on the tissue
   edge. All are one operation on the planar graph whose faces are the cells and the exterior:
   the short edge between faces `left` and `right` is replaced by a perpendicular edge between
   the faces at its ends, `end_a` and `end_b`. With the exterior as an end face, two edge cells
   detach; with the exterior as a side, two edge cells press together and form a junction. */
#ifndef LR_TOPO_H
#define LR_TOPO_H

#include "mesh/mesh.h"

typedef enum {
  LR_T1_BULK = 0,   /* four cells: one pair loses its junction, the other gains one */
  LR_T1_DETACH = 1, /* two edge cells lose contact, the exterior reaches the cell behind */
  LR_T1_JOIN = 2,   /* an edge cell leaves the edge, the two beside it meet */
  LR_T1_ZIP = 3,    /* two parts of the tissue edge meet: a vertex joins an edge (two junctions) */
  LR_T1_SPLIT = 4   /* a junction joining two parts of the tissue edge is cut */
} lr_t1_kind;

typedef struct {
  lr_t1_kind kind;
  int lost_a, lost_b;     /* the pair losing contact (LR_OUT for the exterior) */
  int gained_a, gained_b; /* the pair gaining it */
  int va, vb;             /* the edge's vertices */
} lr_t1;

typedef enum {
  LR_T1_OK = 0,
  LR_T1_SPLITS_TISSUE, /* both end faces are the exterior: the tissue would break in two */
  LR_T1_TRIANGLE,      /* a side cell would be left with fewer than 3 vertices */
  LR_T1_FULL,          /* an end cell would exceed LR_MESH_MAXV vertices */
  LR_T1_ADJACENT,      /* the end cells already share an edge */
  LR_T1_INVALID        /* the new polygons would not be simple and counter-clockwise */
} lr_t1_refusal;

/* Flips edge (va, vb) (va -> vb counter-clockwise in its left cell), placing the new edge
   about its midpoint with length new_length, perpendicular to the old edge (or, when that
   would make a polygon non-simple, towards the left cell's centroid, then at 0.7 of the
   length). The mesh is left unchanged and
   a refusal returned when the change would break an invariant. Does not recompute the derived
   edge and neighbour lists (call lr_mesh_update_topology once after a batch). */
lr_t1_refusal lr_topo_t1(lr_mesh *m, int va, int vb, double new_length, lr_t1 *out);

/* Zip (Chaste's T3 swap, without removing a cell): edge vertex v (cells A, B and the exterior)
   has come within reach of the tissue-edge edge p -> q of cell C from the exterior side. v
   moves halfway onto the edge and two new vertices (slots taken from the mesh) are placed
   new_length from it along the edge (less where the edge is short, but not below a quarter:
   refused then), so that A and B each gain a junction with C. Logged as
   two gained pairs (A, C) and (B, C) in out[0], out[1]. The mesh is unchanged on a refusal. */
lr_t1_refusal lr_topo_zip(lr_mesh *m, int v, int p, int q, double new_length, lr_t1 out[2]);

/* Split, the inverse of a zip: the junction (va, vb) whose two ends both lie on the tissue edge
   is removed with its two vertices (slots released); its cells keep their other vertices and
   lose contact. */
lr_t1_refusal lr_topo_split(lr_mesh *m, int va, int vb, lr_t1 *out);

/* A hole (exterior enclosed by tissue) bounded by the three edges a -> b -> c -> a, each of a
   different cell, closes: its vertices merge into a at their centroid, b and c are released. No
   pair of cells changes contact. */
lr_t1_refusal lr_topo_close_hole(lr_mesh *m, int a, int b, int c);

/* A thin hole a -> b -> c -> a (three edges of three different cells, a the corner opposite
   the short edge b -> c) is sewn shut along its long sides: a is removed (the edge from it into
   the tissue now ends at the short edge), b and c merge into b at their midpoint, and c is
   released. No pair of cells changes contact. */
lr_t1_refusal lr_topo_sew_hole(lr_mesh *m, int a, int b, int c);

/* The faces on either side of and at the ends of edge va -> vb of cell left. */
void lr_topo_faces(const lr_mesh *m, int left, int va, int vb, int *right, int *end_a, int *end_b);

#endif
