/* Adhesive patterns: single rings, concentric non-interacting rings, the double ring (two
   overlapping rings holding one tissue, or two that touch) and disks; their signed distance and the seed points
   (cell centres and bounding ghosts) from which the initial Voronoi tissue is built. */
#ifndef LR_PATTERN_H
#define LR_PATTERN_H

#include "base/error.h"

#include <gsl/gsl_rng.h>
#include <math.h>

#define LR_MAXRINGS 16

typedef enum { LR_GEOM_SINGLE, LR_GEOM_CONCENTRIC, LR_GEOM_DOUBLE, LR_GEOM_DISK } lr_geometry;

typedef struct {
  double cx, cy, r_in, r_out; /* um; r_in = 0 for a disk */
} lr_ring;

typedef struct {
  lr_geometry kind;
  int nrings;
  lr_ring ring[LR_MAXRINGS];
  double fillet; /* double ring: smooth-min radius rounding the neck between the rings (um) */
  int apart;     /* double ring: a tissue per ring, each confined to its own ring */
} lr_pattern;

const char *lr_pattern_geometry_name(lr_geometry g);

/* The domain a vertex of ring `ring` is confined to: the union of both rings for the double
   ring (one tissue; its distance is the polynomial smooth minimum of the two rings' distances
   with radius `fillet`, which rounds the notches where the outer edges cross, so that no spike
   of exterior thinner than a cell reaches into the contact; `ring` only says which ring to try
   first), its own ring otherwise (and for the double ring's two tissues, `apart`). Returns the
   signed distance to its edge (> 0 outside, um) and its gradient in (gx, gy). */
static inline double lr_pattern_distance(const lr_pattern *p, int ring, double x, double y, double *gx, double *gy);

/* The same near the neck of the double ring, where the shortcut lr_pattern_distance tries
   first (ring `ring` decides alone) does not apply. */
double lr_pattern_distance_neck(const lr_pattern *p, int ring, double x, double y, double *gx, double *gy);

/* Inline, as the confinement asks for it at most vertices every step: the signed distance to an
   annulus, max(r_in - rho, rho - r_out); on the double ring the same for ring `ring` where it
   decides alone, away from the neck (the other ring's outer distance exceeds this one's by the
   fillet and its hole is no nearer: squared radii tell, without the other square root), and
   lr_pattern_distance_neck elsewhere. */
static inline double lr_pattern_distance(const lr_pattern *p, int ring, double x, double y, double *gx, double *gy)
{
  const lr_ring *r = &p->ring[ring];
  double dx = x - r->cx, dy = y - r->cy, rho = sqrt(dx * dx + dy * dy);
  double outer = rho - r->r_out, inner = r->r_in - rho;
  if (p->kind != LR_GEOM_DOUBLE || p->apart) {
    double inv = rho > 0 ? 1 / rho : 0, ux = rho > 0 ? dx * inv : 1, uy = dy * inv;
    if (r->r_in > 0 && inner > outer) {
      *gx = -ux, *gy = -uy;
      return inner;
    }
    *gx = ux, *gy = uy;
    return outer;
  }
  const lr_ring *o = &p->ring[1 - ring];
  double ox = x - o->cx, oy = y - o->cy, o2 = ox * ox + oy * oy;
  double d = inner > outer ? inner : outer, t = o->r_out + outer + p->fillet, u = o->r_in - d;
  if ((t <= 0 || o2 >= t * t) && (u <= 0 || o2 >= u * u) && rho > 0) {
    double inv = 1 / rho, sgn = inner > outer ? -1 : 1;
    *gx = sgn * dx * inv, *gy = sgn * dy * inv;
    return d;
  }
  return lr_pattern_distance_neck(p, ring, x, y, gx, gy);
}

/* 1 when (x, y) is certainly not outside the domain of lr_pattern_distance (distance <= 0),
   decided from squared radii alone: the confinement skips the distance there. On the double
   ring a point is inside when it is outside both holes and within one disk, and either a fillet
   deep in it or a fillet clear of the other disk (then the smooth minimum is the plain one). */
static inline int lr_pattern_inside(const lr_pattern *p, int ring, double x, double y)
{
  if (p->kind != LR_GEOM_DOUBLE || p->apart) {
    const lr_ring *r = &p->ring[ring];
    double dx = x - r->cx, dy = y - r->cy, rho2 = dx * dx + dy * dy;
    return rho2 >= r->r_in * r->r_in && rho2 <= r->r_out * r->r_out;
  }
  double rho2[2], k = p->fillet;
  for (int j = 0; j < 2; j++) {
    const lr_ring *r = &p->ring[j];
    double dx = x - r->cx, dy = y - r->cy;
    rho2[j] = dx * dx + dy * dy;
    if (rho2[j] < r->r_in * r->r_in)
      return 0; /* in a hole */
  }
  for (int j = 0; j < 2; j++) {
    const lr_ring *r = &p->ring[j], *o = &p->ring[1 - j];
    double deep = r->r_out - k, clear = o->r_out + k;
    if (rho2[j] <= r->r_out * r->r_out && (rho2[1 - j] >= clear * clear || (deep > 0 && rho2[j] <= deep * deep)))
      return 1;
  }
  return 0;
}

/* 1 where the double ring's two tissues (apart) share the overlap: (x, y) lies in the band of
   the ring other than `ring`, which the other tissue fills. */
static inline int lr_pattern_shared(const lr_pattern *p, int ring, double x, double y)
{
  return p->kind == LR_GEOM_DOUBLE && p->apart && lr_pattern_inside(p, 1 - ring, x, y);
}

/* The ring whose band (x, y) lies in, or lies nearest to: on the double ring's one tissue cells
   cross the neck, so a cell belongs to the ring it is in, not to the one it started in
   (`ring`, which is kept on a tie and wherever each ring holds a tissue of its own). */
int lr_pattern_ring_at(const lr_pattern *p, int ring, double x, double y);

/* Angular velocity (rad/h) of ring k about its centre: the mean of (r - c) x v / |r - c|^2 over
   the cells in its band (lr_pattern_ring_at), r a cell's centre and v its velocity (center and
   velocity: nc x 2), label[i] the ring cell i started in. NaN when no cell is in it. */
double lr_pattern_ring_omega(const lr_pattern *p, int k, const int *label, const double *center,
                             const double *velocity, int nc);

/* Seed points for a tissue of cells of area about cell_area (um^2): rows of centres along each
   ring (hexagonal order, alternate rows staggered), jittered by jitter times the spacing, with
   ghost rows outside every edge so that the Voronoi cells of the centres fill the pattern;
   those of ring `only` alone when only >= 0 (concentric rings are separate tissues: each is
   tessellated on its own, or a narrow gap's ghosts would cut the trains apart). Allocates
   *pts (2 n), *real and *ring (n each). */
int lr_pattern_seeds(const lr_pattern *p, int only, double cell_area, double jitter, gsl_rng *rng,
                     double **pts, int **real, int **ring, int *n, lr_error *err);

#endif
