/* Invariants and queries of a mesh: simple counter-clockwise cells, overlaps, point owners. */
#include "mesh/meshcheck.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* 1 when segments pq and rs cross at a point interior to both (or touch collinearly). */
static int segments_cross(const double *p, const double *q, const double *r, const double *s)
{
  double d1 = lr_mesh_orient(r, s, p), d2 = lr_mesh_orient(r, s, q);
  double d3 = lr_mesh_orient(p, q, r), d4 = lr_mesh_orient(p, q, s);
  return ((d1 > 0) != (d2 > 0)) && ((d3 > 0) != (d4 > 0)) && d1 != 0 && d2 != 0 && d3 != 0 &&
         d4 != 0;
}

/* 1 when cell c is star-shaped from its vertex mean k (hence simple): every edge turns
   counter-clockwise about k, and the ray from k along +x meets the boundary once (winding 1). */
static int star_shaped(const lr_mesh *m, int c)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c], crossings = 0;
  double kx, ky;
  lr_mesh_center(m, c, &kx, &ky);
  for (int j = 0; j < n; j++) {
    const double *p = m->x + 2 * l[j], *q = m->x + 2 * l[j + 1 < n ? j + 1 : 0];
    double px = p[0] - kx, py = p[1] - ky, qx = q[0] - kx, qy = q[1] - ky;
    if (!(px * qy - py * qx > 0))
      return 0;
    if (py < 0 && qy >= 0) /* a counter-clockwise edge crosses y = 0 upwards at x > 0 */
      crossings++;
  }
  return crossings == 1;
}

int lr_mesh_cell_valid(const lr_mesh *m, int c)
{
  return m->cn[c] >= 3 && lr_mesh_area(m, c) > 0 && lr_mesh_cell_simple(m, c);
}

int lr_mesh_cell_simple(const lr_mesh *m, int c) { return star_shaped(m, c) || !lr_mesh_cell_crosses(m, c); }

int lr_mesh_cell_crosses(const lr_mesh *m, int c)
{
  int n = m->cn[c];
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  for (int i = 0; i < n; i++)
    for (int j = i + 2; j < n; j++) {
      if (i == 0 && j == n - 1)
        continue; /* adjacent through the wrap-around */
      if (segments_cross(m->x + 2 * l[i], m->x + 2 * l[(i + 1) % n], m->x + 2 * l[j],
                         m->x + 2 * l[(j + 1) % n]))
        return 1;
    }
  return 0;
}

/* Bounding box of cell c: x0, x1, y0, y1. */
static void cell_box(const lr_mesh *m, int c, double *box)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  box[0] = box[2] = INFINITY, box[1] = box[3] = -INFINITY;
  for (int k = 0; k < m->cn[c]; k++) {
    const double *q = m->x + 2 * l[k];
    box[0] = fmin(box[0], q[0]), box[1] = fmax(box[1], q[0]);
    box[2] = fmin(box[2], q[1]), box[3] = fmax(box[3], q[1]);
  }
}

static int outside_box(const double *box, const double *p)
{
  return p[0] <= box[0] || p[0] >= box[1] || p[1] <= box[2] || p[1] >= box[3];
}

/* 1 when point p lies strictly inside cell c (crossing number). */
static int inside(const lr_mesh *m, int c, const double *p)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c], in = 0;
  for (int i = 0, j = n - 1; i < n; j = i++) {
    const double *a = m->x + 2 * l[i], *b = m->x + 2 * l[j];
    if ((a[1] > p[1]) != (b[1] > p[1]) && p[0] < (b[0] - a[0]) * (p[1] - a[1]) / (b[1] - a[1]) + a[0])
      in = !in;
  }
  return in;
}

int lr_mesh_point_owner(const lr_mesh *m, const double *p, int v)
{
  double box[4];
  for (int c = 0; c < m->nc; c++) {
    if (v >= 0 && lr_mesh_index(m, c, v) >= 0)
      continue;
    cell_box(m, c, box);
    if (!outside_box(box, p) && inside(m, c, p))
      return c;
  }
  return -1;
}

int lr_mesh_cell_covers(const lr_mesh *m, int c)
{
  double box[4];
  cell_box(m, c, box);
  for (int v = 0; v < m->nv; v++)
    if (!lr_mesh_vertex_free(m, v) && !outside_box(box, m->x + 2 * v) && lr_mesh_index(m, c, v) < 0 &&
        inside(m, c, m->x + 2 * v))
      return v;
  return -1;
}

typedef struct {
  double x;
  int v;
} by_x_item;

static int by_x(const void *a, const void *b)
{
  double p = ((const by_x_item *)a)->x, q = ((const by_x_item *)b)->x;
  return p < q ? -1 : p > q;
}

/* The ring of vertex v's first cell. */
int lr_mesh_vertex_ring(const lr_mesh *m, int v)
{
  for (int k = 0; k < 3; k++)
    if (m->vf[3 * v + k] >= 0)
      return m->ring[m->vf[3 * v + k]];
  return -1;
}

int lr_mesh_overlap(const lr_mesh *m, int *vertex, int *cell)
{
  /* vertices sorted by x: each cell tests only those within its box's x range */
  by_x_item *o = malloc((size_t)(m->nv + 1) * sizeof *o);
  *vertex = *cell = -1;
  if (!o)
    return LR_ENOMEM;
  int n = 0;
  for (int v = 0; v < m->nv; v++)
    if (!lr_mesh_vertex_free(m, v))
      o[n++] = (by_x_item){m->x[2 * v], v};
  qsort(o, (size_t)n, sizeof *o, by_x);
  int found = 0;
  double box[4];
  for (int c = 0; c < m->nc && !found; c++) {
    cell_box(m, c, box);
    int lo = 0, hi = n;
    while (lo < hi) { /* first vertex with x > box[0] */
      int mid = (lo + hi) / 2;
      if (o[mid].x <= box[0])
        lo = mid + 1;
      else
        hi = mid;
    }
    for (int k = lo; k < n && o[k].x < box[1]; k++) {
      const double *p = m->x + 2 * o[k].v;
      if (m->rings_apart && m->ring[c] != lr_mesh_vertex_ring(m, o[k].v))
        continue;
      if (!outside_box(box, p) && lr_mesh_index(m, c, o[k].v) < 0 && inside(m, c, p)) {
        *vertex = o[k].v, *cell = c;
        found = 1;
        break;
      }
    }
  }
  free(o);
  return LR_OK;
}

/* Every cell lists 3 to LR_MESH_MAXV distinct vertices in range, each of which lists it once, and
   is a simple counter-clockwise polygon. */
static int check_cells(const lr_mesh *m, lr_error *err)
{
  for (int c = 0; c < m->nc; c++) {
    if (m->cn[c] < 3 || m->cn[c] > LR_MESH_MAXV)
      return lr_error_set(err, LR_EINVAL, "cell %d has %d vertices", c, m->cn[c]);
    if (!lr_mesh_cell_valid(m, c))
      return lr_error_set(err, LR_EINVAL, "cell %d is not a simple counter-clockwise polygon (area %g)",
                          c, lr_mesh_area(m, c));
    for (int k = 0; k < m->cn[c]; k++) {
      int v = m->cv[(size_t)c * LR_MESH_MAXV + k], seen = 0;
      if (v < 0 || v >= m->nv)
        return lr_error_set(err, LR_EINVAL, "cell %d lists vertex %d out of range", c, v);
      for (int j = 0; j < 3; j++)
        seen += m->vf[3 * v + j] == c;
      if (seen != 1)
        return lr_error_set(err, LR_EINVAL, "vertex %d lists cell %d %d times", v, c, seen);
      for (int j = k + 1; j < m->cn[c]; j++)
        if (m->cv[(size_t)c * LR_MESH_MAXV + j] == v)
          return lr_error_set(err, LR_EINVAL, "cell %d lists vertex %d twice", c, v);
    }
  }
  return LR_OK;
}

/* Every vertex in use lists faces in range that list it, touches the exterior at most once and
   has three distinct neighbours. */
static int check_vertices(const lr_mesh *m, lr_error *err)
{
  for (int v = 0; v < m->nv; v++) {
    if (lr_mesh_vertex_free(m, v))
      continue;
    int out = 0, nbr[6], nn = 0;
    for (int j = 0; j < 3; j++) {
      int f = m->vf[3 * v + j];
      if (f == LR_OUT) {
        out++;
        continue;
      }
      if (f < 0 || f >= m->nc)
        return lr_error_set(err, LR_EINVAL, "vertex %d lists face %d out of range", v, f);
      int i = lr_mesh_index(m, f, v);
      if (i < 0)
        return lr_error_set(err, LR_EINVAL, "vertex %d lists cell %d, which does not list it", v, f);
      const int *l = m->cv + (size_t)f * LR_MESH_MAXV;
      int cand[2] = {l[(i + m->cn[f] - 1) % m->cn[f]], l[(i + 1) % m->cn[f]]};
      for (int q = 0; q < 2; q++) {
        int dup = 0;
        for (int s = 0; s < nn; s++)
          dup |= nbr[s] == cand[q];
        if (!dup)
          nbr[nn++] = cand[q];
      }
    }
    if (out > 1)
      return lr_error_set(err, LR_EINVAL, "vertex %d touches the exterior %d times", v, out);
    if (nn != 3)
      return lr_error_set(err, LR_EINVAL, "vertex %d has degree %d, not 3", v, nn);
  }
  return LR_OK;
}

/* The derived lists: each edge-side of a cell appears once, owned by the exterior's or the
   lower-numbered cell's side, and the neighbours are the cells across the edges. */
static int check_neighbours(const lr_mesh *m, lr_error *err)
{
  long sides = 0;
  for (int c = 0; c < m->nc; c++) {
    const int *l = m->cv + (size_t)c * LR_MESH_MAXV, *nb = m->nb + (size_t)c * LR_MESH_MAXV;
    int nn = 0;
    for (int k = 0; k < m->cn[c]; k++) {
      int a = l[k], b = l[(k + 1) % m->cn[c]], r = lr_mesh_edge_face(m, b, a);
      sides += r == LR_OUT || c < r;
      if (r == LR_OUT)
        continue;
      if (nn >= m->nn[c] || nb[nn] != r)
        return lr_error_set(err, LR_EINVAL, "cell %d: neighbour list does not match its edges", c);
      nn++;
    }
    if (nn != m->nn[c])
      return lr_error_set(err, LR_EINVAL, "cell %d: neighbour list does not match its edges", c);
    for (int k = 0; k < nn; k++)
      for (int j = k + 1; j < nn; j++)
        if (nb[k] == nb[j])
          return lr_error_set(err, LR_EINVAL, "cells %d and %d share more than one edge", c, nb[k]);
  }
  if (sides != m->ne)
    return lr_error_set(err, LR_EINVAL, "%d edges listed, the cells have %ld", m->ne, sides);
  return LR_OK;
}

/* Every vertex in use ends three listed edges, and every edge names the cells on its sides. */
static int check_edges(const lr_mesh *m, lr_error *err)
{
  int *degree = calloc((size_t)m->nv + 1, sizeof *degree);
  if (!degree)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  for (int k = 0; k < m->ne; k++)
    degree[m->e[k].a]++, degree[m->e[k].b]++;
  for (int v = 0; v < m->nv; v++)
    if (degree[v] != (lr_mesh_vertex_free(m, v) ? 0 : 3)) {
      int d = degree[v];
      free(degree);
      return lr_error_set(err, LR_EINVAL, "vertex %d ends %d listed edges, not 3", v, d);
    }
  free(degree);
  for (int k = 0; k < m->ne; k++) {
    const lr_edge *e = &m->e[k];
    if (e->left < 0 || e->left >= m->nc || lr_mesh_edge_face(m, e->a, e->b) != e->left ||
        lr_mesh_edge_face(m, e->b, e->a) != e->right || (e->right != LR_OUT && e->right < e->left))
      return lr_error_set(err, LR_EINVAL, "edge %d (%d -> %d) does not match the cells", k, e->a, e->b);
  }
  return LR_OK;
}

int lr_mesh_check(const lr_mesh *m, lr_error *err)
{
  int st;
  if ((st = check_cells(m, err)) || (st = check_vertices(m, err)) || (st = check_neighbours(m, err)) ||
      (st = check_edges(m, err)))
    return st;
  int ov, oc;
  if (lr_mesh_overlap(m, &ov, &oc))
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  if (ov >= 0)
    return lr_error_set(err, LR_EINVAL, "vertex %d lies inside cell %d, which does not hold it (cells overlap)",
                        ov, oc);
  return LR_OK;
}
