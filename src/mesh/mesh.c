/* Vertex mesh: Voronoi construction (qhull), derived edges and neighbours, invariants. */
#include "mesh/mesh.h"

#include <libqhull_r/qhull_ra.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

lr_mesh *lr_mesh_alloc(int nv, int nc)
{
  lr_mesh *m = calloc(1, sizeof *m);
  if (!m)
    return NULL;
  m->nv = nv;
  m->nc = nc;
  m->x = calloc((size_t)(2 * nv + 1), sizeof *m->x);
  m->cv = calloc((size_t)nc * LR_MESH_MAXV + 1, sizeof *m->cv);
  m->cn = calloc((size_t)nc + 1, sizeof *m->cn);
  m->vf = calloc((size_t)(3 * nv + 1), sizeof *m->vf);
  m->ring = calloc((size_t)nc + 1, sizeof *m->ring);
  m->nb = calloc((size_t)nc * LR_MESH_MAXV + 1, sizeof *m->nb);
  m->nn = calloc((size_t)nc + 1, sizeof *m->nn);
  if (!m->x || !m->cv || !m->cn || !m->vf || !m->ring || !m->nb || !m->nn) {
    lr_mesh_free(m);
    return NULL;
  }
  return m;
}

int lr_mesh_reserve(lr_mesh *m, int extra)
{
  int nv = m->nv + extra;
  double *x = realloc(m->x, (size_t)(2 * nv + 1) * sizeof *x);
  if (!x)
    return LR_ENOMEM;
  m->x = x;
  int *vf = realloc(m->vf, (size_t)(3 * nv + 1) * sizeof *vf);
  if (!vf)
    return LR_ENOMEM;
  m->vf = vf;
  for (int v = m->nv; v < nv; v++)
    lr_mesh_release_slot(m, v);
  m->nv = nv;
  return LR_OK;
}

int lr_mesh_take_slots(lr_mesh *m, int n, int *out)
{
  int k = 0;
  for (int v = 0; v < m->nv && k < n; v++)
    if (lr_mesh_vertex_free(m, v))
      out[k++] = v;
  if (k < n)
    return LR_ENOMEM;
  for (int j = 0; j < n; j++) /* taken: no longer free, faces set by the caller */
    m->vf[3 * out[j]] = m->vf[3 * out[j] + 1] = m->vf[3 * out[j] + 2] = LR_OUT;
  return LR_OK;
}

void lr_mesh_release_slot(lr_mesh *m, int v)
{
  m->x[2 * v] = m->x[2 * v + 1] = NAN;
  m->vf[3 * v] = m->vf[3 * v + 1] = m->vf[3 * v + 2] = LR_FREE;
}

void lr_mesh_free(lr_mesh *m)
{
  if (!m)
    return;
  free(m->x), free(m->cv), free(m->cn), free(m->vf), free(m->ring);
  free(m->e), free(m->nb), free(m->nn);
  free(m);
}

int lr_mesh_index(const lr_mesh *m, int c, int v)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  for (int k = 0; k < m->cn[c]; k++)
    if (l[k] == v)
      return k;
  return -1;
}

double lr_mesh_area(const lr_mesh *m, int c)
{
  /* shoelace: A = 1/2 sum (x_k y_{k+1} - x_{k+1} y_k) */
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c];
  double a = 0;
  for (int k = 0; k < n; k++) {
    const double *p = m->x + 2 * l[k], *q = m->x + 2 * l[(k + 1) % n];
    a += p[0] * q[1] - q[0] * p[1];
  }
  return 0.5 * a;
}

double lr_mesh_perimeter(const lr_mesh *m, int c)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c];
  double s = 0;
  for (int k = 0; k < n; k++) {
    const double *p = m->x + 2 * l[k], *q = m->x + 2 * l[(k + 1) % n];
    s += hypot(q[0] - p[0], q[1] - p[1]);
  }
  return s;
}

void lr_mesh_center(const lr_mesh *m, int c, double *cx, double *cy)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c];
  double sx = 0, sy = 0;
  for (int k = 0; k < n; k++)
    sx += m->x[2 * l[k]], sy += m->x[2 * l[k] + 1];
  *cx = sx / n;
  *cy = sy / n;
}

/* 1 when segments pq and rs cross at a point interior to both (or touch collinearly). */
static int segments_cross(const double *p, const double *q, const double *r, const double *s)
{
  double d1 = lr_orient(r, s, p), d2 = lr_orient(r, s, q);
  double d3 = lr_orient(p, q, r), d4 = lr_orient(p, q, s);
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

int lr_mesh_edge_face(const lr_mesh *m, int a, int b)
{
  for (int k = 0; k < 3; k++) {
    int f = m->vf[3 * a + k];
    if (f == LR_OUT)
      continue;
    int i = lr_mesh_index(m, f, a);
    if (i >= 0 && m->cv[(size_t)f * LR_MESH_MAXV + (i + 1) % m->cn[f]] == b)
      return f;
  }
  return LR_OUT;
}

/* The face on the right of edge a -> b of cell c, the one listing b -> a. It touches both ends,
   so it is among the faces common to a and b; only when two remain (a junction between two
   edge vertices: the exterior touches both) are the lists searched. */
static int right_face(const lr_mesh *m, int c, int a, int b)
{
  const int *fa = m->vf + 3 * a, *fb = m->vf + 3 * b;
  int common[3], n = 0;
  for (int i = 0; i < 3; i++)
    if (fa[i] != c && (fa[i] == fb[0] || fa[i] == fb[1] || fa[i] == fb[2]))
      common[n++] = fa[i];
  if (n == 1 && common[0] == LR_OUT)
    return LR_OUT;
  if (n == 1 && lr_mesh_index(m, common[0], a) >= 0)
    return common[0];
  return lr_mesh_edge_face(m, b, a);
}

static int reserve_edges(lr_mesh *m, int need)
{
  if (need > m->cap_e) {
    int cap = need > 2 * m->cap_e ? need : 2 * m->cap_e;
    lr_edge *e = realloc(m->e, (size_t)cap * sizeof *e);
    if (!e)
      return LR_ENOMEM;
    m->e = e;
    m->cap_e = cap;
  }
  return LR_OK;
}

/* Appends the edges cell c owns (the exterior or a higher-numbered cell on the right), only
   those whose right face is the exterior or a changed cell unless changed is NULL, and lists
   c's neighbours. */
static void cell_edges(lr_mesh *m, int c, const char *changed)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c], nn = 0;
  for (int k = 0; k < n; k++) {
    int a = l[k], b = l[k + 1 < n ? k + 1 : 0], r = right_face(m, c, a, b);
    if (r != LR_OUT)
      m->nb[(size_t)c * LR_MESH_MAXV + nn++] = r;
    if ((r == LR_OUT || c < r) && (!changed || r == LR_OUT || changed[r]))
      m->e[m->ne++] = (lr_edge){a, b, c, r};
  }
  m->nn[c] = nn;
}

int lr_mesh_update_topology(lr_mesh *m)
{
  int need = 0;
  for (int c = 0; c < m->nc; c++)
    need += m->cn[c];
  if (reserve_edges(m, need))
    return LR_ENOMEM;
  m->ne = 0;
  for (int c = 0; c < m->nc; c++)
    cell_edges(m, c, NULL);
  return LR_OK;
}

int lr_mesh_update_cells(lr_mesh *m, const char *changed)
{
  /* an edge with an unchanged cell on one side keeps its vertices (that cell's list did not
     change) and the cell on its other side (the only one listing the reverse) */
  int kept = 0, need = 0;
  while (kept < m->ne && !(changed[m->e[kept].left] && (m->e[kept].right == LR_OUT || changed[m->e[kept].right])))
    kept++; /* the edges before the first derived again stay where they are */
  for (int k = kept; k < m->ne; k++) {
    const lr_edge *e = &m->e[k];
    if (!(changed[e->left] && (e->right == LR_OUT || changed[e->right])))
      m->e[kept++] = *e;
  }
  m->ne = kept;
  for (int c = 0; c < m->nc; c++)
    need += changed[c] ? m->cn[c] : 0;
  if (reserve_edges(m, kept + need))
    return LR_ENOMEM;
  for (int c = 0; c < m->nc; c++)
    if (changed[c])
      cell_edges(m, c, changed);
  return LR_OK;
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

int lr_mesh_check(const lr_mesh *m, lr_error *err)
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
  /* the derived lists: each edge-side of a cell appears once, owned by the exterior's or the
     lower-numbered cell's side, and the neighbours are the cells across the edges */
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
  int ov, oc;
  if (lr_mesh_overlap(m, &ov, &oc))
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  if (ov >= 0)
    return lr_error_set(err, LR_EINVAL, "vertex %d lies inside cell %d, which does not hold it (cells overlap)",
                        ov, oc);
  return LR_OK;
}

/* --- Voronoi construction ------------------------------------------------------------------ */

static void circumcentre(const double *a, const double *b, const double *c, double *o)
{
  double bx = b[0] - a[0], by = b[1] - a[1], cx = c[0] - a[0], cy = c[1] - a[1];
  double d = 2 * (bx * cy - by * cx);
  double b2 = bx * bx + by * by, c2 = cx * cx + cy * cy;
  o[0] = a[0] + (cy * b2 - by * c2) / d;
  o[1] = a[1] + (bx * c2 - cx * b2) / d;
}

typedef struct {
  int tri;
  double angle;
} fan_item;

static int by_angle(const void *p, const void *q)
{
  double a = ((const fan_item *)p)->angle, b = ((const fan_item *)q)->angle;
  return a < b ? -1 : a > b;
}

lr_mesh *lr_mesh_merge(lr_mesh *const *parts, int n)
{
  int nv = 0, nc = 0;
  for (int k = 0; k < n; k++)
    nv += parts[k]->nv, nc += parts[k]->nc;
  lr_mesh *m = lr_mesh_alloc(nv, nc);
  if (!m)
    return NULL;
  int v0 = 0, c0 = 0;
  for (int k = 0; k < n; k++) {
    const lr_mesh *q = parts[k];
    memcpy(m->x + 2 * (size_t)v0, q->x, 2 * (size_t)q->nv * sizeof *q->x);
    for (int i = 0; i < 3 * q->nv; i++)
      m->vf[3 * (size_t)v0 + i] = q->vf[i] >= 0 ? q->vf[i] + c0 : q->vf[i]; /* LR_OUT, LR_FREE kept */
    for (int c = 0; c < q->nc; c++) {
      m->cn[c0 + c] = q->cn[c], m->ring[c0 + c] = q->ring[c];
      for (int j = 0; j < q->cn[c]; j++)
        m->cv[(size_t)(c0 + c) * LR_MESH_MAXV + j] = q->cv[(size_t)c * LR_MESH_MAXV + j] + v0;
    }
    v0 += q->nv, c0 += q->nc;
  }
  m->rings_apart = 1;
  if (lr_mesh_update_topology(m)) {
    lr_mesh_free(m);
    return NULL;
  }
  return m;
}

/* The Delaunay triangles of the n points (qhull, joggled), three point indices each, in a new
   *tri. qhull's messages go to a memory stream: the library prints nothing, and a failure quotes
   qhull's first line. */
static int delaunay(const double *pts, int n, int **tri, int *ntri, lr_error *err)
{
  qhT qh_qh, *qh = &qh_qh;
  coordT *coords = malloc((size_t)n * 2 * sizeof *coords);
  char *qmsg = NULL;
  size_t qlen = 0;
  FILE *qerr = coords ? open_memstream(&qmsg, &qlen) : NULL;
  *tri = NULL, *ntri = 0;
  if (!qerr) {
    free(coords);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  memcpy(coords, pts, (size_t)n * 2 * sizeof *coords);
  qh_zero(qh, qerr);
  char cmd[] = "qhull d Qbb QJ Pp";
  int st = LR_OK;
  if (qh_new_qhull(qh, 2, n, coords, False, cmd, NULL, qerr)) {
    fflush(qerr);
    size_t first = qmsg ? strcspn(qmsg, "\n") : 0;
    st = lr_error_set(err, LR_ENUM, "qhull could not triangulate the %d seed points%s%.*s", n, first ? ": " : "",
                      (int)(first < 200 ? first : 200), qmsg ? qmsg : "");
  } else {
    facetT *facet;
    vertexT *vertex, **vertexp;
    FORALLfacets
      if (!facet->upperdelaunay)
        (*ntri)++;
    if (!(*tri = malloc((size_t)*ntri * 3 * sizeof **tri)))
      st = lr_error_set(err, LR_ENOMEM, "out of memory");
    int t = 0;
    FORALLfacets {
      if (facet->upperdelaunay || !*tri)
        continue;
      int k = 0;
      FOREACHvertex_(facet->vertices) (*tri)[3 * t + k++] = qh_pointid(qh, vertex->point);
      t++;
    }
  }
  qh_freeqhull(qh, !qh_ALL);
  int curlong, totlong;
  qh_memfreeshort(qh, &curlong, &totlong);
  fclose(qerr);
  free(qmsg), free(coords);
  return st;
}

lr_mesh *lr_mesh_voronoi(const double *pts, const int *real, const int *ring, int n, lr_error *err)
{
  int *cell_of = malloc((size_t)n * sizeof *cell_of);
  int ntri = 0, *tri = NULL, *vid = NULL, nc = 0, t;
  double *cc = NULL;
  lr_mesh *m = NULL;
  fan_item *fan = NULL;
  int *fan_n = NULL, *fan_items = NULL;
  if (!cell_of) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  for (int i = 0; i < n; i++)
    cell_of[i] = real[i] ? nc++ : LR_OUT;
  if (delaunay(pts, n, &tri, &ntri, err))
    goto done;

  /* one vertex per triangle with >= 2 real corners; 1-real triangles are dropped (pruning) */
  vid = malloc((size_t)ntri * sizeof *vid);
  cc = malloc((size_t)ntri * 2 * sizeof *cc);
  fan_n = calloc((size_t)nc + 1, sizeof *fan_n);
  if (!vid || !cc || !fan_n) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  int nv = 0;
  for (t = 0; t < ntri; t++) {
    int nreal = 0;
    for (int k = 0; k < 3; k++)
      nreal += real[tri[3 * t + k]] != 0;
    vid[t] = nreal >= 2 ? nv++ : -1;
    if (nreal >= 2) {
      circumcentre(pts + 2 * tri[3 * t], pts + 2 * tri[3 * t + 1], pts + 2 * tri[3 * t + 2], cc + 2 * t);
      for (int k = 0; k < 3; k++)
        if (real[tri[3 * t + k]])
          fan_n[cell_of[tri[3 * t + k]]]++;
    }
  }
  m = lr_mesh_alloc(nv, nc);
  if (!m) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  fan = malloc((size_t)(ntri + 1) * sizeof *fan);
  fan_items = malloc((size_t)(3 * ntri + 1) * sizeof *fan_items);
  if (!fan || !fan_items) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    lr_mesh_free(m);
    m = NULL;
    goto done;
  }
  for (int i = 0; i < n; i++)
    if (real[i])
      m->ring[cell_of[i]] = ring ? ring[i] : 0;
  for (t = 0; t < ntri; t++) {
    if (vid[t] < 0)
      continue;
    m->x[2 * vid[t]] = cc[2 * t];
    m->x[2 * vid[t] + 1] = cc[2 * t + 1];
    for (int k = 0; k < 3; k++)
      m->vf[3 * vid[t] + k] = cell_of[tri[3 * t + k]];
  }
  /* each real point's vertices, ordered by angle about the point: counter-clockwise */
  int *start = calloc((size_t)nc + 1, sizeof *start);
  if (!start) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    lr_mesh_free(m);
    m = NULL;
    goto done;
  }
  for (int c = 0; c < nc; c++)
    start[c + 1] = start[c] + fan_n[c];
  memset(fan_n, 0, (size_t)nc * sizeof *fan_n);
  for (t = 0; t < ntri; t++)
    if (vid[t] >= 0)
      for (int k = 0; k < 3; k++)
        if (real[tri[3 * t + k]]) {
          int c = cell_of[tri[3 * t + k]];
          fan_items[start[c] + fan_n[c]++] = t;
        }
  int pi = 0;
  for (int i = 0; i < n; i++) {
    if (!real[i])
      continue;
    int c = cell_of[i], cnt = fan_n[c];
    if (cnt < 3 || cnt > LR_MESH_MAXV) {
      lr_error_set(err, LR_EINVAL, "seed point %d (%.3g, %.3g) makes a cell with %d vertices", i,
                   pts[2 * i], pts[2 * i + 1], cnt);
      free(start);
      lr_mesh_free(m);
      m = NULL;
      goto done;
    }
    for (int k = 0; k < cnt; k++) {
      int tt = fan_items[start[c] + k];
      fan[k] = (fan_item){tt, atan2(cc[2 * tt + 1] - pts[2 * i + 1], cc[2 * tt] - pts[2 * i])};
    }
    qsort(fan, (size_t)cnt, sizeof *fan, by_angle);
    for (int k = 0; k < cnt; k++)
      m->cv[(size_t)c * LR_MESH_MAXV + k] = vid[fan[k].tri];
    m->cn[c] = cnt;
    pi++;
  }
  free(start);
  /* number the vertices in the order the cells (seed order: lattice rows) first name them, so
     that neighbouring cells' vertices lie close in memory (qhull's facet order is scattered;
     a 1e4-cell disk spent its steps in cache misses) */
  int *renum = vid; /* reused: the triangle ids are no longer needed */
  double *xs = cc;
  for (int v = 0; v < nv; v++)
    renum[v] = -1;
  int next = 0;
  for (int c = 0; c < nc; c++)
    for (int k = 0; k < m->cn[c]; k++) {
      int *id = &m->cv[(size_t)c * LR_MESH_MAXV + k];
      if (renum[*id] < 0)
        renum[*id] = next++;
      *id = renum[*id];
    }
  int *vfs = fan_items; /* 3 ntri >= 3 nv ints */
  memcpy(xs, m->x, (size_t)nv * 2 * sizeof *xs);
  memcpy(vfs, m->vf, (size_t)nv * 3 * sizeof *vfs);
  for (int v = 0; v < nv; v++) {
    memcpy(m->x + 2 * renum[v], xs + 2 * v, 2 * sizeof *xs);
    memcpy(m->vf + 3 * renum[v], vfs + 3 * v, 3 * sizeof *vfs);
  }
  if (lr_mesh_update_topology(m)) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    lr_mesh_free(m);
    m = NULL;
  }
done:
  free(cell_of), free(tri), free(vid), free(cc), free(fan), free(fan_n), free(fan_items);
  return m;
}
