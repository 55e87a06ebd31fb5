/* Sweep files: a base parameter file, the parameters to vary (lists or start:stop:step ranges,
   on a full grid or zipped), replicates, a base seed and the kinematics options; expanded into
   points and runs. The format is documented in rheo-sweep(1). */
#ifndef LR_SWEEPFILE_H
#define LR_SWEEPFILE_H

#include "base/error.h"
#include "kin/analysis.h"
#include "model/params.h"

#define LR_SWEEP_MAXKEYS 16   /* varied or fixed keys */
#define LR_SWEEP_MAXVALUES 256 /* values of one varied key */

typedef struct {
  char key[64];
  int nvalues;
  char values[LR_SWEEP_MAXVALUES][32]; /* as text, applied with lr_paramfile_set_key */
} lr_sweep_axis;

typedef struct {
  char path[4096];  /* the sweep file */
  char base[4096];  /* the base parameter file, relative to the working directory; "" for the
                       built-in defaults */
  lr_params base_params; /* the base file's values over the defaults, read once */
  int zip;          /* 0: every combination of the axes (the last varies fastest); 1: the k-th
                       values of every axis together */
  int replicates;
  unsigned long seed;
  int naxes, nfixed;
  lr_sweep_axis axis[LR_SWEEP_MAXKEYS];
  char fixed_key[LR_SWEEP_MAXKEYS][64], fixed_value[LR_SWEEP_MAXKEYS][64]; /* [set] */
  lr_analysis_options kin; /* window, sigma, cut-off, intercept, frame_links ([kinematics]) */
  int npoints;
  int reanalyse; /* 1: a finished run analysed with other kinematics is analysed again, its
                    simulation kept (rheo-sweep --reanalyse); 0: that is an error */
} lr_sweep;

/* Reads and checks a sweep file; errors are "FILE:LINE: ...". The base file is read too, so a
   bad base is reported here. */
int lr_sweep_read(const char *path, lr_sweep *sw, lr_error *err);

/* Adds (or replaces) a fixed value as [set] would, from the command line: a key that the sweep
   varies is an error, as is an unknown key or a bad value ("key 'K': ..."). */
int lr_sweep_set(lr_sweep *sw, const char *key, const char *value, lr_error *err);

/* Total runs: points x replicates. Run r is point r / replicates, replicate r % replicates. */
int lr_sweep_nruns(const lr_sweep *sw);

/* The value index of each axis at point k (idx[naxes]). */
void lr_sweep_point_index(const lr_sweep *sw, int point, int *idx);

/* The parameters of a point: the base file's (as read by lr_sweep_read), then [set], then the
   point's values. An impossible point (r_in above r_out, ...) fails with the reason; p then
   holds the values. */
int lr_sweep_point_params(const lr_sweep *sw, int point, lr_params *p, lr_error *err);

/* The seed of run r: the base seed plus r. */
unsigned long lr_sweep_seed(const lr_sweep *sw, int run);

/* The run's id, "p<point>-r<replicate>" with three digits each. */
void lr_sweep_run_id(const lr_sweep *sw, int run, char *buf, size_t len);

#endif
