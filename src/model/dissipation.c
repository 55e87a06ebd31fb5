/* Dry and wet dissipation: vertex velocities from forces. */
#include "model/dissipation.h"

#include "base/error.h"
#include "base/grow.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void lr_wet_solver_free(lr_wet_solver *s)
{
  free(s->r), free(s->z), free(s->p), free(s->q), free(s->pinv);
  memset(s, 0, sizeof *s);
}

/* q += eta sum_edges t (t . (x_a - x_b)) (e_a - e_b); returns eta sum_edges (t . (x_a - x_b))^2 */
static double add_edges(const lr_mesh *m, const double *t, double eta, const double *x, double *q)
{
  double sum = 0;
  for (int k = 0; k < m->ne; k++) {
    int a = m->e[k].a, b = m->e[k].b;
    double tx = t[2 * k], ty = t[2 * k + 1];
    double dx = tx * (x[2 * a] - x[2 * b]) + ty * (x[2 * a + 1] - x[2 * b + 1]), d = eta * dx;
    q[2 * a] += d * tx, q[2 * a + 1] += d * ty;
    q[2 * b] -= d * tx, q[2 * b + 1] -= d * ty;
    sum += d * dx;
  }
  return sum;
}

void lr_velocity_dry(const lr_mesh *m, const double *w, double xi, const double *f, double *v)
{
  for (int i = 0; i < m->nv; i++) {
    double g = 1 / (xi * w[i]);
    v[2 * i] = f[2 * i] * g;
    v[2 * i + 1] = f[2 * i + 1] * g;
  }
}

void lr_wet_apply(const lr_mesh *m, const double *t, const double *w, double xi, double eta,
                  const double *v, double *y)
{
  for (int i = 0; i < m->nv; i++) {
    y[2 * i] = xi * w[i] * v[2 * i];
    y[2 * i + 1] = xi * w[i] * v[2 * i + 1];
  }
  add_edges(m, t, eta, v, y);
}

void lr_viscous_force(const lr_mesh *m, double eta, const double *v, double *out)
{
  memset(out, 0, (size_t)m->nv * 2 * sizeof *out);
  for (int k = 0; k < m->ne; k++) {
    int a = m->e[k].a, b = m->e[k].b;
    double dx = m->x[2 * b] - m->x[2 * a], dy = m->x[2 * b + 1] - m->x[2 * a + 1], len = hypot(dx, dy);
    if (len == 0)
      continue;
    double tx = dx / len, ty = dy / len;
    double d = eta * (tx * (v[2 * b] - v[2 * a]) + ty * (v[2 * b + 1] - v[2 * a + 1]));
    out[2 * a] += d * tx, out[2 * a + 1] += d * ty;
    out[2 * b] -= d * tx, out[2 * b + 1] -= d * ty;
  }
}

static int reserve(lr_wet_solver *s, const lr_mesh *m)
{
  size_t n2 = (size_t)m->nv * 2;
  if (m->nv > s->cap_v) {
    if (lr_grow_double(&s->r, n2) || lr_grow_double(&s->z, n2) || lr_grow_double(&s->p, n2) ||
        lr_grow_double(&s->q, n2) || lr_grow_double(&s->pinv, 3 * (size_t)m->nv))
      return LR_ENOMEM;
    s->cap_v = m->nv;
    s->stale = 1; /* new blocks */
  }
  return LR_OK;
}

int lr_velocity_wet(lr_wet_solver *s, const lr_mesh *m, const double *t, const double *w, double xi,
                    double eta, const double *f, double tol, double *v)
{
  if (reserve(s, m))
    return LR_ENOMEM;
  int n2 = 2 * m->nv;
  double *r = s->r, *z = s->z, *p = s->p, *q = s->q, *pb = s->pinv, fnorm = 0;
  /* the preconditioner, the inverted symmetric 2x2 diagonal blocks xi w_i I + eta sum t t^T
     (stored as xx, xy, yy), is recomputed every LR_WET_REFRESH solves or when asked (any fixed
     SPD preconditioner gives the same tolerance; these blocks change slowly) */
  int fresh = s->stale || s->age >= LR_WET_REFRESH;
  if (fresh) {
    for (int i = 0; i < m->nv; i++) {
      double d = xi * w[i];
      pb[3 * i] = pb[3 * i + 2] = d, pb[3 * i + 1] = 0;
    }
    for (int k = 0; k < m->ne; k++) {
      int a = m->e[k].a, b = m->e[k].b;
      double tx = t[2 * k], ty = t[2 * k + 1];
      double txx = eta * tx * tx, txy = eta * tx * ty, tyy = eta * ty * ty;
      pb[3 * a] += txx, pb[3 * a + 1] += txy, pb[3 * a + 2] += tyy;
      pb[3 * b] += txx, pb[3 * b + 1] += txy, pb[3 * b + 2] += tyy;
    }
    for (int i = 0; i < m->nv; i++) {
      double *b = pb + 3 * i, inv = 1 / (b[0] * b[2] - b[1] * b[1]), b0 = b[0];
      b[0] = b[2] * inv, b[2] = b0 * inv, b[1] = -b[1] * inv;
    }
    s->stale = 0, s->age = 0;
  }
  s->age++;
  /* q = A v */
  for (int i = 0; i < m->nv; i++) {
    double d = xi * w[i];
    q[2 * i] = d * v[2 * i], q[2 * i + 1] = d * v[2 * i + 1];
    fnorm += f[2 * i] * f[2 * i] + f[2 * i + 1] * f[2 * i + 1];
  }
  add_edges(m, t, eta, v, q);
  fnorm = sqrt(fnorm);
  if (fnorm == 0) {
    memset(v, 0, (size_t)n2 * sizeof *v);
    s->iterations = 0;
    s->residual = 0;
    return LR_OK;
  }
  double rz = 0, rr = 0;
  for (int i = 0; i < m->nv; i++) {
    const double *b = pb + 3 * i;
    double rx = f[2 * i] - q[2 * i], ry = f[2 * i + 1] - q[2 * i + 1];
    double zx = b[0] * rx + b[1] * ry, zy = b[1] * rx + b[2] * ry;
    r[2 * i] = rx, r[2 * i + 1] = ry, z[2 * i] = zx, z[2 * i + 1] = zy;
    p[2 * i] = 0, p[2 * i + 1] = 0; /* the first direction is z + 0 p: p must be finite */
    rz += rx * zx + ry * zy, rr += rx * rx + ry * ry;
  }
  int it = 0, maxit = 10 * m->nv + 20;
  double goal = tol * fnorm, beta = 0;
  while (sqrt(rr) > goal && it < maxit) {
    /* p = z + beta p (beta = 0 at first), q = A p, with
       p . A p = sum_i xi w_i |p_i|^2 + eta sum_edges (t . (p_a - p_b))^2 */
    double pq = 0;
    for (int i = 0; i < m->nv; i++) {
      double d = xi * w[i], px = z[2 * i] + beta * p[2 * i], py = z[2 * i + 1] + beta * p[2 * i + 1];
      p[2 * i] = px, p[2 * i + 1] = py;
      q[2 * i] = d * px, q[2 * i + 1] = d * py;
      pq += d * (px * px + py * py);
    }
    pq += add_edges(m, t, eta, p, q);
    double alpha = rz / pq, rz_new = 0;
    rr = 0;
    for (int i = 0; i < m->nv; i++) {
      const double *b = pb + 3 * i;
      v[2 * i] += alpha * p[2 * i], v[2 * i + 1] += alpha * p[2 * i + 1];
      double rx = r[2 * i] - alpha * q[2 * i], ry = r[2 * i + 1] - alpha * q[2 * i + 1];
      double zx = b[0] * rx + b[1] * ry, zy = b[1] * rx + b[2] * ry;
      r[2 * i] = rx, r[2 * i + 1] = ry, z[2 * i] = zx, z[2 * i + 1] = zy;
      rz_new += rx * zx + ry * zy, rr += rx * rx + ry * ry;
    }
    beta = rz_new / rz;
    rz = rz_new;
    it++;
  }
  s->iterations = it;
  s->residual = sqrt(rr) / fnorm;
  return sqrt(rr) <= goal ? LR_OK : LR_ENUM;
}
