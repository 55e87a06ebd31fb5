/* Vertex mesh storage: cells over shared vertex slots, geometry of a cell, derived edges and
   neighbours. */
#include "mesh/mesh.h"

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
