/* Forces of the vertex model: area and perimeter elasticity, edge tension, confinement, traction. */
#include "model/forces.h"

#include <math.h>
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

void lr_forces(const lr_mesh *m, const lr_mechanics *k, double *f, double *area, double *margin)
{
  memset(f, 0, (size_t)m->nv * 2 * sizeof *f);
  const double *x = m->x;
  for (int c = 0; c < m->nc; c++) {
    const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
    int n = m->cn[c];
    /* local copies, 1-based with both neighbours of the ends: vertex j has j - 1 and j + 1 */
    double X[LR_MESH_MAXV + 2], Y[LR_MESH_MAXV + 2], ux[LR_MESH_MAXV + 1], uy[LR_MESH_MAXV + 1];
    double len[LR_MESH_MAXV + 1];
    if (n < 3) { /* not a polygon: reported as a zero-area cell */
      if (area)
        area[c] = 0;
      if (margin)
        margin[2 * c] = -1, margin[2 * c + 1] = 0;
      continue;
    }
    for (int j = 0; j < n; j++)
      X[j + 1] = x[2 * l[j]], Y[j + 1] = x[2 * l[j] + 1];
    X[0] = X[n], Y[0] = Y[n], X[n + 1] = X[1], Y[n + 1] = Y[1];
    double a = 0, p = 0;
    for (int j = 1; j <= n; j++) { /* unit vector u_j of edge j -> j+1 */
      double dx = X[j + 1] - X[j], dy = Y[j + 1] - Y[j], lj = sqrt(dx * dx + dy * dy);
      a += X[j] * Y[j + 1] - X[j + 1] * Y[j];
      p += lj;
      double inv = lj > 0 ? 1 / lj : 0;
      len[j] = lj;
      ux[j] = dx * inv;
      uy[j] = dy * inv;
    }
    ux[0] = ux[n], uy[0] = uy[n], len[0] = len[n];
    a *= 0.5;
    if (area)
      area[c] = a;
    double ta = k->k_area * (a - k->a0[c]), tp = k->k_perimeter * (p - k->p0);
    double turn_min = INFINITY, len_max = 0;
    for (int j = 1; j <= n; j++) {
      /* dA/dr_j = 1/2 (y_{j+1} - y_{j-1}, x_{j-1} - x_{j+1}); dP/dr_j = u_{j-1} - u_j */
      double gax = 0.5 * (Y[j + 1] - Y[j - 1]), gay = 0.5 * (X[j - 1] - X[j + 1]);
      double gpx = ux[j - 1] - ux[j], gpy = uy[j - 1] - uy[j];
      f[2 * l[j - 1]] -= ta * gax + tp * gpx;
      f[2 * l[j - 1] + 1] -= ta * gay + tp * gpy;
      double turn = len[j - 1] * len[j] * (ux[j - 1] * uy[j] - uy[j - 1] * ux[j]);
      turn_min = turn < turn_min ? turn : turn_min;
      len_max = len[j] > len_max ? len[j] : len_max;
    }
    if (margin)
      margin[2 * c] = turn_min, margin[2 * c + 1] = len_max;
  }
  if (k->edge_tension != 0)
    for (int i = 0; i < m->ne; i++) {
      if (m->e[i].right != LR_OUT)
        continue;
      int a = m->e[i].a, b = m->e[i].b;
      double dx = x[2 * b] - x[2 * a], dy = x[2 * b + 1] - x[2 * a + 1], len = hypot(dx, dy);
      if (len == 0)
        continue;
      double fx = k->edge_tension * dx / len, fy = k->edge_tension * dy / len;
      f[2 * a] += fx, f[2 * a + 1] += fy;
      f[2 * b] -= fx, f[2 * b + 1] -= fy;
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
}

void lr_active_forces(const lr_mesh *m, const double *pol, double f_a, double *f)
{
  for (int c = 0; c < m->nc; c++) {
    const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
    double fx = f_a * pol[2 * c] / m->cn[c], fy = f_a * pol[2 * c + 1] / m->cn[c];
    for (int j = 0; j < m->cn[c]; j++) {
      f[2 * l[j]] += fx;
      f[2 * l[j] + 1] += fy;
    }
  }
}

void lr_friction_weights(const lr_mesh *m, double *w)
{
  memset(w, 0, (size_t)m->nv * sizeof *w);
  for (int c = 0; c < m->nc; c++)
    for (int j = 0; j < m->cn[c]; j++)
      w[m->cv[(size_t)c * LR_MESH_MAXV + j]] += 1.0 / m->cn[c];
  for (int v = 0; v < m->nv; v++)
    if (lr_mesh_vertex_free(m, v))
      w[v] = 1; /* an unused slot: no force, so it stays at rest in both solvers */
}
