/* Forces of the vertex model: area and perimeter elasticity, edge tension, confinement, traction. */
#include "model/forces.h"

#include "base/error.h"
#include "base/grow.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

double lr_energy(const lr_mesh *m, const lr_mechanics *k)
{
  double e = 0;
  for (int c = 0; c < m->nc; c++) {
    double da = lr_mesh_area(m, c) - k->a0[c], dp = lr_mesh_perimeter(m, c) - k->p0;
    e += 0.5 * k->k_area * da * da + 0.5 * k->k_perimeter * dp * dp;
  }
  for (int i = 0; i < m->ne; i++)
    if (m->e[i].right == LR_OUT) {
      const double *a = m->x + 2 * m->e[i].a, *b = m->x + 2 * m->e[i].b;
      e += k->edge_tension * hypot(b[0] - a[0], b[1] - a[1]);
    }
  for (int v = 0; v < m->nv; v++) {
    if (lr_mesh_vertex_free(m, v))
      continue;
    double gx, gy, d = lr_pattern_distance(k->pattern, lr_vertex_ring(m, v), m->x[2 * v], m->x[2 * v + 1], &gx, &gy);
    if (d > 0)
      e += 0.5 * k->k_confine * d * d;
    else if (lr_vertex_on_edge(m, v))
      e += 0.5 * k->k_spread * d * d;
  }
  return e;
}

void lr_force_work_free(lr_force_work *w)
{
  free(w->area), free(w->perim), free(w->coef), free(w->edge_u), free(w->edge_len);
  memset(w, 0, sizeof *w);
}

static int reserve(lr_force_work *w, const lr_mesh *m)
{
  if (m->nc > w->cap_c) { /* one more: the exterior, so that an edge's two sides need no test */
    if (lr_grow_double(&w->area, (size_t)m->nc + 1) || lr_grow_double(&w->perim, (size_t)m->nc + 1) ||
        lr_grow_double(&w->coef, 4 * ((size_t)m->nc + 1)))
      return LR_ENOMEM;
    w->cap_c = m->nc;
  }
  if (m->ne > w->cap_e) {
    if (lr_grow_double(&w->edge_u, 2 * (size_t)m->ne) || lr_grow_double(&w->edge_len, (size_t)m->ne))
      return LR_ENOMEM;
    w->cap_e = m->ne;
  }
  return LR_OK;
}

/* Edge by edge, so each edge's length and unit vector is computed once: an edge a -> b
   (counter-clockwise in `left`, clockwise in `right`) adds r_a x r_b / 2 to the area of left and
   takes it from right, and its length to both perimeters; dA_left/dr = (d_y, -d_x) / 2 at both
   ends (d = r_b - r_a; the sum over a vertex's two edges is the usual (r_{j+1} - r_{j-1})^perp / 2),
   dl/dr_a = -u, dl/dr_b = u. Each vertex of a cell starts exactly one of its counter-clockwise
   edges (a for left, b for right): it takes the cell's traction share there. */
int lr_forces(const lr_mesh *m, const lr_mechanics *k, lr_force_work *w, double *f,
              const double *pol, double f_a)
{
  if (reserve(w, m))
    return LR_ENOMEM;
  memset(f, 0, (size_t)m->nv * 2 * sizeof *f);
  const double *x = m->x;
  double *area = w->area, *perim = w->perim, *coef = w->coef, *u = w->edge_u, *len = w->edge_len;
  memset(area, 0, ((size_t)m->nc + 1) * sizeof *area);
  memset(perim, 0, ((size_t)m->nc + 1) * sizeof *perim);
  int out = m->nc; /* the exterior's slot */
  for (int e = 0; e < m->ne; e++) {
    int a = m->e[e].a, b = m->e[e].b, left = m->e[e].left, right = m->e[e].right >= 0 ? m->e[e].right : out;
    double xa = x[2 * a], ya = x[2 * a + 1], xb = x[2 * b], yb = x[2 * b + 1];
    double dx = xb - xa, dy = yb - ya, l = sqrt(dx * dx + dy * dy), inv = l > 0 ? 1 / l : 0;
    double cross = xa * yb - xb * ya;
    u[2 * e] = dx * inv, u[2 * e + 1] = dy * inv, len[e] = l;
    area[left] += cross, perim[left] += l;
    area[right] -= cross, perim[right] += l;
  }
  for (int c = 0; c < m->nc; c++) {
    int n = m->cn[c];
    double *cc = coef + 4 * c, share = pol && n > 0 ? f_a / n : 0;
    area[c] = n >= 3 ? 0.5 * area[c] : 0; /* not a polygon: reported as a zero-area cell */
    cc[0] = n >= 3 ? 0.5 * k->k_area * (area[c] - k->a0[c]) : 0;
    cc[1] = n >= 3 ? k->k_perimeter * (perim[c] - k->p0) : 0;
    cc[2] = pol ? share * pol[2 * c] : 0, cc[3] = pol ? share * pol[2 * c + 1] : 0;
  }
  double *co = coef + 4 * out; /* no pressure, no traction; the line tension of the tissue edge */
  co[0] = 0, co[1] = k->edge_tension, co[2] = 0, co[3] = 0;
  for (int e = 0; e < m->ne; e++) {
    int a = m->e[e].a, b = m->e[e].b, left = m->e[e].left, right = m->e[e].right >= 0 ? m->e[e].right : out;
    double dx = x[2 * b] - x[2 * a], dy = x[2 * b + 1] - x[2 * a + 1];
    const double *cl = coef + 4 * left, *cr = coef + 4 * right;
    /* area pressure difference across the edge, and the pull along it (line tension on the
       tissue edge) */
    double g = cl[0] - cr[0], t = cl[1] + cr[1];
    double gx = -g * dy, gy = g * dx, tx = t * u[2 * e], ty = t * u[2 * e + 1];
    f[2 * a] += gx + tx + cl[2], f[2 * a + 1] += gy + ty + cl[3];
    f[2 * b] += gx - tx + cr[2], f[2 * b + 1] += gy - ty + cr[3];
  }
  for (int v = 0; v < m->nv; v++) {
    if (lr_mesh_vertex_free(m, v))
      continue;
    int ring = lr_vertex_ring(m, v), edge = k->k_spread > 0 && lr_vertex_on_edge(m, v);
    if (!edge && lr_pattern_inside(k->pattern, ring, x[2 * v], x[2 * v + 1]))
      continue;
    double gx, gy, d = lr_pattern_distance(k->pattern, ring, x[2 * v], x[2 * v + 1], &gx, &gy);
    double kd = d > 0 ? k->k_confine * d : edge ? k->k_spread * d : 0;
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

void lr_friction_weights(const lr_mesh *m, double *w)
{
  for (int v = 0; v < m->nv; v++)
    w[v] = vertex_weight(m, v);
}

void lr_friction_weights_update(const lr_mesh *m, const char *changed, double *w)
{
  for (int c = 0; c < m->nc; c++)
    if (changed[c])
      for (int j = 0; j < m->cn[c]; j++) {
        int v = m->cv[(size_t)c * LR_MESH_MAXV + j];
        w[v] = vertex_weight(m, v);
      }
}
