/* Kinematic analysis of a simulated run: ring velocities and flow mode over a steady window,
   kernel-averaged cell strain, rearrangement rate, elongation and the viscoelastic time tau. */
#ifndef LR_ANALYSIS_H
#define LR_ANALYSIS_H

#include "base/error.h"
#include "runio/runread.h"
#include "kin/kinematics.h"

typedef struct {
  double from_h, to_h;  /* window; NaN: the default rule (the last half of the run) */
  double sigma_cells;   /* kernel sd in cell lengths (paper: 0.75) */
  double cutoff_sigmas; /* cut-off in sigmas (paper: 3) */
  int intercept;        /* fit tau with a free intercept */
  int npts;             /* user sample points (0: the default points) */
  const double *pts;    /* 2 npts */
  int frame_links;      /* 0: the run's logged topological changes; K > 0: the links that
                           differ between every K-th frame of the window, as tracked
                           experiments count them (a pair that meets and parts between two
                           such frames is missed) */
} lr_analysis_options;

/* The paper's options: the last half of the run, a kernel of sd 0.75 cell lengths cut at 3 sd,
   tau through the origin, the default sample points, the logged rearrangements. */
#define LR_ANALYSIS_PAPER {.from_h = NAN, .to_h = NAN, .sigma_cells = 0.75, .cutoff_sigmas = 3}

typedef struct {
  double from_h, to_h;
  lr_mode mode;
  int has_mode; /* double rings only */
  int no_rings; /* tracked cells: no ring geometry */
  char geometry[16]; /* the run's (lr_run.geometry) */
  double omega[2], v[2], v_mean;
  int nrings;
  double *rings; /* nrings rows: r_in, r_out, rms radius (um), mean omega (rad/h), speed |omega|
                    r_rms (um/h), share of the window's frames with the sign of the mean */
  double tau_min, tau_r2;
  int n_points;
  double elongation;
  long n_t1;
  /* fields: per sample point, components xx, yy, xy of eps_cell_dev (no unit) and of the
     rates (1/h) epsdot_r_dev, epsdot_total_dev, epsdot_r_indirect_dev */
  int nsample;
  double *sample;  /* 2 nsample */
  double *eps_dev; /* 3 nsample */
  double *rate_dev; /* 3 nsample */
  double *total_dev, *indirect_dev; /* 3 nsample: flow strain rate, indirect epsdot_r (1/h) */
  double *velocity;                 /* 2 nsample: the flow's velocity at the point (um/h) */
  double tau_indirect_min;
  double rearrangement_share; /* the share of the flow's strain rate that rearrangements carry */
  char note[256];  /* why a quantity is NaN, or that the flow's gradient is the plane's; "" */
} lr_analysis;

/* Analyses run r. The cell length is sqrt(cell_area); M0 is the texture of the stress-free
   hexagonal tissue of that area; default sample points: a grid across the contact of a double
   ring (x in -L..L, y in -3L..3L, step L/2 and L), 16 points on the mid-radius of each other ring
   (every ring of a concentric run).
   out is released with lr_analysis_free, after a failure too (it may hold arrays then). */
int lr_analysis_run(const lr_run *r, const lr_analysis_options *o, lr_analysis *out, lr_error *err);

/* The window o gives a run ending at t_end (h): its from_h and to_h, or the last half. */
void lr_analysis_window_bounds(const lr_analysis_options *o, double t_end, double *from, double *to);

/* The check lr_analysis_run makes first, on a run's frame times alone: o's window holds at
   least 2 frames, and frame_links + 1. */
int lr_analysis_check_window(const double *time, int nf, const lr_analysis_options *o, lr_error *err);
void lr_analysis_free(lr_analysis *a);

/* The summary columns, as rheo-kin prints them and /analysis stores them: mode omega1 omega2
   v1 v2 v_mean tau_min tau_r2 n_points elongation n_t1 from_h to_h tau_indirect_min
   rearrangement_share. */
#define LR_ANALYSIS_NSUMMARY 15
extern const char *const lr_analysis_summary_names[LR_ANALYSIS_NSUMMARY];

/* The index of the summary column called name; -1 when there is none. */
int lr_analysis_summary_column(const char *name);

/* The summary as numbers (mode: 0 ODR, 1 SDR, 2 unstable, 3 oscillating, NaN without a mode). */
void lr_analysis_summary(const lr_analysis *a, double *values);

/* The mode column's text: the double ring's mode, else the geometry ("-" for tracked cells). */
const char *lr_analysis_mode_text(const lr_analysis *a);

/* The options that shape the fields beside the window (which the summary holds), as /analysis
   stores them: sigma_cells cutoff_sigmas intercept frame_links, then two always 1, which an
   older analysis lacks: ring_velocity_by_band (the ring velocities count the cells in each
   band, not each cell for the ring it started in) and flow_gradient_by_cells (the flow's
   gradient is the cells' own, from their vertices' velocities, where the run file has them,
   not the plane through the cells' velocities). */
#define LR_ANALYSIS_NOPTIONS 6
extern const char *const lr_analysis_option_names[LR_ANALYSIS_NOPTIONS];
void lr_analysis_option_values(const lr_analysis_options *o, double *values);

/* rheo-kin's options that give o's window, kernel, intercept and frame_links (not its sample
   points), each after a space, into buf. */
void lr_analysis_option_args(const lr_analysis_options *o, char *buf, size_t len);

/* Stores the summary and the options o it was made with (attributes) and the fields (rows x,
   y, component 0/1/2 for xx/yy/xy, eps_cell_dev, then the rates in 1/h epsdot_r_dev,
   epsdot_total_dev, epsdot_r_indirect_dev) in run file path under /analysis, replacing what
   was there. */
int lr_analysis_store(const char *path, const lr_analysis *a, const lr_analysis_options *o, lr_error *err);

#endif
