/* A sweep's tables: summary.tsv (one row per run) and points.tsv (one row per point: mode
   counts and fractions with their sd and Wilson interval; mean, sd and n of velocity, tau,
   R^2 and elongation overall and per mode), and commands.sh (each run's rheo-sim and rheo-kin
   command). Each is written whole or not at all. */
#ifndef LR_SWEEPTABLE_H
#define LR_SWEEPTABLE_H

#include "sweep/sweeprun.h"

/* res holds lr_sweep_nruns results, in run order. */
int lr_sweep_write_summary(const lr_sweep *sw, const lr_sweep_result *res, const char *path, lr_error *err);
int lr_sweep_write_points(const lr_sweep *sw, const lr_sweep_result *res, const char *path, lr_error *err);
int lr_sweep_write_commands(const lr_sweep *sw, const char *dir, const char *path, lr_error *err);

#endif
