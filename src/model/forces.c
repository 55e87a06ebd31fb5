/* Forces of the vertex model: area and perimeter elasticity, edge tension, confinement, traction. */
#include "model/forces.h"

#include "base/error.h"
#include "base/grow.h"
#include "base/vec2.h"
#include "mesh/meshcheck.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double lr_forces_energy(const lr_mesh *m, const lr_mechanics *k)
{
  double e = 0;
  for (int c = 0; c < m->nc; c++) {
    double da = lr_mesh_area(m, c) - k->a0[c], dp = lr_mesh_perimeter(m, c) - k->p0;
    e += 0.5 * k->k_area * da * da + 0.5 * k->k_perimeter * dp * dp;
  }
  for (int i = 0; i < m->ne; i++) {
    const double *a = m->x + 2 * m->e[i].a, *b = m->x + 2 * m->e[i].b;
    double l = hypot(b[0] - a[0], b[1] - a[1]), short_by = k->l_short - l;
    if (m->e[i].right == LR_OUT)
      e += k->edge_tension * l;
    if (short_by > 0)
      e += 0.5 * k->k_short * short_by * short_by;
  }
  for (int v = 0; v < m->nv; v++) {
    if (lr_mesh_vertex_free(m, v))
      continue;
    int ring = lr_mesh_vertex_ring(m, v);
    double gx, gy, d = lr_pattern_distance(k->pattern, ring, m->x[2 * v], m->x[2 * v + 1], &gx, &gy);
    if (d > 0)
      e += 0.5 * k->k_confine * d * d;
    else if (lr_mesh_vertex_on_edge(m, v) && !lr_pattern_shared(k->pattern, ring, m->x[2 * v], m->x[2 * v + 1]))
      e += 0.5 * k->k_spread * d * d;
  }
  return e;
}

void lr_force_work_free(lr_force_work *w)
{
  free(w->shape), free(w->coef), free(w->edge_u), free(w->edge_len), free(w->edge_pull), free(w->confined),
      free(w->confine_term);
  memset(w, 0, sizeof *w);
}

static int reserve(lr_force_work *w, const lr_mesh *m)
{
  if (m->nc > w->cap_c) { /* one more: the exterior, so that an edge's two sides need no test */
    if (lr_grow_double(&w->shape, 2 * ((size_t)m->nc + 1)) || lr_grow_double(&w->coef, 4 * ((size_t)m->nc + 1)))
      return LR_ENOMEM;
    w->cap_c = m->nc;
  }
  if (m->ne > w->cap_e) {
    if (lr_grow_double(&w->edge_u, 2 * (size_t)m->ne) || lr_grow_double(&w->edge_len, (size_t)m->ne) ||
        lr_grow_double(&w->edge_pull, (size_t)m->ne))
      return LR_ENOMEM;
    w->cap_e = m->ne;
  }
  if (m->nv > w->cap_v) {
    if (lr_grow_int(&w->confined, 2 * (size_t)m->nv) || lr_grow_double(&w->confine_term, 3 * (size_t)m->nv))
      return LR_ENOMEM;
    w->cap_v = m->nv, w->stale = 1;
  }
  return LR_OK;
}

/* The confinement's vertex list (see lr_force_work), in one pass: the edge vertices from the
   front of the array, the bulk ones from its back, then moved up behind the edge ones. */
static void list_confined(lr_force_work *w, const lr_mesh *m)
{
  int *c = w->confined, ne = 0, back = w->cap_v;
  for (int v = 0; v < m->nv; v++)
    if (!lr_mesh_vertex_free(m, v)) {
      int *slot = c + 2 * (lr_mesh_vertex_on_edge(m, v) ? ne++ : --back);
      slot[0] = v, slot[1] = lr_mesh_vertex_ring(m, v);
    }
  memmove(c + 2 * ne, c + 2 * back, 2 * (size_t)(w->cap_v - back) * sizeof *c);
  w->n_edge = ne, w->n_listed = ne + w->cap_v - back, w->listed = m, w->stale = 0;
}

int lr_forces_compute(const lr_mesh *m, const lr_mechanics *k, lr_force_work *w, double *f,
              const double *pol, double f_a)
{
  if (reserve(w, m))
    return LR_ENOMEM;
  memset(f, 0, (size_t)m->nv * 2 * sizeof *f);
  const double *x = m->x;
  const lr_edge *edges = m->e; /* local: the stores below could alias the mesh */
  double *shape = w->shape, *coef = w->coef, *u = w->edge_u, *len = w->edge_len, *pulls = w->edge_pull;
  int out = m->nc, ne = m->ne; /* the exterior's slot */
  memset(shape, 0, 2 * ((size_t)m->nc + 1) * sizeof *shape);
  for (int e = 0; e < ne; e++) {
    int a = edges[e].a, b = edges[e].b, left = edges[e].left, right = edges[e].right >= 0 ? edges[e].right : out;
    lr_v2 pa = lr_v2_get(x, a), pb = lr_v2_get(x, b), d = pb - pa, swapped = {pb[1], pb[0]};
    double l = sqrt(lr_v2_dot(d, d)), inv = l > 0 ? 1 / l : 0;
    lr_v2 cross = pa * swapped; /* x_a y_b, y_a x_b */
    double c = cross[0] - cross[1];
    lr_v2_set(u, e, d * inv), len[e] = l;
    lr_v2_set(shape, left, lr_v2_get(shape, left) + (lr_v2){c, l});
    lr_v2_set(shape, right, lr_v2_get(shape, right) + (lr_v2){-c, l});
  }
  double fa = pol ? f_a : 0, *shares = w->shares; /* no division per cell */
  if (!(w->shares_of == fa)) { /* a zeroed work holds those of F_a = 0 */
    for (int n = 0; n <= LR_MESH_MAXV; n++)
      shares[n] = n > 0 ? fa / n : 0;
    w->shares_of = fa;
  }
  for (int c = 0; c < m->nc; c++) {
    int n = m->cn[c];
    double *cc = coef + 4 * c, share = shares[n], *ap = shape + 2 * c;
    ap[0] = n >= 3 ? 0.5 * ap[0] : 0; /* not a polygon: reported as a zero-area cell */
    cc[0] = n >= 3 ? 0.5 * k->k_area * (ap[0] - k->a0[c]) : 0;
    cc[1] = n >= 3 ? k->k_perimeter * (ap[1] - k->p0) : 0;
    cc[2] = pol ? share * pol[2 * c] : 0, cc[3] = pol ? share * pol[2 * c + 1] : 0;
  }
  double *co = coef + 4 * out; /* no pressure, no traction; the line tension of the tissue edge */
  co[0] = 0, co[1] = k->edge_tension, co[2] = 0, co[3] = 0;
  for (int e = 0; e < ne; e++) {
    int a = edges[e].a, b = edges[e].b, left = edges[e].left, right = edges[e].right >= 0 ? edges[e].right : out;
    lr_v2 d = lr_v2_get(x, b) - lr_v2_get(x, a);
    const double *cl = coef + 4 * left, *cr = coef + 4 * right;
    /* area pressure difference across the edge (g times d turned by 90 degrees), and the pull
       along it (line tension on the tissue edge) */
    double g = cl[0] - cr[0], t = cl[1] + cr[1], short_by = k->l_short - len[e];
    t -= short_by > 0 ? k->k_short * short_by : 0; /* the short-edge term pushes along the edge */
    pulls[e] = t;
    lr_v2 pressure = g * (lr_v2){-d[1], d[0]}, pull = t * lr_v2_get(u, e);
    lr_v2_set(f, a, lr_v2_get(f, a) + (pressure + pull + lr_v2_get(cl, 1)));
    lr_v2_set(f, b, lr_v2_get(f, b) + (pressure - pull + lr_v2_get(cr, 1)));
  }
  if (w->stale || w->listed != m)
    list_confined(w, m);
  for (int i = 0; i < w->n_listed; i++) {
    int v = w->confined[2 * i], ring = w->confined[2 * i + 1], edge = k->k_spread > 0 && i < w->n_edge;
    double *term = w->confine_term + 3 * i;
    term[0] = 0;
    if (!edge && lr_pattern_inside(k->pattern, ring, x[2 * v], x[2 * v + 1]))
      continue;
    double gx, gy, d = lr_pattern_distance(k->pattern, ring, x[2 * v], x[2 * v + 1], &gx, &gy);
    /* no spreading into the overlap of the double ring's two tissues: the other one fills it */
    int spread = edge && !lr_pattern_shared(k->pattern, ring, x[2 * v], x[2 * v + 1]);
    double kc = d > 0 ? k->k_confine : spread ? k->k_spread : 0, kd = kc * d;
    term[0] = kc, term[1] = gx, term[2] = gy;
    f[2 * v] -= kd * gx;
    f[2 * v + 1] -= kd * gy;
  }
  return LR_OK;
}

static double vertex_weight(const lr_mesh *m, int v)
{
  if (lr_mesh_vertex_free(m, v))
    return 1; /* an unused slot: no force, so it stays at rest in both solvers */
  double w = 0;
  for (int k = 0; k < 3; k++) {
    int c = m->vf[3 * v + k];
    w += c >= 0 ? 1.0 / m->cn[c] : 0;
  }
  return w;
}

void lr_forces_friction_weights(const lr_mesh *m, double *w)
{
  for (int v = 0; v < m->nv; v++)
    w[v] = vertex_weight(m, v);
}

void lr_forces_friction_weights_update(const lr_mesh *m, const char *changed, double *w)
{
  for (int c = 0; c < m->nc; c++)
    if (changed[c])
      for (int j = 0; j < m->cn[c]; j++) {
        int v = m->cv[(size_t)c * LR_MESH_MAXV + j];
        w[v] = vertex_weight(m, v);
      }
}
