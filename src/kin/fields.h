/* Coarse-grained kinematic fields from a sequence of frames of cells (centres, neighbour lists,
   optional outlines) and the links that appeared or disappeared: the time-averaged deviatoric
   cell strain and rearrangement rate at sample points, tau and the elongation. Shared by
   simulated runs and tracked experiments. */
#ifndef LR_FIELDS_H
#define LR_FIELDS_H

#include "base/error.h"
#include "kin/kinematics.h"

typedef struct {
  int n;                  /* cells in the frame */
  const double *xy;       /* 2n centres (um) */
  const int *nb_ptr, *nb; /* neighbours: CSR over the frame's cells */
  const int *poly_ptr;    /* outlines: CSR into poly_xy (NULL when unknown) */
  const double *poly_xy;
  const double *v;        /* 2n cell velocities (um/h; NULL when unknown) */
  double t;               /* time (h) */
  const double *grad;     /* 4n cells' mean velocity gradients (lr_kin_cell_gradient; 1/h) from
                             their outlines' vertex velocities; NULL when unknown */
} lr_kin_frame;

typedef struct {
  double x, y;   /* where (um) */
  double lx, ly; /* the link vector (um) */
  int appeared;  /* 1 appearing, 0 disappearing */
} lr_kin_link;

typedef struct {
  double sigma, cutoff; /* kernel (um) */
  double m0;            /* reference texture (um^2) */
  int intercept;
} lr_kin_field_options;

typedef struct {
  int nsample;
  double *eps_dev, *rate_dev; /* 3 nsample: xx, yy, xy */
  double *total_dev, *indirect_dev; /* 3 nsample: the strain rate of the velocity field and the
                                       indirect estimate total - D eps_cell / Dt (Tlili 2020),
                                       the material rate: time slope plus advection */
  double *velocity; /* 2 nsample: the kernel-weighted least-squares velocity at the point (um/h),
                       averaged over the frames; NaN without velocities */
  double tau_indirect_min;
  double rearrangement_share; /* rms rate_dev over rms total_dev: the share of the flow's strain rate
                                 that rearrangements carry (NaN without velocities) */
  double tau_min, tau_r2, elongation;
  int n_points;
  long n_links; /* link changes used */
  char note[256];
} lr_kin_fields;

/* Computes the fields at np points pts over nf frames spanning duration (h) with nl link
   changes. T = (sum_appearing w l (x) l - sum_disappearing w l (x) l) / (duration N_links), N_links
   the time-averaged kernel-weighted number of links. With velocities, the velocity gradient of
   the flow is the kernel average of the cells' own gradients where the frames have them (inside
   the tissue, as optic flow sees it), else the kernel-weighted least-squares plane through the
   cells' velocities (which straddles any exterior within the kernel: two trains that part or
   meet across a notch); its symmetric part, averaged over the frames, is the flow's strain rate,
   the plane's intercept the velocity at the point. D eps_cell / Dt is the least-squares slope
   of the point's strain in time plus the frames' mean advection v . grad eps (v the
   kernel-weighted cell velocity). */
int lr_kin_fields_compute(const lr_kin_frame *frames, int nf, double duration, const lr_kin_link *links,
                          long nl, const double *pts, int np, const lr_kin_field_options *o,
                          lr_kin_fields *out, lr_error *err);
void lr_kin_fields_free(lr_kin_fields *f);

/* sqrt(sum rate^2 / sum total^2) over the n entries where both are finite; NaN when no total
   is finite and non-zero. */
double lr_kin_rate_share(const double *rate, const double *total, int n);

#endif
