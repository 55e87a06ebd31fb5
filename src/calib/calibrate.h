/* The paper's two-step calibration: step 1 fits v_a and mu_a to a single-ring table; step 2
   searches the named parameters (bounded, derivative-free: NLopt's COBYLA) for the double-ring
   ensemble closest to the targets, every candidate simulated with the same seeds (common random
   numbers) through the sweep library, the distance sum_k z_k^2 with z_k = (sim - target) / se_k
   and se_k^2 = sd_target^2 / n_target + sd_sim^2 / n_sim, plus 1e4 value / max for each health
   limit (the median over the runs of a summary column such as the T1 count, or the share of
   failed runs) that is past. */
#ifndef LR_CALIBRATE_H
#define LR_CALIBRATE_H

#include "calib/calibfile.h"
#include "fit/ringdata.h"
#include "model/params.h"
#include "sweep/sweeprun.h"

#include <stdio.h>

/* An ensemble against one target. */
typedef struct {
  double mean, sd, n; /* the simulated statistic (a share's sd is sqrt(f (1 - f) / n)) */
  double z;           /* (mean - target) / se; NaN when the ensemble lacks it */
  double p;           /* Welch's t-test from the two summaries; Fisher's exact test for a share */
} lr_target_result;

typedef struct {
  lr_calibration cal;
  lr_params base;          /* the base set, with step 1's v_a and mu_a */
  int fitted;              /* step 1 ran */
  lr_ring_points rings;
  lr_ringfit fit;
  char dir[4096];
  int jobs;
  const char *version;
  int quiet;
  int nevals;              /* ensembles simulated so far */
  int nsearch;             /* of them, the search's */
  double best_distance, best[LR_CALIB_MAXPARAMS];
  lr_target_result best_result[LR_CALIB_MAXTARGETS];
  double best_limit_value[LR_CALIB_MAXLIMITS]; /* the best ensemble's value of each limit */
  FILE *history;           /* DIR/history.tsv, one row per evaluation */
  lr_error error;          /* a failed evaluation stops the search with this */
  void *search;            /* the running search (an nlopt_opt), for that stop */
} lr_calibrator;

/* Reads the calibration file and the base set, runs step 1 when there is a single-ring table.
   Errors name the file, line and key. */
int lr_calibrate_prepare(const char *path, const char *dir, int jobs, const char *version, int quiet,
                         lr_calibrator *k, lr_error *err);

/* One candidate (values of the searched keys) with seeds from seed on: its ensemble in
   DIR/evals/eNNN (a sweep file beside it) and its distance to the targets, plus a penalty for
   each limit whose value over the runs is past it (limit_values has room for every limit); res
   has room for every target. */
int lr_calibrate_evaluate(lr_calibrator *k, const double *x, unsigned long seed, double *distance,
                          lr_target_result *res, double *limit_values, lr_error *err);

/* "share" for the failed-runs limit, "past" for a share of runs past a column's max, "median"
   for a column's median (history.tsv's column prefix). */
const char *lr_calib_limit_label(const lr_calib_limit *l);

/* What the limit's value may not pass: its share (runs_share or failed) or the median's max. */
double lr_calib_limit_bound(const lr_calib_limit *l);

/* "n_t1 <= 5000", or "n_t1 <= 5000 in all but 0.125 of the runs", in buf. */
void lr_calib_limit_describe(const lr_calib_limit *l, char *buf, size_t len);

/* Step 2: the search within the file's evaluation budget; the best in k->best. */
int lr_calibrate_search(lr_calibrator *k, lr_error *err);

/* Writes DIR/best.ini (every key of the best set), DIR/targets.tsv (target against the best
   ensemble: z, p and a verdict) and DIR/neighbours.tsv (the distance at best +- 10% of each
   range, how sharply the targets pin each parameter, and at the best with the next block of
   seeds, how far chance alone moves it). */
int lr_calibrate_report(lr_calibrator *k, lr_error *err);

void lr_calibrate_free(lr_calibrator *k);

#endif
