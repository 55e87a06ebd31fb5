/* The initial tissue: the Voronoi cells of points, and several meshes as one. */
#ifndef LR_VORONOI_H
#define LR_VORONOI_H

#include "base/error.h"
#include "mesh/mesh.h"

/* Builds the mesh of the Voronoi cells of the points flagged `real` among n points (2 n
   coordinates), the others being ghosts that bound the tissue (qhull Delaunay triangulation; a
   Voronoi vertex is a Delaunay circumcentre). Vertices touching a single real cell are dropped
   from it, so that every remaining vertex touches three faces. ring[k] labels real point k. */
lr_mesh *lr_mesh_voronoi(const double *pts, const int *real, const int *ring, int n, lr_error *err);

/* One mesh of n separate meshes (concentric rings), their vertices and cells in turn, with
   rings_apart set. NULL when out of memory. */
lr_mesh *lr_mesh_merge(lr_mesh *const *parts, int n);

#endif
