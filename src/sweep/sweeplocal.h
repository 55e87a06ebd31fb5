/* Running a sweep on this machine: its unfinished runs, several at once, each in a child
   process (a run that dies is recorded as failed and the others go on), then its tables. */
#ifndef LR_SWEEPLOCAL_H
#define LR_SWEEPLOCAL_H

#include "sweep/sweeprun.h"

/* Called after each run: ok is 1 when it succeeded, 0 when it failed (recorded on disk). */
typedef void (*lr_sweep_on_finished)(int run, int ok, void *user);

/* What is on disk for the runs of shard k of n (1/1: every run): res[r] for each, the runs
   still to do in todo (room for every run), their count in *ntodo, the runs of the shard in
   *nmine and the recorded failures among the finished ones in *nfailed. An error is a run file
   of other parameters (lr_sweep_run_state). */
int lr_sweep_pending(const lr_sweep *sw, const char *dir, int k, int n, lr_sweep_result *res, int *todo,
                     int *ntodo, int *nmine, int *nfailed, lr_error *err);

/* Runs todo[0..n-1], at most jobs at once; on_finished (may be NULL) is called in this process.
   An error is a run that could not write its files, or a fork that failed; the runs that
   finished are kept. */
int lr_sweep_run_local(const lr_sweep *sw, const char *dir, const int *todo, int n, int jobs,
                       const char *version, lr_sweep_on_finished on_finished, void *user, lr_error *err);

/* Reads every run's state back and writes DIR/summary.tsv and DIR/points.tsv; *nfailed counts
   the failed runs. An error is a run without a finished file or a table that cannot be
   written. */
int lr_sweep_write_tables(const lr_sweep *sw, const char *dir, lr_sweep_result *res, int *nfailed, lr_error *err);

/* The whole sweep in this process's machine: DIR/runs, DIR/commands.sh, the runs not yet done
   (jobs at once) and the tables. res has room for every run; *nfailed as above. */
int lr_sweep_execute(const lr_sweep *sw, const char *dir, int jobs, const char *version,
                     lr_sweep_on_finished on_finished, void *user, lr_sweep_result *res, int *nfailed,
                     lr_error *err);

#endif
