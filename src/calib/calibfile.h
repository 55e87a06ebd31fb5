/* Calibration files of rheo-calibrate: the single-ring table of step 1 and the simulation
   settings ([calibration]), the parameters to search with their bounds ([parameters]), the
   double-ring targets with their sd and n ([targets]) and the runs' health limits ([limits]).
   The format is in rheo-calibrate(1). */
#ifndef LR_CALIBFILE_H
#define LR_CALIBFILE_H

#include "base/error.h"

#define LR_CALIB_MAXPARAMS 8
#define LR_CALIB_MAXTARGETS 16
#define LR_CALIB_MAXLIMITS 8

/* A target quantity: an ensemble statistic of the simulated double rings. */
typedef enum {
  LR_TARGET_MEAN,  /* mean of a summary column over the stable runs of a mode (or of all) */
  LR_TARGET_SHARE  /* the share of ODR among the stable runs */
} lr_target_kind;

typedef struct {
  char name[48];    /* as in the file: v_mean, v_mean_ODR, tau_min_SDR, elongation, frac_ODR, ... */
  lr_target_kind kind;
  char column[32];  /* the summary column (LR_TARGET_MEAN) */
  char mode[16];    /* "ODR", "SDR" or "" (every stable run; for single rings every run) */
  double mean, sd, n;
} lr_target;

typedef struct {
  char key[64];
  double low, high, start;
} lr_calib_param;

/* A health limit: the median over an ensemble's runs of a summary column (or dt_lambda) above
   max, or with runs_share > 0 more than that share of its finished runs above max, or with
   column "failed" more than max of its runs not finished, makes the candidate infeasible. */
typedef struct {
  char column[32];
  double max;
  double runs_share; /* COLUMN = MAX, SHARE; 0: the median form */
  int share;         /* 1: "failed", a share of the runs, not a median */
} lr_calib_limit;

typedef struct {
  char path[4096];
  char single_ring[4096]; /* "" when not given: v_a and mu_a stay the base set's */
  char base[4096];        /* "" for the built-in defaults */
  int replicates;         /* per evaluation (default 8) */
  double t_end_h;         /* default 48 */
  unsigned long seed;     /* the same seeds for every candidate (common random numbers); 1 */
  int evaluations;        /* the search's budget of ensembles (default 30) */
  int nparams, ntargets, nlimits;
  lr_calib_param param[LR_CALIB_MAXPARAMS];
  lr_target target[LR_CALIB_MAXTARGETS];
  lr_calib_limit limit[LR_CALIB_MAXLIMITS];
} lr_calibration;

/* Reads and checks path; errors "FILE:LINE: key 'K': ...". */
int lr_calibration_read(const char *path, lr_calibration *c, lr_error *err);

#endif
