/* Dry and wet dissipation: vertex velocities from forces. */
#include "model/dissipation.h"

#include "base/error.h"
#include "base/grow.h"
#include "base/vec2.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void lr_wet_solver_free(lr_wet_solver *s)
{
  free(s->r), free(s->z), free(s->p), free(s->q), free(s->pinv), free(s->vedge), free(s->queue);
  free(s->cw), free(s->carea);
  memset(s, 0, sizeof *s);
}

void lr_rank1_free(lr_rank1 *h)
{
  free(h->start), free(h->vertex), free(h->kappa), free(h->g), free(h->edge_k), free(h->site), free(h->site_k);
  memset(h, 0, sizeof *h);
}

/* start[0] stays 0 from the first lr_rank1_open */
void lr_rank1_clear(lr_rank1 *h) { h->n = 0, h->n_edges = 0, h->n_sites = 0; }

int lr_rank1_open(lr_rank1 *h, double kappa1, double kappa2, int n)
{
  if (h->n + 2 > h->cap_terms) {
    int cap = 2 * (h->n + 2);
    if (lr_grow_int(&h->start, (size_t)cap + 1) || lr_grow_double(&h->kappa, 2 * (size_t)cap))
      return LR_ENOMEM;
    if (h->cap_terms == 0)
      h->start[0] = 0;
    h->cap_terms = cap;
  }
  int used = h->start[h->n];
  if (used + n > h->cap_entries) {
    int cap = 2 * (used + n);
    if (lr_grow_int(&h->vertex, (size_t)cap) || lr_grow_double(&h->g, 4 * (size_t)cap))
      return LR_ENOMEM;
    h->cap_entries = cap;
  }
  h->kappa[2 * h->n] = kappa1, h->kappa[2 * h->n + 1] = kappa2;
  h->start[h->n + 1] = used;
  return LR_OK;
}

/* z_i = M_i r_i with the symmetric block b = (xx, xy, yy): (xx rx + xy ry, xy rx + yy ry) */
static lr_v2 block_times(const double *b, lr_v2 r)
{
  lr_v2 c0, c1; /* the block's columns (xx, xy) and (xy, yy) */
  memcpy(&c0, b, sizeof c0);
  memcpy(&c1, b + 1, sizeof c1);
  return c0 * r[0] + c1 * r[1];
}

int lr_rank1_site(lr_rank1 *h, int v, double kappa, double gx, double gy)
{
  if (h->n_sites == h->cap_sites) {
    int cap = 2 * h->n_sites + 16;
    if (lr_grow_int(&h->site, (size_t)cap) || lr_grow_double(&h->site_k, 3 * (size_t)cap))
      return LR_ENOMEM;
    h->cap_sites = cap;
  }
  double *b = h->site_k + 3 * h->n_sites;
  b[0] = kappa * gx * gx, b[1] = kappa * gx * gy, b[2] = kappa * gy * gy;
  h->site[h->n_sites++] = v;
  return LR_OK;
}

double lr_rank1_apply(const lr_rank1 *h, const double *x, double *q)
{
  const int *start = h->start, *vertex = h->vertex; /* locals: q's stores could alias h */
  const double *g = h->g, *kappa = h->kappa;
  double sum = 0;
  for (int k = 0, n = h->n; k < n; k++) {
    int e0 = start[k], e1 = start[k + 1];
    lr_v2 d = {0, 0}; /* (g1 . x, g2 . x) */
    for (int e = e0; e < e1; e++) {
      lr_v2 xv = lr_v2_get(x, vertex[e]), g1 = lr_v2_get(g, 2 * e), g2 = lr_v2_get(g, 2 * e + 1);
      lr_v2 prod1 = g1 * xv, prod2 = g2 * xv;
      d += (lr_v2){prod1[0] + prod1[1], prod2[0] + prod2[1]};
    }
    lr_v2 kd = lr_v2_get(kappa, k) * d;
    for (int e = e0; e < e1; e++) {
      int v = vertex[e];
      lr_v2_set(q, v, lr_v2_get(q, v) + kd[0] * lr_v2_get(g, 2 * e) + kd[1] * lr_v2_get(g, 2 * e + 1));
    }
    sum += kd[0] * d[0] + kd[1] * d[1];
  }
  const int *site = h->site;
  const double *sk = h->site_k;
  for (int k = 0, n = h->n_sites; k < n; k++) {
    int v = site[k];
    lr_v2 xv = lr_v2_get(x, v), bx = block_times(sk + 3 * k, xv);
    lr_v2_set(q, v, lr_v2_get(q, v) + bx);
    sum += lr_v2_dot(xv, bx);
  }
  return sum;
}

/* q += sign sum_edges B_k (x_a - x_b) (e_a - e_b), B_k = eta t t^T + c_k n n^T = c_k I + (eta - c_k)
   t t^T, c_k the term across edge k (kn[k], or 0 when kn is NULL); returns that sum dotted with
   x, sign sum_edges (x_a - x_b) . B_k (x_a - x_b) */
static double add_edges(const lr_mesh *m, const double *t, double eta, const double *kn, double sign,
                        const double *x, double *q)
{
  const lr_edge *e = m->e; /* local: q's stores could alias the mesh */
  double sum = 0;
  for (int k = 0, ne = m->ne; k < ne; k++) {
    int a = e[k].a, b = e[k].b;
    double c = kn ? sign * kn[k] : 0;
    lr_v2 tk = lr_v2_get(t, k), d = lr_v2_get(x, a) - lr_v2_get(x, b);
    double dx = lr_v2_dot(tk, d), along = (sign * eta - c) * dx;
    lr_v2 g = c * d + along * tk;
    lr_v2_set(q, a, lr_v2_get(q, a) + g);
    lr_v2_set(q, b, lr_v2_get(q, b) - g);
    sum += c * lr_v2_dot(d, d) + along * dx;
  }
  return sum;
}

/* Each cell's gradient weights c_k = 1/2 R(x_{k+1} - x_{k-1}) (2 LR_MESH_MAXV per cell) and its
   area. */
static void cell_weights(const lr_mesh *m, double *cw, double *area)
{
  for (int c = 0; c < m->nc; c++) {
    const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
    double *w = cw + (size_t)c * 2 * LR_MESH_MAXV, a = 0;
    for (int k = 0, n = m->cn[c]; k < n; k++) {
      const double *prev = m->x + 2 * l[(k + n - 1) % n], *x = m->x + 2 * l[k], *next = m->x + 2 * l[(k + 1) % n];
      w[2 * k] = 0.5 * (next[1] - prev[1]), w[2 * k + 1] = -0.5 * (next[0] - prev[0]);
      a += x[0] * next[1] - next[0] * x[1];
    }
    area[c] = 0.5 * a;
  }
}

/* q += eta_c sum_cells S_c c_k at each vertex k of cell c, S_c = sym((1/A_c) sum_k x_k (x) c_k);
   returns x . L_cells x = sum_cells eta_c A_c |S_c|^2. */
static double add_cells(const lr_mesh *m, const double *cw, const double *area, double eta_c, const double *x,
                        double *q)
{
  double sum = 0;
  for (int c = 0; c < m->nc; c++) {
    const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
    const double *w = cw + (size_t)c * 2 * LR_MESH_MAXV;
    int n = m->cn[c];
    double gxx = 0, gxy = 0, gyx = 0, gyy = 0;
    for (int k = 0; k < n; k++) {
      const double *xk = x + 2 * l[k];
      gxx += xk[0] * w[2 * k], gxy += xk[0] * w[2 * k + 1], gyx += xk[1] * w[2 * k], gyy += xk[1] * w[2 * k + 1];
    }
    double sxx = gxx / area[c], syy = gyy / area[c], sxy = 0.5 * (gxy + gyx) / area[c];
    for (int k = 0; k < n; k++) {
      double *qk = q + 2 * l[k];
      qk[0] += eta_c * (sxx * w[2 * k] + sxy * w[2 * k + 1]);
      qk[1] += eta_c * (sxy * w[2 * k] + syy * w[2 * k + 1]);
    }
    sum += eta_c * area[c] * (sxx * sxx + syy * syy + 2 * sxy * sxy);
  }
  return sum;
}

int lr_dissipation_cell_force(const lr_mesh *m, double eta_c, const double *v, double *out, double *rate)
{
  double *cw = malloc(((size_t)m->nc * 2 * LR_MESH_MAXV + 1) * sizeof *cw);
  double *area = malloc(((size_t)m->nc + 1) * sizeof *area);
  if (!cw || !area) {
    free(cw), free(area);
    return LR_ENOMEM;
  }
  cell_weights(m, cw, area);
  memset(out, 0, (size_t)m->nv * 2 * sizeof *out);
  *rate = add_cells(m, cw, area, eta_c, v, out);
  for (int i = 0; i < 2 * m->nv; i++)
    out[i] = -out[i];
  free(cw), free(area);
  return LR_OK;
}

void lr_dissipation_velocity_dry(const lr_mesh *m, const double *w, double xi, const double *f, double *v)
{
  for (int i = 0; i < m->nv; i++) {
    double g = 1 / (xi * w[i]);
    v[2 * i] = f[2 * i] * g;
    v[2 * i + 1] = f[2 * i + 1] * g;
  }
}

double lr_dissipation_quadratic(const lr_mesh *m, const double *t, const double *w, double xi, double eta,
                                const lr_rank1 *h, const double *u, double *scratch)
{
  const double *kn = h && h->n_edges ? h->edge_k : NULL;
  double sum = 0;
  memset(scratch, 0, 2 * (size_t)m->nv * sizeof *scratch);
  for (int i = 0; i < m->nv; i++)
    sum += xi * w[i] * lr_v2_dot(lr_v2_get(u, i), lr_v2_get(u, i));
  if (eta > 0 || kn)
    sum += add_edges(m, t, eta, kn, 1, u, scratch);
  if (h)
    sum += lr_rank1_apply(h, u, scratch);
  return sum;
}

void lr_dissipation_viscous_force(const lr_mesh *m, double eta, const double *v, double *out)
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
        lr_grow_double(&s->q, n2) || lr_grow_double(&s->pinv, 3 * (size_t)m->nv) ||
        lr_grow_int(&s->vedge, 6 * (size_t)m->nv) || lr_grow_int(&s->queue, 2 * (size_t)m->nv + 1))
      return LR_ENOMEM;
    s->cap_v = m->nv;
    s->stale = 1; /* new blocks */
  }
  if (m->nc > s->cap_c) {
    if (lr_grow_double(&s->cw, (size_t)m->nc * 2 * LR_MESH_MAXV) || lr_grow_double(&s->carea, (size_t)m->nc))
      return LR_ENOMEM;
    s->cap_c = m->nc;
  }
  return LR_OK;
}

/* The edges at each vertex and their far ends (a vertex touches three faces, so it has at most
   three edges; -1 pads). 0, or 1 if some vertex had more (then no local relaxation). */
static int incidence(lr_wet_solver *s, const lr_mesh *m)
{
  int *ve = s->vedge;
  for (int i = 0; i < 6 * m->nv; i++)
    ve[i] = -1;
  for (int k = 0; k < m->ne; k++)
    for (int end = 0; end < 2; end++) {
      int a = end ? m->e[k].b : m->e[k].a, b = end ? m->e[k].a : m->e[k].b, j = 0;
      int *slot = ve + 6 * a;
      while (j < 3 && slot[j] >= 0)
        j++;
      if (j == 3)
        return 1;
      slot[j] = k, slot[3 + j] = b;
    }
  return 0;
}

static double r2(const double *r, int i)
{
  lr_v2 ri = lr_v2_get(r, i);
  return lr_v2_dot(ri, ri);
}

/* Block Gauss-Seidel at the vertices whose residual exceeds sqrt(lim2), and at the neighbours it
   pushes above it (Southwell's relaxation): after a topological change the guess is wrong near
   the new junction only, and this mends it there, where CG would iterate over every vertex.
   v_i += A_ii^{-1} r_i zeroes r_i and adds eta t (t . dv) to the neighbour's residual over each
   edge (A_ij = -eta t t^T). The caller queued the first `tail` vertices and flagged them in
   queue + nv + 1. At most `budget` relaxations; returns how many. */
static int relax(lr_wet_solver *s, const lr_mesh *m, const double *t, const double *w, double xi,
                 double eta, double lim2, int tail, int budget, double *v)
{
  double *r = s->r;
  int n = m->nv + 1, *queue = s->queue, *inq = s->queue + n, head = 0, done = 0;
  /* the largest residuals first (Southwell's order; the newly pushed then in turn): one wrong
     vertex is mended by itself, where a neighbour taken first would spread its error */
  for (int k = 1; k < tail && tail <= 64; k++)
    for (int j = k; j > 0 && r2(r, queue[j]) > r2(r, queue[j - 1]); j--) {
      int swap = queue[j];
      queue[j] = queue[j - 1], queue[j - 1] = swap;
    }
  while (head != tail && done < budget) { /* a ring of n slots holds the <= nv queued */
    int i = queue[head], deg = 0;
    head = head + 1 == n ? 0 : head + 1;
    inq[i] = 0;
    if (r2(r, i) <= lim2)
      continue; /* a relaxed neighbour brought it below */
    const int *ve = s->vedge + 6 * i;
    double tk[3][2], bxx = xi * w[i], bxy = 0, byy = bxx;
    while (deg < 3 && ve[deg] >= 0) {
      double tx = t[2 * ve[deg]], ty = t[2 * ve[deg] + 1];
      tk[deg][0] = tx, tk[deg][1] = ty, deg++;
      bxx += eta * tx * tx, bxy += eta * tx * ty, byy += eta * ty * ty;
    }
    double rx = r[2 * i], ry = r[2 * i + 1], inv = 1 / (bxx * byy - bxy * bxy);
    double dx = (byy * rx - bxy * ry) * inv, dy = (bxx * ry - bxy * rx) * inv;
    v[2 * i] += dx, v[2 * i + 1] += dy;
    r[2 * i] = 0, r[2 * i + 1] = 0;
    for (int k = 0; k < deg; k++) {
      int j = ve[3 + k];
      double c = eta * (tk[k][0] * dx + tk[k][1] * dy), *rj = r + 2 * j;
      rj[0] += c * tk[k][0], rj[1] += c * tk[k][1];
      if (!inq[j] && r2(r, j) > lim2) {
        inq[j] = 1;
        queue[tail] = j;
        tail = tail + 1 == n ? 0 : tail + 1;
      }
    }
    done++;
  }
  return done;
}

/* The pass that starts CG: z = M r, the first direction p = z and the diagonal part of A p,
   q = xi w p; sum = {r . z, r . r, p . xi w p}. */
static void first_pass(lr_wet_solver *s, const lr_mesh *m, const double *w, double xi, double sum[3])
{
  double *r = s->r, *z = s->z, *p = s->p, *q = s->q, *pb = s->pinv, rz = 0, rr = 0, pq = 0;
  for (int i = 0; i < m->nv; i++) {
    double d = xi * w[i];
    lr_v2 ri = lr_v2_get(r, i), zi = block_times(pb + 3 * i, ri);
    lr_v2_set(z, i, zi), lr_v2_set(p, i, zi), lr_v2_set(q, i, d * zi);
    rz += lr_v2_dot(ri, zi), rr += lr_v2_dot(ri, ri), pq += d * lr_v2_dot(zi, zi);
  }
  sum[0] = rz, sum[1] = rr, sum[2] = pq;
}

/* The preconditioner: the inverted symmetric 2x2 diagonal blocks xi w_i I + eta sum t t^T
   (+ c n n^T for each edge's term across it, + eta_c / (2 A) (|c|^2 I + c c^T) for each cell's
   weight c at the vertex, + kappa g g^T for each rank-1 entry) (stored as xx, xy, yy) in s->pinv. */
static void precondition(lr_wet_solver *s, const lr_mesh *m, const double *t, const double *w, double xi, double eta,
                         double eta_c, const lr_rank1 *h)
{
  double *pb = s->pinv;
  for (int i = 0; i < m->nv; i++) {
    double d = xi * w[i];
    pb[3 * i] = pb[3 * i + 2] = d, pb[3 * i + 1] = 0;
  }
  for (int k = 0; k < m->ne; k++) {
    int a = m->e[k].a, b = m->e[k].b;
    double tx = t[2 * k], ty = t[2 * k + 1], c = h && h->n_edges ? h->edge_k[k] : 0;
    double txx = c + (eta - c) * tx * tx, txy = (eta - c) * tx * ty, tyy = c + (eta - c) * ty * ty;
    pb[3 * a] += txx, pb[3 * a + 1] += txy, pb[3 * a + 2] += tyy;
    pb[3 * b] += txx, pb[3 * b + 1] += txy, pb[3 * b + 2] += tyy;
  }
  for (int c = 0; eta_c > 0 && c < m->nc; c++) {
    const double *cw = s->cw + (size_t)c * 2 * LR_MESH_MAXV, f = eta_c / (2 * s->carea[c]);
    for (int k = 0; k < m->cn[c]; k++) {
      double *b = pb + 3 * m->cv[(size_t)c * LR_MESH_MAXV + k], cx = cw[2 * k], cy = cw[2 * k + 1];
      double c2 = cx * cx + cy * cy;
      b[0] += f * (c2 + cx * cx), b[1] += f * cx * cy, b[2] += f * (c2 + cy * cy);
    }
  }
  for (int k = 0; h && k < h->n; k++)
    for (int e = h->start[k]; e < h->start[k + 1]; e++)
      for (int part = 0; part < 2; part++) {
        double *b = pb + 3 * h->vertex[e], gx = h->g[4 * e + 2 * part], gy = h->g[4 * e + 2 * part + 1];
        double kappa = h->kappa[2 * k + part];
        b[0] += kappa * gx * gx, b[1] += kappa * gx * gy, b[2] += kappa * gy * gy;
      }
  for (int k = 0; h && k < h->n_sites; k++) {
    double *b = pb + 3 * h->site[k];
    const double *sk = h->site_k + 3 * k;
    b[0] += sk[0], b[1] += sk[1], b[2] += sk[2];
  }
  for (int i = 0; i < m->nv; i++) {
    double *b = pb + 3 * i, inv = 1 / (b[0] * b[2] - b[1] * b[1]), b0 = b[0];
    b[0] = b[2] * inv, b[2] = b0 * inv, b[1] = -b[1] * inv;
  }
  if (s->stale)
    s->no_relax = incidence(s, m);
  s->stale = 0, s->age = 0;
}

/* Preconditioned conjugate gradients from the first direction p = z (with rz = r . z and pq0 its
   diagonal part of p . A p, from the first pass) until |r| <= goal or 10 nv + 20 iterations;
   *rr ends as |r|^2. Returns the iterations. */
static int conjugate_gradients(lr_wet_solver *s, const lr_mesh *m, const double *t, const double *w, double xi,
                               double eta, double eta_c, const lr_rank1 *h, double goal, double rz, double pq0,
                               double *rr, double *v)
{
  double *r = s->r, *z = s->z, *p = s->p, *q = s->q, *pb = s->pinv;
  const double *kn = h && h->n_edges ? h->edge_k : NULL;
  int it = 0, maxit = 10 * m->nv + 20;
  double beta = 0;
  while (sqrt(*rr) > goal && it < maxit) {
    /* p = z + beta p, q = A p, with
       p . A p = sum_i xi w_i |p_i|^2 + sum_edges (p_a - p_b) . B (p_a - p_b) + ... (the first
       pass did the diagonal part for the first direction, p = z) */
    double pq = pq0;
    if (it > 0) {
      pq = 0;
      for (int i = 0; i < m->nv; i++) {
        double d = xi * w[i];
        lr_v2 pi = lr_v2_get(z, i) + beta * lr_v2_get(p, i);
        lr_v2_set(p, i, pi), lr_v2_set(q, i, d * pi);
        pq += d * lr_v2_dot(pi, pi);
      }
    }
    if (eta > 0 || kn) /* neither in a dry solve without terms across the edges */
      pq += add_edges(m, t, eta, kn, 1, p, q);
    if (eta_c > 0)
      pq += add_cells(m, s->cw, s->carea, eta_c, p, q);
    if (h)
      pq += lr_rank1_apply(h, p, q);
    double alpha = rz / pq, rz_new = 0;
    *rr = 0;
    for (int i = 0; i < m->nv; i++) {
      lr_v2_set(v, i, lr_v2_get(v, i) + alpha * lr_v2_get(p, i));
      lr_v2 ri = lr_v2_get(r, i) - alpha * lr_v2_get(q, i), zi = block_times(pb + 3 * i, ri);
      lr_v2_set(r, i, ri), lr_v2_set(z, i, zi);
      rz_new += lr_v2_dot(ri, zi), *rr += lr_v2_dot(ri, ri);
    }
    beta = rz_new / rz;
    rz = rz_new;
    it++;
  }
  return it;
}

int lr_dissipation_velocity_wet(lr_wet_solver *s, const lr_mesh *m, const double *t, const double *w, double xi,
                                double eta, double eta_c, const lr_rank1 *h, const double *f, double tol, double *v)
{
  if (h && lr_rank1_empty(h))
    h = NULL;
  const double *kn = h && h->n_edges ? h->edge_k : NULL;
  if (reserve(s, m))
    return LR_ENOMEM;
  if (eta_c > 0)
    cell_weights(m, s->cw, s->carea);
  int n2 = 2 * m->nv;
  double *r = s->r, fnorm = 0;
  /* the preconditioner is recomputed every LR_WET_REFRESH solves or when asked (any fixed SPD
     preconditioner gives the same tolerance; its blocks change slowly) */
  if (s->stale || s->age >= LR_WET_REFRESH)
    precondition(s, m, t, w, xi, eta, eta_c, h);
  s->age++;
  /* r = f - A v, and the vertices where it exceeds the local relaxation's threshold */
  for (int i = 0; i < m->nv; i++) {
    lr_v2 fi = lr_v2_get(f, i);
    lr_v2_set(r, i, fi - xi * w[i] * lr_v2_get(v, i));
    fnorm += lr_v2_dot(fi, fi);
  }
  if (eta > 0 || kn)
    add_edges(m, t, eta, kn, -1, v, r);
  if (eta_c > 0)
    add_cells(m, s->cw, s->carea, -eta_c, v, r);
  if (h) {
    double *hv = s->z; /* free until the first pass */
    memset(hv, 0, (size_t)n2 * sizeof *hv);
    lr_rank1_apply(h, v, hv);
    for (int i = 0; i < n2; i++)
      r[i] -= hv[i];
  }
  fnorm = sqrt(fnorm);
  if (fnorm == 0) {
    memset(v, 0, (size_t)n2 * sizeof *v);
    s->iterations = 0;
    s->residual = 0;
    return LR_OK;
  }
  /* the local relaxation knows the edges' couplings only */
  double goal = tol * fnorm, lim2 = s->no_relax || eta_c > 0 || h ? INFINITY : LR_WET_RELAX * goal * goal;
  double rr = 0, rz = 0, sum[3] = {0, 0, 0};
  int *queue = s->queue, *inq = s->queue + m->nv + 1, nq = 0;
  for (int i = 0; i < m->nv; i++) {
    double rsq = r2(r, i);
    rr += rsq;
    inq[i] = rsq > lim2;
    if (inq[i])
      queue[nq++] = i;
  }
  s->relaxed = 0;
  if (sqrt(rr) > goal) {
    if (nq > 0)
      s->relaxed = relax(s, m, t, w, xi, eta, lim2, nq, 2 * m->nv, v);
    first_pass(s, m, w, xi, sum);
    rz = sum[0], rr = sum[1];
  }
  int it = conjugate_gradients(s, m, t, w, xi, eta, eta_c, h, goal, rz, sum[2], &rr, v);
  s->iterations = it;
  s->residual = sqrt(rr) / fnorm;
  return sqrt(rr) <= goal ? LR_OK : LR_ENUM;
}
