/* Constructed meshes and counts shared by the mesh and model tests. */
#ifndef LR_TEST_MESHES_H
#define LR_TEST_MESHES_H

#include "mesh/mesh.h"

#include <math.h>

/* Two patches of hexagonally packed cells (10 um apart), side by side, with a column of ghosts
   between them: two tissues whose edges face each other across about one cell width of
   exterior. The right patch's cells are ring 1, the left's ring 0. */
static lr_mesh *two_patches(void)
{
  double pts[2 * 200];
  int real[200], ring[200], n = 0;
  for (int j = -4; j <= 4; j++)
    for (int i = -5; i <= 5; i++) {
      double x = 10 * i + (j % 2 ? 5 : 0), y = 8.660254037844386 * j;
      pts[2 * n] = x, pts[2 * n + 1] = y;
      real[n] = fabs(y) < 20 && fabs(x) > 6 && fabs(x) < 40;
      ring[n] = x > 0;
      n++;
    }
  lr_error err;
  return lr_mesh_voronoi(pts, real, ring, n, &err);
}

/* Vertex slots in use. */
__attribute__((unused)) static int live_vertices(const lr_mesh *m)
{
  int n = 0;
  for (int v = 0; v < m->nv; v++)
    n += !lr_mesh_vertex_free(m, v);
  return n;
}

#endif
