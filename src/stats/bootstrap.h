/* Nonparametric bootstrap confidence intervals: percentile, basic and BCa (jackknife
   acceleration), following Davison & Hinkley (1997) and R's boot package. */
#ifndef LR_BOOTSTRAP_H
#define LR_BOOTSTRAP_H

#include "base/error.h"

#include <stddef.h>

typedef enum { LR_BOOT_MEAN, LR_BOOT_MEDIAN, LR_BOOT_SD, LR_BOOT_DIFF } lr_boot_stat;
typedef enum { LR_BOOT_PERCENTILE, LR_BOOT_BASIC, LR_BOOT_BCA } lr_boot_method;

typedef struct {
  double estimate; /* the statistic on the data */
  double ci_low, ci_high;
  double z0, accel; /* BCa bias correction and acceleration (0 for the other methods) */
} lr_boot_result;

const char *lr_boot_stat_name(lr_boot_stat s);
const char *lr_boot_method_name(lr_boot_method m);

/* Bootstraps statistic `stat` of x (and, for DIFF = stat mean(x) - mean(y), of y, each group
   resampled on its own) with `reps` resamples from a GSL mt19937 generator seeded with `seed`.
   Same inputs and seed give the same bits. */
int lr_bootstrap(const double *x, size_t nx, const double *y, size_t ny, lr_boot_stat stat,
                 lr_boot_method method, double level, size_t reps, unsigned long seed,
                 lr_boot_result *r, lr_error *err);

/* Quantile of bootstrap replicates by R boot's norm.inter: the order statistic when
   (R + 1) alpha is an integer, otherwise interpolation on the normal quantile scale.
   sorted holds R replicates in increasing order. */
double lr_boot_quantile(const double *sorted, size_t R, double alpha);

/* BCa acceleration from jackknife values theta_(i), i < n:
   a = sum L^3 / (6 (sum L^2)^{3/2}), L_i = mean(theta_(.)) - theta_(i) (Efron 1987). */
double lr_boot_accel(const double *jack, size_t n);

/* The interval from sorted replicates, the estimate t0 and (BCa) the acceleration.
   Fills ci_low, ci_high and z0 of r; r->estimate must hold t0. */
int lr_boot_interval(const double *sorted, size_t R, lr_boot_method method, double level,
                     double accel, lr_boot_result *r, lr_error *err);

#endif
