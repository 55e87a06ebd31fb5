/* Adhesive patterns: signed distance, and seed points for the initial tissue. */
#include "mesh/pattern.h"

#include "base/grow.h"

#include <gsl/gsl_randist.h>
#include <math.h>
#include <stdlib.h>

const char *lr_pattern_geometry_name(lr_geometry g)
{
  static const char *names[] = {"single", "concentric", "double", "disk"};
  return names[g];
}

int lr_pattern_ring_at(const lr_pattern *p, int ring, double x, double y)
{
  if (p->kind != LR_GEOM_DOUBLE || p->apart)
    return ring;
  double d[2];
  for (int k = 0; k < 2; k++) { /* the signed distance to band k, max(r_in - rho, rho - r_out) */
    const lr_ring *r = &p->ring[k];
    double rho = hypot(x - r->cx, y - r->cy);
    d[k] = fmax(r->r_in - rho, rho - r->r_out);
  }
  return d[1 - ring] < d[ring] ? 1 - ring : ring;
}

double lr_pattern_ring_omega(const lr_pattern *p, int k, const int *label, const double *center,
                             const double *velocity, int nc)
{
  const lr_ring *r = &p->ring[k];
  double sum = 0;
  int n = 0;
  for (int c = 0; c < nc; c++) {
    double dx = center[2 * c] - r->cx, dy = center[2 * c + 1] - r->cy, d2 = dx * dx + dy * dy;
    if (d2 > 0 && lr_pattern_ring_at(p, label[c], center[2 * c], center[2 * c + 1]) == k) {
      sum += (dx * velocity[2 * c + 1] - dy * velocity[2 * c]) / d2;
      n++;
    }
  }
  return n ? sum / n : NAN;
}

double lr_pattern_distance_neck(const lr_pattern *p, int ring, double x, double y, double *gx, double *gy)
{
  if (p->kind != LR_GEOM_DOUBLE)
    return lr_pattern_distance(p, ring, x, y, gx, gy);
  /* the two disks merged by a smooth minimum (it rounds the notches where the outer edges
     cross), minus the two holes: d = max(smin(o0, o1), h0, h1) */
  double dx[2], dy[2], d2[2], rho[2];
  for (int k = 0; k < 2; k++) {
    dx[k] = x - p->ring[k].cx, dy[k] = y - p->ring[k].cy;
    d2[k] = dx[k] * dx[k] + dy[k] * dy[k];
  }
  rho[ring] = sqrt(d2[ring]);
  /* the other ring may still decide alone, as in lr_pattern_distance (with a fillet the two
     rings' tests exclude each other, so the order does not change the result) */
  int other = 1 - ring;
  const lr_ring *r = &p->ring[other], *o = &p->ring[ring];
  double rj = sqrt(d2[other]), oj = rj - r->r_out, hj = r->r_in - rj, dj = hj > oj ? hj : oj;
  double t = o->r_out + oj + p->fillet, u = o->r_in - dj;
  if ((t <= 0 || d2[ring] >= t * t) && (u <= 0 || d2[ring] >= u * u) && rj > 0) {
    double inv = 1 / rj, sgn = hj > oj ? -1 : 1;
    *gx = sgn * dx[other] * inv, *gy = sgn * dy[other] * inv;
    return dj;
  }
  rho[other] = rj;
  /* smin(a, b) = min(a, b) - k w^2 / 4, w = max(k - |a - b|, 0) / k; gradient weights
     1 - w/2 for the smaller, w/2 for the other; the gradient of rho_k is the unit vector
     (dx_k, dy_k) / rho_k */
  double o0 = rho[0] - p->ring[0].r_out, o1 = rho[1] - p->ring[1].r_out;
  int lo = o0 <= o1 ? 0 : 1, hi = 1 - lo;
  double k = p->fillet, gap = k - fabs(o0 - o1), w = k > 0 && gap > 0 ? gap / k : 0;
  double d = (lo ? o1 : o0) - k * w * w / 4;
  int hole = -1;
  for (int j = 0; j < 2; j++)
    if (p->ring[j].r_in - rho[j] > d)
      d = p->ring[j].r_in - rho[j], hole = j;
  double inv[2] = {rho[0] > 0 ? 1 / rho[0] : 0, rho[1] > 0 ? 1 / rho[1] : 0};
  if (hole >= 0) {
    *gx = rho[hole] > 0 ? -dx[hole] * inv[hole] : -1, *gy = -dy[hole] * inv[hole];
    return d;
  }
  double ulx = rho[lo] > 0 ? dx[lo] * inv[lo] : 1, uhx = rho[hi] > 0 ? dx[hi] * inv[hi] : 1;
  *gx = (1 - w / 2) * ulx + (w / 2) * uhx;
  *gy = (1 - w / 2) * dy[lo] * inv[lo] + (w / 2) * dy[hi] * inv[hi];
  return d;
}

typedef struct {
  double *x;
  int *real, *ring;
  int n, cap;
} seeds;

static int push(seeds *s, double x, double y, int real, int ring)
{
  if (s->n == s->cap) {
    int cap = s->cap ? 2 * s->cap : 1024;
    if (lr_grow_double(&s->x, (size_t)cap * 2) || lr_grow_int(&s->real, (size_t)cap) ||
        lr_grow_int(&s->ring, (size_t)cap))
      return LR_ENOMEM;
    s->cap = cap;
  }
  s->x[2 * s->n] = x, s->x[2 * s->n + 1] = y;
  s->real[s->n] = real, s->ring[s->n] = ring;
  s->n++;
  return LR_OK;
}

/* Rows of points at radius rr about (cx, cy): m points, rotated by phase (radians). */
static int row(seeds *s, const lr_ring *r, double rr, int m, double phase, int real, int ring,
               double jitter_um, gsl_rng *rng)
{
  for (int k = 0; k < m; k++) {
    double a = phase + 2 * M_PI * k / m;
    double jx = jitter_um > 0 ? gsl_ran_flat(rng, -jitter_um, jitter_um) : 0;
    double jy = jitter_um > 0 ? gsl_ran_flat(rng, -jitter_um, jitter_um) : 0;
    if (push(s, r->cx + rr * cos(a) + jx, r->cy + rr * sin(a) + jy, real, ring))
      return LR_ENOMEM;
  }
  return LR_OK;
}

/* A ring's rows: nrow rows of centres h apart across its width, the ghost rows g apart beyond
   its edges. Rows h apart hold centres cell_area / h apart along them; when that is much
   longer than h (trains: a ring narrower than its cells), ghost rows h out would sit between
   consecutive centres and cut them apart (cells with no vertex), so they go 0.6 times the
   spacing out: the circle through two consecutive centres and the ghost between them then
   holds no other point, and the centres stay Voronoi neighbours. */
static void ring_rows(const lr_ring *r, double cell_area, int *nrow, double *h, double *g)
{
  double a = sqrt(2 * cell_area / sqrt(3)); /* hexagon of area A has neighbour distance a */
  double w = r->r_out - r->r_in, hrow = sqrt(3) / 2 * a;
  *nrow = (int)fmax(1, round(w / hrow));
  *h = w / *nrow;
  *g = fmax(*h, 0.6 * cell_area / *h);
}

/* A ring's seeds: its rows of centres, two ghost rows on either side. */
static int ring_seeds(seeds *s, const lr_ring *r, int ring, double cell_area, double jitter,
                      gsl_rng *rng)
{
  double a = sqrt(2 * cell_area / sqrt(3)), h, g;
  int nrow;
  ring_rows(r, cell_area, &nrow, &h, &g);
  double phase0 = gsl_rng_uniform(rng) * 2 * M_PI;
  for (int j = -2; j < nrow + 2; j++) {
    int real = j >= 0 && j < nrow, beyond = j < 0 ? j : j >= nrow ? j - nrow + 1 : 0;
    double rr = r->r_in + h * (j + 0.5) + (g - h) * beyond; /* rows h apart, ghosts g apart */
    if (rr <= 0.25 * h)
      continue; /* no ghost rows inside a disk or a small hole */
    int m = (int)fmax(3, round(2 * M_PI * rr * h / cell_area));
    double dphi = 2 * M_PI / m, phase = phase0 + ((j + 2) % 2) * 0.5 * dphi;
    if (row(s, r, rr, m, phase, real, ring, real ? jitter * a : 0, rng))
      return LR_ENOMEM;
  }
  /* a hole too small for ghost rows: one ghost at its centre */
  if (r->r_in > 0 && r->r_in - 1.5 * h - 2 * (g - h) <= 0.25 * h)
    if (push(s, r->cx, r->cy, 0, ring))
      return LR_ENOMEM;
  return LR_OK;
}

/* The double ring's two tissues: ring k's seeds beyond the bisector of the two centres are
   dropped, and the centres within two spacings a of it mirrored across a line LR_APART_GAP / 2
   on their own side, so that each tissue's edge at the contact is straight and the two start
   LR_APART_GAP apart (more than the contact range: no vertex starts on the other tissue). */
#define LR_APART_GAP 1.0
static int clip_at_midline(seeds *s, const lr_pattern *p, int k, double a)
{
  const lr_ring *own = &p->ring[k], *other = &p->ring[1 - k];
  double ux = other->cx - own->cx, uy = other->cy - own->cy, len = hypot(ux, uy);
  double mx = 0.5 * (own->cx + other->cx), my = 0.5 * (own->cy + other->cy);
  ux /= len, uy /= len;
  int n = 0, st = LR_OK;
  for (int i = 0; i < s->n; i++) { /* keep the seeds on ring k's side */
    double d = (s->x[2 * i] - mx) * ux + (s->x[2 * i + 1] - my) * uy;
    if (d < -0.5 * LR_APART_GAP) {
      s->x[2 * n] = s->x[2 * i], s->x[2 * n + 1] = s->x[2 * i + 1];
      s->real[n] = s->real[i], s->ring[n] = s->ring[i];
      n++;
    }
  }
  s->n = n;
  for (int i = 0; i < n && !st; i++) {
    double d = (s->x[2 * i] - mx) * ux + (s->x[2 * i + 1] - my) * uy, off = -0.5 * LR_APART_GAP - d;
    if (s->real[i] && off < 2 * a) /* the mirror image across the line at -gap/2 */
      st = push(s, s->x[2 * i] + 2 * off * ux, s->x[2 * i + 1] + 2 * off * uy, 0, k);
  }
  return st;
}

int lr_pattern_seeds(const lr_pattern *p, int only, double cell_area, double jitter, gsl_rng *rng,
                     double **pts, int **real, int **ring, int *n, lr_error *err)
{
  seeds s = {0}, all = {0};
  int st = LR_OK;
  double a = sqrt(2 * cell_area / sqrt(3)), far = 0;
  if (p->kind == LR_GEOM_DOUBLE) { /* trains: the spacing along the rows sets the crowding */
    double h, g;
    int nrow;
    ring_rows(&p->ring[0], cell_area, &nrow, &h, &g);
    a = fmax(a, cell_area / h);
  }
  for (int k = 0; k < p->nrings && !st; k++) {
    if (only < 0 || k == only)
      st = ring_seeds(&s, &p->ring[k], k, cell_area, jitter, rng);
    far = fmax(far, fabs(p->ring[k].cx) + fabs(p->ring[k].cy) + p->ring[k].r_out);
  }
  if (p->kind == LR_GEOM_DOUBLE && p->apart && only >= 0)
    st = clip_at_midline(&s, p, only, a);
  /* the double ring holds one tissue: drop centres crowding an earlier ring's centres and ghosts
     that fall inside the union of the rings or crowd a centre */
  for (int i = 0; i < s.n && !st; i++) {
    int keep = 1;
    double x = s.x[2 * i], y = s.x[2 * i + 1], gx, gy;
    if (p->kind == LR_GEOM_DOUBLE && !p->apart) {
      if (!s.real[i] && lr_pattern_distance(p, 0, x, y, &gx, &gy) < 0)
        keep = 0;
      for (int j = 0; j < s.n && keep; j++) {
        if (j == i || !s.real[j] || s.ring[j] == s.ring[i])
          continue;
        double d = hypot(s.x[2 * j] - x, s.x[2 * j + 1] - y);
        if (s.real[i] ? (s.ring[j] < s.ring[i] && d < 0.5 * a) : d < 0.6 * a)
          keep = 0;
      }
    }
    if (keep)
      st = push(&all, x, y, s.real[i], s.ring[i]);
  }
  /* a far frame closes the convex hull */
  far = 4 * far + 10 * a;
  for (int k = 0; k < 4 && !st; k++)
    st = push(&all, k % 2 ? far : -far, k < 2 ? far : -far, 0, 0);
  free(s.x), free(s.real), free(s.ring);
  if (st) {
    free(all.x), free(all.real), free(all.ring);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  *pts = all.x, *real = all.real, *ring = all.ring, *n = all.n;
  return LR_OK;
}
