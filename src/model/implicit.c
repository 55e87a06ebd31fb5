/* The stiffness terms of the linearly implicit step. */
#include "model/implicit.h"

#include "base/error.h"
#include "base/grow.h"
#include "model/contact.h"

#include <math.h>

/* Cell c's term: its area gradient, 1/2 R(x_{k+1} - x_{k-1}) at its vertex k (R(a, b) =
   (b, -a)), and its perimeter gradient, the unit vector of the edge into k less that of the
   edge out of it. */
static int cell_terms(lr_rank1 *h, const lr_mesh *m, int c, double ka, double kp)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c];
  if (n < 3 || (ka == 0 && kp == 0))
    return LR_OK;
  if (lr_rank1_open(h, ka, kp, n))
    return LR_ENOMEM;
  const double *last = m->x + 2 * l[n - 1], *x = m->x + 2 * l[0];
  double ux = x[0] - last[0], uy = x[1] - last[1], len = sqrt(ux * ux + uy * uy);
  ux = len > 0 ? ux / len : 0, uy = len > 0 ? uy / len : 0; /* the edge into vertex 0 */
  for (int k = 0; k < n; k++) {
    const double *prev = m->x + 2 * l[(k + n - 1) % n], *a = m->x + 2 * l[k], *b = m->x + 2 * l[(k + 1) % n];
    double wx = b[0] - a[0], wy = b[1] - a[1], lw = sqrt(wx * wx + wy * wy);
    wx = lw > 0 ? wx / lw : 0, wy = lw > 0 ? wy / lw : 0;
    lr_rank1_add(h, l[k], 0.5 * (b[1] - prev[1]), -0.5 * (b[0] - prev[0]), ux - wx, uy - wy);
    ux = wx, uy = wy;
  }
  lr_rank1_close(h);
  return LR_OK;
}

/* The term of a vertex v within delta of the segment a-b (the outline's and the tissue edge's
   contact law, model/contact.h): grad d is n at the vertex and -(1 - s) n, -s n at the edge's
   ends, n the unit vector from the edge to it. */
static int pair_term(lr_rank1 *h, const lr_mesh *m, int v, int a, int b, double delta, double kappa)
{
  double s, dx, dy, d = lr_contact_point_segment(m->x + 2 * v, m->x + 2 * a, m->x + 2 * b, &s, &dx, &dy);
  if (d >= delta || d == 0)
    return LR_OK;
  if (lr_rank1_open(h, kappa, 0, 3))
    return LR_ENOMEM;
  double nx = dx / d, ny = dy / d;
  lr_rank1_add(h, v, nx, ny, 0, 0);
  lr_rank1_add(h, a, -(1 - s) * nx, -(1 - s) * ny, 0, 0);
  lr_rank1_add(h, b, -s * nx, -s * ny, 0, 0);
  lr_rank1_close(h);
  return LR_OK;
}

/* Cell c's outline pairs within reach (as lr_outline_forces finds them). */
static int outline_terms(lr_rank1 *h, const lr_mesh *m, const lr_outline *o, int c, double kappa)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c];
  for (int j = 0; j < n; j++) {
    int a = l[j], b = l[j + 1 < n ? j + 1 : 0];
    for (int i = 0; i < n; i++)
      if (l[i] != a && l[i] != b && pair_term(h, m, l[i], a, b, o->delta, kappa))
        return LR_ENOMEM;
  }
  return LR_OK;
}

/* The terms across the edges: dt T / l where the pull T is positive, else 0. */
static int edge_terms(lr_rank1 *h, const lr_mesh *m, const lr_force_work *fw, double dt)
{
  if (m->ne > h->cap_edges) {
    if (lr_grow_double(&h->edge_k, (size_t)m->ne))
      return LR_ENOMEM;
    h->cap_edges = m->ne;
  }
  for (int e = 0; e < m->ne; e++) {
    double pull = fw->edge_pull[e], len = fw->edge_len[e];
    h->edge_k[e] = pull > 0 && len > 0 ? dt * pull / len : 0;
  }
  h->n_edges = m->ne;
  return LR_OK;
}

int lr_implicit_terms(lr_rank1 *h, const lr_mesh *m, const lr_force_work *fw, const lr_outline *o,
                      const lr_contact *contact, double k_area, double k_perimeter, double dt)
{
  lr_rank1_clear(h);
  if (fw && edge_terms(h, m, fw, dt))
    return LR_ENOMEM;
  for (int i = 0; fw && i < fw->n_listed; i++) { /* the confinement's k g g^T (forces.h) */
    const double *term = fw->confine_term + 3 * i;
    if (term[0] > 0 && lr_rank1_site(h, fw->confined[2 * i], dt * term[0], term[1], term[2]))
      return LR_ENOMEM;
  }
  int outline = o && o->k > 0 && o->delta > 0;
  for (int c = 0; c < m->nc; c++) {
    if (cell_terms(h, m, c, dt * k_area, dt * k_perimeter))
      return LR_ENOMEM;
    /* a cell with a pair within delta has a negative clearance */
    if (outline && c < o->cap && o->clear[c] < 0 && outline_terms(h, m, o, c, dt * o->k))
      return LR_ENOMEM;
  }
  for (int i = 0; contact && contact->k > 0 && i < contact->npairs; i++) {
    const int *pair = contact->pairs + 3 * i;
    if (pair_term(h, m, pair[0], pair[1], pair[2], contact->delta, dt * contact->k))
      return LR_ENOMEM;
  }
  return LR_OK;
}
