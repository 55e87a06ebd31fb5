/* rheo-pipeline's steps for a new mutant: check every input and fit its single rings (before
   anything is simulated), write the simulated set and the two sweeps (the mutant, and its base
   set with the same seeds), and compare the ensembles with each other and with the measured
   double rings. */
#ifndef LR_PIPELINE_H
#define LR_PIPELINE_H

#include "fit/ringdata.h"
#include "model/params.h"
#include "pipeline/mutantfile.h"
#include "report/comparison.h"
#include "sweep/sweeprun.h"

/* Measured double rings: one row per ring pair (NaN where the table says NA). */
typedef struct {
  size_t n;
  char (*mode)[16];
  double *v, *tau, *elongation;
} lr_measured_rings;

typedef struct {
  lr_mutant m;
  lr_params base;           /* the base set (or the defaults) */
  lr_params mutant;         /* the base set with the fitted v_a and mu_a */
  lr_ring_points rings;     /* the single-ring table */
  lr_ringfit_options fit_options;
  lr_ringfit fit;           /* V1: v_a, mu_a */
  lr_measured_rings measured; /* n = 0 without a double_ring table */
} lr_pipeline;

/* Reads the mutant file, its base set, its single-ring table (columns r_in_um, r_out_um,
   v_um_per_h) and its measured double rings (mode, v_um_per_h, tau_min, elongation), and fits
   V1 at the 80% level (profile intervals). Errors name the file, line and column. */
int lr_pipeline_prepare(const char *mutant_path, lr_pipeline *pl, lr_error *err);

void lr_pipeline_free(lr_pipeline *pl);

/* Writes DIR/fit.tsv (as rheo-fit v1), DIR/fit-band.tsv, DIR/mutant.ini (every key of the
   simulated set), and the sweep files DIR/sweep-mutant.ini and DIR/sweep-base.ini, whose
   output directories are DIR/mutant and DIR/base. */
int lr_pipeline_write_inputs(const lr_pipeline *pl, const char *dir, lr_error *err);

/* The comparison rows (room for LR_PIPELINE_MAXROWS): velocity, tau, R^2, elongation (Welch,
   over the runs of a stable mode) and the ODR share among them (Fisher), mutant against base;
   then velocity, tau, elongation and the ODR share of the mutant's simulations against its
   measured rings when given. p adjusted by Holm over the table. Returns the row count. */
#define LR_PIPELINE_MAXROWS 16
int lr_pipeline_compare(const lr_pipeline *pl, const lr_sweep_result *mutant, int nmutant,
                        const lr_sweep_result *base, int nbase, lr_comparison *rows, lr_error *err);

#endif
