/* Tissue kinematics of the paper's Methods: cell texture and strain, the rearrangement rate
   tensor from topological events, kernel coarse-graining, the viscoelastic time tau, cell
   elongation, and the flow mode of a double ring from its angular velocities. */
#ifndef LR_KINEMATICS_H
#define LR_KINEMATICS_H

#include "kin/tensor.h"

#include <stddef.h>

/* Texture M_J = 1/N_J sum_K (r_K - r_J) (x) (r_K - r_J) over the centres of cell J's n
   neighbours (Methods, "Individual cell strain tensor"). */
lr_sym2 lr_kin_texture(double cx, double cy, const double *nbr_xy, int n);

/* Strain eps_J = (M_J - M0 I) / (2 M0) for the isotropic reference texture M0 I. */
lr_sym2 lr_kin_strain(lr_sym2 m, double m0);

/* Reference texture of a stress-free regular hexagonal tissue of cells of area a0: neighbour
   distance a = sqrt(2 a0 / sqrt 3), M0 = a^2 / 2. */
double lr_kin_hex_m0(double a0);

/* The paper's truncated Gaussian kernel (Eq. WeightFunction), 0 beyond cutoff. */
double lr_kin_kernel(double dx, double dy, double sigma, double cutoff);

/* Rearrangement rate from the coarse-grained texture M and rearrangement tensor
   T = (sum_appearing l (x) l - sum_disappearing l (x) l) / (dt N_links):
   epsdot_r = -1/2 (M^-1 T)_sym (Eq. CellRearrangementRateTensor). A T1 that loses a link along x
   and gains one along y extends the tissue along x: epsdot_r,xx > 0. */
lr_sym2 lr_kin_rearrangement_rate(lr_sym2 m, lr_sym2 t);

/* Second moment of a polygon's boundary about (cx, cy), weighted by length (Methods, "Cell
   shape analysis"): sum over edges p -> q of L [u (x) u + (u (x) d + d (x) u)/2 + d (x) d / 3],
   u = p - c, d = q - p. */
lr_sym2 lr_kin_boundary_moment(const double *xy, int n, double cx, double cy);

/* A cell's mean velocity gradient from its outline's n vertices xy (counter-clockwise) and their
   velocities v: g = (1/A) sum_k v_k (x) c_k, c_k = 1/2 R(x_{k+1} - x_{k-1}), R(a, b) = (b, -a)
   (the divergence theorem: exact for an affine field), as g[0..3] = dvx/dx, dvx/dy, dvy/dx,
   dvy/dy. Returns 0 (g NaN) for a polygon of no positive area or a velocity not finite. */
int lr_kin_cell_gradient(const double *xy, const double *v, int n, double g[4]);

/* Elongation log sqrt(l1 / l2) of a second-moment tensor. */
double lr_kin_elongation(lr_sym2 i);

/* tau as the slope of y (eps_cell_dev components) against x (epsdot_r_dev components) over n
   points, through the origin (intercept == 0) or with a free intercept; R^2 = 1 - SS_res / SS_tot
   with SS_tot about the mean of y. Returns the slope (units of y over x). */
double lr_kin_slope(const double *x, const double *y, size_t n, int intercept, double *r2,
                    double *icept);

/* The frames f0..f1 of time[0..nf-1] inside [from, to] (to 1e-9 h); -1 when fewer than two. */
int lr_kin_window(const double *time, int nf, double from, double to, int *f0, int *f1);

typedef enum { LR_MODE_ODR, LR_MODE_SDR, LR_MODE_UNSTABLE, LR_MODE_OSCILLATING } lr_mode;

const char *lr_kin_mode_name(lr_mode m);

/* The mode of a double ring from its rings' angular velocities w0, w1 over n frames of the
   window. Rule: a ring is stable when at least 80% of the frames share the sign of its mean;
   two stable rings are ODR when their signs differ, SDR when they agree; otherwise the series
   is oscillating when a ring's sign (frames with |w| below 10% of its rms are ignored) reverses
   at least 3 times, and unstable if not. */
lr_mode lr_kin_mode(const double *w0, const double *w1, size_t n);

/* The share of the n angular velocities w that have the sign of their mean (the mode rule's
   stability: >= 0.8). */
double lr_kin_ring_agreement(const double *w, size_t n);

#endif
