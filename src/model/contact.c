/* Self-avoidance of the tissue edge through a uniform grid of edge-edges. */
#include "model/contact.h"

#include "base/error.h"
#include "base/grow.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void lr_contact_free(lr_contact *c)
{
  free(c->head), free(c->next), free(c->item), free(c->pairs), free(c->x_ref), free(c->verts);
  c->head = c->next = c->item = c->pairs = c->verts = NULL;
  c->x_ref = NULL;
  c->nverts = 0;
  c->cap_items = c->cap_bins = c->cap_pairs = c->npairs = c->cap_ref = 0;
}

static inline int bin_of(const lr_contact *c, double x, double y, int *ix, int *iy)
{
  *ix = (int)((x - c->x0) * c->inv_h); /* x >= x0 inside the box, so truncation floors */
  *iy = (int)((y - c->y0) * c->inv_h);
  *ix = *ix < 0 ? 0 : *ix >= c->nx ? c->nx - 1 : *ix;
  *iy = *iy < 0 ? 0 : *iy >= c->ny ? c->ny - 1 : *iy;
  return *iy * c->nx + *ix;
}

static int push_pair(lr_contact *c, int v, int a, int b)
{
  if (c->npairs == c->cap_pairs) {
    int cap = c->cap_pairs ? 2 * c->cap_pairs : 256;
    if (lr_grow_int(&c->pairs, (size_t)cap * 3))
      return LR_ENOMEM;
    c->cap_pairs = cap;
  }
  int *pair = c->pairs + 3 * c->npairs++;
  pair[0] = v, pair[1] = a, pair[2] = b;
  return LR_OK;
}

/* The pair list: every (edge vertex, edge-edge not ending at it) within cut of each other, found
   through a grid whose bins hold each edge wherever its box inflated by cut reaches. */
static int build(lr_contact *c, const lr_mesh *m, double cut)
{
  double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY, total_len = 0;
  int nb = 0;
  c->nverts = 0;
  for (int k = 0; k < m->ne; k++) {
    if (m->e[k].right != LR_OUT)
      continue;
    nb++;
    c->verts[c->nverts++] = m->e[k].a; /* each edge vertex starts one edge-edge */
    const double *a = m->x + 2 * m->e[k].a, *b = m->x + 2 * m->e[k].b;
    x0 = a[0] < x0 ? a[0] : x0, x1 = a[0] > x1 ? a[0] : x1;
    y0 = a[1] < y0 ? a[1] : y0, y1 = a[1] > y1 ? a[1] : y1;
    total_len += sqrt((b[0] - a[0]) * (b[0] - a[0]) + (b[1] - a[1]) * (b[1] - a[1]));
  }
  c->npairs = 0;
  if (nb == 0)
    return LR_OK;
  /* bins of at least the cut-off and the mean edge length */
  c->h = total_len / nb > 2 * cut ? total_len / nb : 2 * cut;
  c->x0 = x0 - c->h, c->y0 = y0 - c->h;
  c->inv_h = 1 / c->h;
  c->nx = (int)((x1 - x0) / c->h) + 3, c->ny = (int)((y1 - y0) / c->h) + 3;
  if ((long)c->nx * c->ny > 4L * 1024 * 1024) { /* a runaway tissue: coarser bins */
    double s = sqrt((double)c->nx * c->ny / (4.0 * 1024 * 1024));
    c->h *= s;
    c->inv_h = 1 / c->h;
    c->nx = (int)((x1 - x0) / c->h) + 3, c->ny = (int)((y1 - y0) / c->h) + 3;
  }
  int nbins = c->nx * c->ny;
  if (nbins > c->cap_bins) {
    if (lr_grow_int(&c->head, (size_t)nbins))
      return LR_ENOMEM;
    c->cap_bins = nbins;
  }
  for (int i = 0; i < nbins; i++)
    c->head[i] = -1;
  int used = 0;
  for (int k = 0; k < m->ne; k++) {
    if (m->e[k].right != LR_OUT)
      continue;
    const double *a = m->x + 2 * m->e[k].a, *b = m->x + 2 * m->e[k].b;
    int ax, ay, bx, by;
    bin_of(c, (a[0] < b[0] ? a[0] : b[0]) - cut, (a[1] < b[1] ? a[1] : b[1]) - cut, &ax, &ay);
    bin_of(c, (a[0] > b[0] ? a[0] : b[0]) + cut, (a[1] > b[1] ? a[1] : b[1]) + cut, &bx, &by);
    for (int iy = ay; iy <= by; iy++)
      for (int ix = ax; ix <= bx; ix++) {
        if (used == c->cap_items) {
          int cap = c->cap_items ? 2 * c->cap_items : 1024;
          if (lr_grow_int(&c->next, (size_t)cap) || lr_grow_int(&c->item, (size_t)cap))
            return LR_ENOMEM;
          c->cap_items = cap;
        }
        int bin = iy * c->nx + ix;
        c->item[used] = k;
        c->next[used] = c->head[bin];
        c->head[bin] = used++;
      }
  }
  for (int i = 0; i < c->nverts; i++) {
    int v = c->verts[i];
    const double *p = m->x + 2 * v;
    int ix, iy, bin = bin_of(c, p[0], p[1], &ix, &iy);
    for (int it = c->head[bin]; it >= 0; it = c->next[it]) {
      const lr_edge *e = &m->e[c->item[it]];
      double s, dx, dy;
      if (e->a != v && e->b != v && lr_contact_point_segment(p, m->x + 2 * e->a, m->x + 2 * e->b, &s, &dx, &dy) < cut &&
          push_pair(c, v, e->a, e->b))
        return LR_ENOMEM;
    }
  }
  return LR_OK;
}

/* 1 when the list must be rebuilt: no list yet, a topological change, or a vertex that moved
   more than half the skin since the build (then a pair may have come closer than the cut-off
   minus the skin without being listed). */
static int needs_build(const lr_contact *c, const lr_mesh *m)
{
  if (c->stale || c->skin <= 0 || c->built_nv != m->nv || c->built_ne != m->ne)
    return 1;
  double lim = 0.25 * c->skin * c->skin;
  for (int i = 0; i < c->nverts; i++) { /* only edge vertices are in pairs */
    int v = c->verts[i];
    double dx = m->x[2 * v] - c->x_ref[2 * v], dy = m->x[2 * v + 1] - c->x_ref[2 * v + 1];
    if (dx * dx + dy * dy > lim)
      return 1;
  }
  return 0;
}

int lr_contact_forces(lr_contact *c, const lr_mesh *m, double *f, double *energy_out)
{
  if (energy_out)
    *energy_out = 0;
  if (c->k <= 0 || c->delta <= 0)
    return LR_OK;
  if (needs_build(c, m)) {
    if (m->nv > c->cap_ref) {
      if (lr_grow_double(&c->x_ref, (size_t)m->nv * 2) || lr_grow_int(&c->verts, (size_t)m->nv))
        return LR_ENOMEM;
      c->cap_ref = m->nv;
    }
    if (build(c, m, c->delta + 2 * c->max_move + c->skin))
      return LR_ENOMEM;
    for (int i = 0; i < c->nverts; i++) {
      int v = c->verts[i];
      c->x_ref[2 * v] = m->x[2 * v], c->x_ref[2 * v + 1] = m->x[2 * v + 1];
    }
    c->built_nv = m->nv, c->built_ne = m->ne, c->stale = 0;
    c->builds++;
  }
  double energy = 0;
  for (int i = 0; i < c->npairs; i++) {
    int v = c->pairs[3 * i], a = c->pairs[3 * i + 1], b = c->pairs[3 * i + 2];
    double s, dx, dy, d = lr_contact_point_segment(m->x + 2 * v, m->x + 2 * a, m->x + 2 * b, &s, &dx, &dy);
    if (d >= c->delta || d == 0)
      continue;
    energy += lr_contact_push(f, v, a, b, s, dx, dy, d, c->k, c->delta);
  }
  if (energy_out)
    *energy_out = energy;
  return LR_OK;
}

int lr_contact_crossing(const lr_contact *c, const lr_mesh *m, const double *x_old, int *hit)
{
  for (int i = 0; i < c->npairs; i++) {
    const int *pair = c->pairs + 3 * i;
    int v = pair[0], ea = pair[1], eb = pair[2];
    const double *p = m->x + 2 * v, *p0 = x_old + 2 * v;
    const double *a = m->x + 2 * ea, *b = m->x + 2 * eb;
    const double *a0 = x_old + 2 * ea, *b0 = x_old + 2 * eb;
    double s0 = lr_mesh_orient(a0, b0, p0), s1 = lr_mesh_orient(a, b, p);
    if ((s0 > 0) == (s1 > 0))
      continue;
    /* the side changed: a crossing if the vertex lies within the edge's span */
    double ex = b[0] - a[0], ey = b[1] - a[1], l2 = ex * ex + ey * ey;
    double t = l2 > 0 ? ((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / l2 : -1;
    double ex0 = b0[0] - a0[0], ey0 = b0[1] - a0[1], l20 = ex0 * ex0 + ey0 * ey0;
    double t0 = l20 > 0 ? ((p0[0] - a0[0]) * ex0 + (p0[1] - a0[1]) * ey0) / l20 : -1;
    if ((t >= 0 && t <= 1) || (t0 >= 0 && t0 <= 1)) {
      hit[0] = v, hit[1] = ea, hit[2] = eb;
      return 1;
    }
  }
  return 0;
}
