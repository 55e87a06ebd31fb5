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

/* The buffers of one construction. */
typedef struct {
  int ntri, *tri;   /* the Delaunay triangles, three point indices each */
  int *cell_of;     /* each point's cell, LR_OUT for a point that makes none */
  int *vid;         /* each triangle's vertex, -1 for a dropped triangle */
  double *cc;       /* the triangles' circumcentres */
  int *fan_n, *fan_start, *fan_items; /* each cell's triangles: fan_items[fan_start[c]...] */
  fan_item *fan;
} voronoi_work;

static void work_free(voronoi_work *w)
{
  free(w->tri), free(w->cell_of), free(w->vid), free(w->cc);
  free(w->fan_n), free(w->fan_start), free(w->fan_items), free(w->fan);
}

/* One vertex per triangle with >= 2 real corners, at its circumcentre; 1-real triangles are
   dropped (pruning). Counts each cell's triangles and the vertices (*nv); LR_ENOMEM when out of
   memory. */
static int keep_triangles(voronoi_work *w, const double *pts, const int *real, int nc, int *nv)
{
  w->vid = malloc((size_t)w->ntri * sizeof *w->vid);
  w->cc = malloc((size_t)w->ntri * 2 * sizeof *w->cc);
  w->fan_n = calloc((size_t)nc + 1, sizeof *w->fan_n);
  if (!w->vid || !w->cc || !w->fan_n)
    return LR_ENOMEM;
  *nv = 0;
  for (int t = 0; t < w->ntri; t++) {
    const int *tri = w->tri + 3 * t;
    int nreal = 0;
    for (int k = 0; k < 3; k++)
      nreal += real[tri[k]] != 0;
    w->vid[t] = nreal >= 2 ? (*nv)++ : -1;
    if (nreal >= 2) {
      circumcentre(pts + 2 * tri[0], pts + 2 * tri[1], pts + 2 * tri[2], w->cc + 2 * t);
      for (int k = 0; k < 3; k++)
        if (real[tri[k]])
          w->fan_n[w->cell_of[tri[k]]]++;
    }
  }
  return LR_OK;
}

/* The vertices' positions and faces, the cells' rings. */
static void place_vertices(lr_mesh *m, const voronoi_work *w, const int *real, const int *ring, int n)
{
  for (int i = 0; i < n; i++)
    if (real[i])
      m->ring[w->cell_of[i]] = ring ? ring[i] : 0;
  for (int t = 0; t < w->ntri; t++) {
    if (w->vid[t] < 0)
      continue;
    m->x[2 * w->vid[t]] = w->cc[2 * t];
    m->x[2 * w->vid[t] + 1] = w->cc[2 * t + 1];
    for (int k = 0; k < 3; k++)
      m->vf[3 * w->vid[t] + k] = w->cell_of[w->tri[3 * t + k]];
  }
}

/* Each real point's vertices, ordered by angle about the point: counter-clockwise. */
static int order_fans(lr_mesh *m, voronoi_work *w, const double *pts, const int *real, int n, lr_error *err)
{
  int nc = m->nc;
  w->fan = malloc((size_t)(w->ntri + 1) * sizeof *w->fan);
  w->fan_items = malloc((size_t)(3 * w->ntri + 1) * sizeof *w->fan_items);
  w->fan_start = calloc((size_t)nc + 1, sizeof *w->fan_start);
  if (!w->fan || !w->fan_items || !w->fan_start)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  int *start = w->fan_start, *fan_n = w->fan_n;
  for (int c = 0; c < nc; c++)
    start[c + 1] = start[c] + fan_n[c];
  memset(fan_n, 0, (size_t)nc * sizeof *fan_n);
  for (int t = 0; t < w->ntri; t++)
    if (w->vid[t] >= 0)
      for (int k = 0; k < 3; k++)
        if (real[w->tri[3 * t + k]]) {
          int c = w->cell_of[w->tri[3 * t + k]];
          w->fan_items[start[c] + fan_n[c]++] = t;
        }
  for (int i = 0; i < n; i++) {
    if (!real[i])
      continue;
    int c = w->cell_of[i], cnt = fan_n[c];
    if (cnt < 3 || cnt > LR_MESH_MAXV)
      return lr_error_set(err, LR_EINVAL, "seed point %d (%.3g, %.3g) makes a cell with %d vertices", i,
                          pts[2 * i], pts[2 * i + 1], cnt);
    for (int k = 0; k < cnt; k++) {
      int tt = w->fan_items[start[c] + k];
      w->fan[k] = (fan_item){tt, atan2(w->cc[2 * tt + 1] - pts[2 * i + 1], w->cc[2 * tt] - pts[2 * i])};
    }
    qsort(w->fan, (size_t)cnt, sizeof *w->fan, by_angle);
    for (int k = 0; k < cnt; k++)
      m->cv[(size_t)c * LR_MESH_MAXV + k] = w->vid[w->fan[k].tri];
    m->cn[c] = cnt;
  }
  return LR_OK;
}

/* Numbers the vertices in the order the cells (seed order: lattice rows) first name them, so
   that neighbouring cells' vertices lie close in memory (qhull's facet order is scattered). The
   triangle buffers, no longer needed, are the scratch space. */
static void renumber_vertices(lr_mesh *m, voronoi_work *w)
{
  int nv = m->nv, *renum = w->vid, *vfs = w->fan_items; /* ntri >= nv, 3 ntri >= 3 nv */
  double *xs = w->cc;
  for (int v = 0; v < nv; v++)
    renum[v] = -1;
  int next = 0;
  for (int c = 0; c < m->nc; c++)
    for (int k = 0; k < m->cn[c]; k++) {
      int *id = &m->cv[(size_t)c * LR_MESH_MAXV + k];
      if (renum[*id] < 0)
        renum[*id] = next++;
      *id = renum[*id];
    }
  memcpy(xs, m->x, (size_t)nv * 2 * sizeof *xs);
  memcpy(vfs, m->vf, (size_t)nv * 3 * sizeof *vfs);
  for (int v = 0; v < nv; v++) {
    memcpy(m->x + 2 * renum[v], xs + 2 * v, 2 * sizeof *xs);
    memcpy(m->vf + 3 * renum[v], vfs + 3 * v, 3 * sizeof *vfs);
  }
}

lr_mesh *lr_mesh_voronoi(const double *pts, const int *real, const int *ring, int n, lr_error *err)
{
  voronoi_work w = {0};
  lr_mesh *m = NULL;
  int nc = 0, nv;
  if (!(w.cell_of = malloc((size_t)n * sizeof *w.cell_of))) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  for (int i = 0; i < n; i++)
    w.cell_of[i] = real[i] ? nc++ : LR_OUT;
  if (delaunay(pts, n, &w.tri, &w.ntri, err))
    goto done;
  if (keep_triangles(&w, pts, real, nc, &nv) || !(m = lr_mesh_alloc(nv, nc))) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  place_vertices(m, &w, real, ring, n);
  if (order_fans(m, &w, pts, real, n, err))
    goto fail;
  renumber_vertices(m, &w);
  if (lr_mesh_update_topology(m)) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    goto fail;
  }
  goto done;
fail:
  lr_mesh_free(m);
  m = NULL;
done:
  work_free(&w);
  return m;
}
