/* Self-avoidance of each cell's outline. */
#include "model/outline.h"
#include "model/contact.h"
#include "base/error.h"
#include "base/grow.h"

#include <math.h>
#include <stdlib.h>

void lr_outline_free(lr_outline *o)
{
  free(o->clear);
  o->clear = NULL, o->cap = 0;
}

/* Adds cell c's forces; returns its clearance (smallest vertex-to-edge distance less delta). */
static double cell_forces(const lr_outline *o, const lr_mesh *m, int c, double *f, double *energy)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c];
  double dmin = INFINITY;
  for (int j = 0; j < n; j++) {
    int a = l[j], b = l[j + 1 < n ? j + 1 : 0];
    const double *pa = m->x + 2 * a, *pb = m->x + 2 * b;
    for (int i = 0; i < n; i++) {
      int v = l[i];
      if (v == a || v == b)
        continue;
      double s, dx, dy, d = lr_contact_point_segment(m->x + 2 * v, pa, pb, &s, &dx, &dy);
      dmin = d < dmin ? d : dmin;
      if (d >= o->delta || d == 0)
        continue;
      *energy += lr_contact_push(f, v, a, b, s, dx, dy, d, o->k, o->delta);
    }
  }
  return dmin - o->delta;
}

int lr_outline_forces(lr_outline *o, const lr_mesh *m, double *f, double *energy_out)
{
  double energy = 0;
  if (o->k > 0 && o->delta > 0) {
    if (m->nc > o->cap) {
      if (lr_grow_double(&o->clear, (size_t)m->nc))
        return LR_ENOMEM;
      for (int i = o->cap; i < m->nc; i++)
        o->clear[i] = 0;
      o->cap = m->nc;
    }
    for (int c = 0; c < m->nc; c++)
      if (o->check_all || !(o->clear[c] > 0)) {
        o->clear[c] = cell_forces(o, m, c, f, &energy);
        o->checks++;
      }
  }
  if (energy_out)
    *energy_out = energy;
  return LR_OK;
}

void lr_outline_moved(lr_outline *o, const lr_mesh *m, const double *tick)
{
  int n = m->nc < o->cap ? m->nc : o->cap;
  for (int c = 0; c < n; c++)
    o->clear[c] -= 2 * tick[c];
}
