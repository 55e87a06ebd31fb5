/* Constructed meshes and counts shared by the mesh and model tests. */
#ifndef LR_TEST_MESHES_H
#define LR_TEST_MESHES_H

#include "mesh/mesh.h"
#include "mesh/meshcheck.h"
#include "mesh/voronoi.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Hexagonally packed cell centres 10 um apart, columns -5..5 and rows -rows..rows (rows at most
   10); the cells keep(x, y, arg) selects are real, the rest ghosts, and with split the cells at
   x > 0 are ring 1 (the others ring 0). */
__attribute__((unused)) static lr_mesh *hex_lattice(int rows, int (*keep)(double x, double y, double arg), double arg,
                                                    int split)
{
  double pts[2 * 11 * 21];
  int real[11 * 21], ring[11 * 21], n = 0;
  for (int j = -rows; j <= rows; j++)
    for (int i = -5; i <= 5; i++) {
      double x = 10 * i + (j % 2 ? 5 : 0), y = 8.660254037844386 * j;
      pts[2 * n] = x, pts[2 * n + 1] = y;
      real[n] = keep(x, y, arg);
      ring[n] = split && x > 0;
      n++;
    }
  lr_error err;
  return lr_mesh_voronoi(pts, real, ring, n, &err);
}

__attribute__((unused)) static int in_patches(double x, double y, double arg)
{
  (void)arg;
  return fabs(y) < 20 && fabs(x) > 6 && fabs(x) < 40;
}

/* Two patches of hexagonally packed cells (10 um apart), side by side, with a column of ghosts
   between them: two tissues whose edges face each other across about one cell width of
   exterior. The right patch's cells are ring 1, the left's ring 0. */
__attribute__((unused)) static lr_mesh *two_patches(void)
{
  return hex_lattice(4, in_patches, 0, 1);
}

__attribute__((unused)) static int in_disk(double x, double y, double radius)
{
  return hypot(x, y) < radius;
}

/* Hexagonally packed cells 10 um apart, those within radius of the origin (one tissue, ring 0). */
__attribute__((unused)) static lr_mesh *hex_patch(double radius)
{
  return hex_lattice(5, in_disk, radius, 0);
}

/* The patch (0 left, 1 right) of vertex v: its first cell's ring. */
static int patch_of(const lr_mesh *m, int v)
{
  for (int k = 0; k < 3; k++)
    if (m->vf[3 * v + k] >= 0)
      return m->ring[m->vf[3 * v + k]];
  return 0;
}

/* The two patches with the right one moved left until gap um separate their extreme x. */
__attribute__((unused)) static lr_mesh *two_patches_apart(double gap)
{
  lr_mesh *m = two_patches();
  double left = -INFINITY, right = INFINITY;
  for (int v = 0; v < m->nv; v++)
    if (patch_of(m, v))
      right = fmin(right, m->x[2 * v]);
    else
      left = fmax(left, m->x[2 * v]);
  for (int v = 0; v < m->nv; v++)
    if (patch_of(m, v))
      m->x[2 * v] -= right - left - gap;
  return m;
}

/* The facing pair closest across the gap: an edge-edge k of the left patch, whose vertex
   e[k].a (end 0) or e[k].b (end 1) is nearest to the midpoint of an edge-edge j of the right
   patch. */
__attribute__((unused)) static void facing_edges(const lr_mesh *m, int end, int *k_out, int *j_out)
{
  double best = INFINITY;
  for (int k = 0; k < m->ne; k++)
    for (int j = 0; j < m->ne; j++) {
      if (m->e[k].right != LR_OUT || m->ring[m->e[k].left] != 0 || m->e[j].right != LR_OUT ||
          m->ring[m->e[j].left] != 1)
        continue;
      const double *xv = m->x + 2 * (end ? m->e[k].b : m->e[k].a), *xa = m->x + 2 * m->e[j].a,
                   *xb = m->x + 2 * m->e[j].b;
      double d = hypot(0.5 * (xa[0] + xb[0]) - xv[0], 0.5 * (xa[1] + xb[1]) - xv[1]);
      if (d < best)
        best = d, *k_out = k, *j_out = j;
    }
}

/* Vertex slots in use. */
__attribute__((unused)) static int live_vertices(const lr_mesh *m)
{
  int n = 0;
  for (int v = 0; v < m->nv; v++)
    n += !lr_mesh_vertex_free(m, v);
  return n;
}

/* A copy of the mesh's primary arrays (positions, vertex lists, faces), to restore it or to
   see whether anything changed. */
typedef struct {
  double *x;
  int *cv, *cn, *vf;
  size_t sx, scv, scn, svf;
} mesh_copy;

__attribute__((unused)) static void copy_take(mesh_copy *c, const lr_mesh *m)
{
  c->sx = (size_t)m->nv * 2 * sizeof *m->x, c->scv = (size_t)m->nc * LR_MESH_MAXV * sizeof *m->cv;
  c->scn = (size_t)m->nc * sizeof *m->cn, c->svf = (size_t)m->nv * 3 * sizeof *m->vf;
  if (!c->x)
    c->x = malloc(c->sx), c->cv = malloc(c->scv), c->cn = malloc(c->scn), c->vf = malloc(c->svf);
  memcpy(c->x, m->x, c->sx), memcpy(c->cv, m->cv, c->scv), memcpy(c->cn, m->cn, c->scn),
      memcpy(c->vf, m->vf, c->svf);
}

__attribute__((unused)) static int copy_differs(const mesh_copy *c, const lr_mesh *m)
{
  return memcmp(c->x, m->x, c->sx) || memcmp(c->cv, m->cv, c->scv) || memcmp(c->cn, m->cn, c->scn) ||
         memcmp(c->vf, m->vf, c->svf);
}

/* Puts the arrays back and derives the edges again. */
__attribute__((unused)) static void copy_restore(const mesh_copy *c, lr_mesh *m)
{
  memcpy(m->x, c->x, c->sx), memcpy(m->cv, c->cv, c->scv), memcpy(m->cn, c->cn, c->scn),
      memcpy(m->vf, c->vf, c->svf);
  lr_mesh_update_topology(m);
}

__attribute__((unused)) static void copy_free(mesh_copy *c)
{
  free(c->x), free(c->cv), free(c->cn), free(c->vf);
}

/* Sweeps of random vertex moves of up to amp in x and y, each kept only if the vertex's cells
   stay simple and no cells overlap: a deformed, still valid tissue. */
__attribute__((unused)) static void jitter(lr_mesh *m, gsl_rng *r, double amp, int sweeps)
{
  for (int sweep = 0; sweep < sweeps; sweep++)
    for (int v = 0; v < m->nv; v++) {
      if (lr_mesh_vertex_free(m, v))
        continue;
      double ox = m->x[2 * v], oy = m->x[2 * v + 1];
      m->x[2 * v] += gsl_ran_flat(r, -amp, amp), m->x[2 * v + 1] += gsl_ran_flat(r, -amp, amp);
      int ok = 1, ov, oc;
      for (int k = 0; k < 3; k++)
        ok &= m->vf[3 * v + k] < 0 || lr_mesh_cell_valid(m, m->vf[3 * v + k]);
      if (!ok || lr_mesh_overlap(m, &ov, &oc) || ov >= 0)
        m->x[2 * v] = ox, m->x[2 * v + 1] = oy;
    }
}

#endif
