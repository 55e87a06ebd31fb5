/* One run of a sweep, in this process: the simulation to DIR/runs/ID.h5 with its kinematics
   under /analysis, or its failure to DIR/runs/ID.failed; and the state of a run on disk, so a
   sweep started again redoes only what is not finished. */
#ifndef LR_SWEEPRUN_H
#define LR_SWEEPRUN_H

#include "kin/analysis.h"
#include "model/stiffness.h"
#include "sweep/sweepfile.h"

typedef struct {
  int ok;                /* 1: simulated and analysed */
  char error[LR_ERRLEN]; /* the failure ("" when ok) */
  char mode[16];         /* the summary's mode text; "-" after a failure */
  double summary[LR_ANALYSIS_NSUMMARY]; /* lr_analysis_summary (NaN after a failure) */
  double dt_lambda;      /* dt times the stiffest mode's rate at the end */
} lr_sweep_result;

/* 1 for a run that succeeded but ended past explicit Euler's limit (its step did not resolve
   the stiffest mode). */
static inline int lr_sweep_past_limit(const lr_sweep_result *r)
{
  return r->ok && r->dt_lambda > LR_EULER_LIMIT;
}

/* Runs run r: writes DIR/runs/ID.h5.part and renames it to ID.h5 once the run, its /numerics
   and its /analysis are whole, so ID.h5 is always a finished run; a run that fails (impossible
   parameters, a blow-up) leaves ID.failed, holding the error and the run's parameters, instead.
   Returns LR_OK in both cases (res says which), an error only when a file cannot be written. */
int lr_sweep_run_one(const lr_sweep *sw, const char *dir, int run, const char *version,
                     lr_sweep_result *res, lr_error *err);

/* Records a failure of run r that lr_sweep_run_one could not record (its process died). */
int lr_sweep_record_failure(const lr_sweep *sw, const char *dir, int run, const char *msg, lr_error *err);

enum { LR_SWEEP_TODO = 0, LR_SWEEP_DONE = 1 };

/* What is on disk for run r: LR_SWEEP_DONE with *res filled (a finished run or a recorded
   failure, with the sweep's parameters and seed), LR_SWEEP_TODO (nothing, or an incomplete,
   truncated or unreadable file), or -1 with err naming the file and the parameter when the
   file is of other parameters than the sweep's. */
int lr_sweep_run_state(const lr_sweep *sw, const char *dir, int run, lr_sweep_result *res, lr_error *err);

/* DIR/runs/ID plus suffix. */
void lr_sweep_run_path(const lr_sweep *sw, const char *dir, int run, const char *suffix, char *buf, size_t len);

#endif
