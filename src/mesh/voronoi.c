/* The initial tissue: Voronoi cells of points (qhull's Delaunay triangulation), and meshes merged. */
#include "mesh/voronoi.h"

#include <libqhull_r/qhull_ra.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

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
