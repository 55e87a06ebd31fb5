/* The fold guard: moves that would make a cell non-simple or pass the tissue edge through
   itself are halved, then undone. */
#include "model/guard.h"
#include "mesh/meshcheck.h"

#include <math.h>
#include <string.h>

int lr_guard_cell_margin(const lr_mesh *m, int c, double *margin)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c], crossings = 0, turnings = 0;
  *margin = 0;
  if (n < 3)
    return 0;
  double kx, ky;
  lr_mesh_center(m, c, &kx, &ky);
  const double *p = m->x + 2 * l[n - 1], *q = m->x + 2 * l[0];
  double ax = q[0] - p[0], ay = q[1] - p[1], turn_min = INFINITY, len2_max = 0, a = 0;
  double cross_min = INFINITY, r2_max = 0;
  for (int j = 0; j < n; j++) { /* a: the edge into vertex j, b: the edge out of it */
    const double *r = m->x + 2 * l[j + 1 < n ? j + 1 : 0];
    double bx = r[0] - q[0], by = r[1] - q[1], turn = ax * by - ay * bx, l2 = bx * bx + by * by;
    turn_min = turn < turn_min ? turn : turn_min;
    turnings += ay < 0 && by >= 0; /* left turns under pi: the edge direction passes angle 0 */
    len2_max = l2 > len2_max ? l2 : len2_max;
    a += q[0] * r[1] - r[0] * q[1];
    /* seen from k: the edge q -> r turns counter-clockwise, and crosses y = 0 upwards at x > 0 */
    double qx = q[0] - kx, qy = q[1] - ky, rx = r[0] - kx, ry = r[1] - ky, cross = qx * ry - qy * rx;
    cross_min = cross < cross_min ? cross : cross_min;
    r2_max = qx * qx + qy * qy > r2_max ? qx * qx + qy * qy : r2_max;
    crossings += qy < 0 && ry >= 0;
    ax = bx, ay = by, q = r;
  }
  if (!(a > 0))
    return 0;
  /* convex (left turns only, the outline turning once: a pentagram turns twice): a_j x a_{j+1}
     stays > 0 while every vertex moves less than d with 4 d L + 4 d^2 < turn; star-shaped from
     k (hence simple): (p - k) x (q - k), k held fixed, loses less than 2 R d + d^2 */
  int is_convex = turn_min > 0 && turnings == 1;
  double L = sqrt(len2_max), convex = is_convex ? 0.5 * (sqrt(L * L + turn_min) - L) : 0;
  double star = cross_min > 0 && crossings == 1 ? sqrt(r2_max + cross_min) - sqrt(r2_max) : 0;
  *margin = convex > star ? convex : star;
  if (is_convex || (cross_min > 0 && crossings == 1))
    return 1; /* convex, or star-shaped from k (lr_mesh_cell_simple's shortcut, taken here) */
  return !lr_mesh_cell_crosses(m, c); /* the full test */
}

/* Queues the cells of vertex v for the next pass of the fold guard. */
static void requeue(lr_sim *s, int v, int *next, int *nnext)
{
  for (int k = 0; k < 3; k++) {
    int c = s->mesh->vf[3 * v + k];
    if (c >= 0 && !s->guard.queued[c])
      s->guard.queued[c] = 1, next[(*nnext)++] = c;
  }
}

int lr_guard_folds(lr_sim *s, lr_error *err)
{
  lr_mesh *m = s->mesh;
  memset(s->guard.held, 0, (size_t)m->nv);
  memset(s->guard.queued, 0, (size_t)m->nc);
  /* the first pass checks the cells whose largest vertex move (the tick) reaches what is left
     of their margin; later passes the cells whose vertices the last pass moved. Every cell's
     margin then loses its tick, a checked cell's too (it was retaken at the positions of its
     check, and a later pass moves a vertex back by at most its move). Cell by cell, as the
     largest move of the whole mesh grows with its size. */
  int *list = s->guard.guard_list, *next = s->guard.guard_list + m->nc, nlist = 0, nnext = 0;
  double *tick = s->guard.cell_move;
  for (int c = 0; c < m->nc; c++) {
    const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
    double big = 0;
    for (int j = 0; j < m->cn[c]; j++)
      big = s->guard.move2[l[j]] > big ? s->guard.move2[l[j]] : big;
    tick[c] = sqrt(big);
    if (!(tick[c] < s->guard.margin[c]))
      list[nlist++] = c;
  }
  for (int pass = 0; nlist > 0 || pass == 0; pass++) { /* restores only move towards the valid old state */
    if (pass == 1000)
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): the mesh could not be kept planar",
                          s->step, s->t);
    int vs[3];
    while (lr_contact_crossing(&s->contact, m, s->guard.x_old, vs)) {
      /* an edge vertex went through an edge-edge: hold all three where they were */
      for (int j = 0; j < 3; j++) {
        m->x[2 * vs[j]] = s->guard.x_old[2 * vs[j]];
        m->x[2 * vs[j] + 1] = s->guard.x_old[2 * vs[j] + 1];
        s->guard.held[vs[j]] = 1;
        requeue(s, vs[j], next, &nnext);
      }
      if (s->active)
        s->count.held_moves += 3;
    }
    for (int i = 0; i < nlist; i++) {
      int c = list[i];
      if (lr_guard_cell_margin(m, c, &s->guard.margin[c]))
        continue;
      /* the first passes halve the move of the cell's vertices (a short step may be valid and
         lets a squeezed cell go on deforming); then they are held */
      double keep = pass < 4 ? 0.5 : 0;
      const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
      for (int j = 0; j < m->cn[c]; j++) {
        int v = l[j];
        double *x = m->x + 2 * v, *x0 = s->guard.x_old + 2 * v;
        if (x[0] != x0[0] || x[1] != x0[1]) {
          x[0] = x0[0] + keep * (x[0] - x0[0]);
          x[1] = x0[1] + keep * (x[1] - x0[1]);
          if (keep == 0)
            s->guard.held[v] = 1, s->count.held_moves += s->active;
          requeue(s, v, next, &nnext);
        }
      }
    }
    int *t = list;
    list = next, next = t, nlist = nnext, nnext = 0;
    for (int i = 0; i < nlist; i++)
      s->guard.queued[list[i]] = 0;
  }
  for (int c = 0; c < m->nc; c++)
    s->guard.margin[c] -= tick[c]; /* held and halved moves are shorter */
  return LR_OK;
}

