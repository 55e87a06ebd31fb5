/* Fits of the ring laws to velocity-radius data: V1 (v_a, mu_a) on single rings, V2 (B per
   flow mode) on double rings with v_a, mu_a fixed or fitted jointly with single-ring data. */
#ifndef LR_RINGFIT_H
#define LR_RINGFIT_H

#include "base/error.h"
#include "fit/nls.h"

#include <stddef.h>

typedef enum { LR_CI_WALD, LR_CI_PROFILE, LR_CI_BOOTSTRAP } lr_ci_method;

const char *lr_ringfit_ci_method_name(lr_ci_method m);

typedef struct {
  double level;         /* confidence level, e.g. 0.80 (the paper's bands) */
  lr_ci_method method;  /* interval reported in ci_low, ci_high */
  size_t reps;          /* bootstrap resamples */
  unsigned long seed;   /* bootstrap seed */
} lr_ringfit_options;

typedef struct {
  char name[40];
  double estimate, se, ci_low, ci_high;
  int identifiable; /* 0 when the profile likelihood does not bound it at the level */
  int at_bound;     /* the estimate sits on a search bound */
} lr_ringfit_param;

typedef struct {
  size_t np;
  lr_ringfit_param p[LR_NLS_MAXP];
  lr_nls_fit fit;
  lr_nls_model model; /* for bands; points into the result's own storage */
  size_t boot_failed;
  char warning[512]; /* "" or the identifiability message */
  /* model context and storage */
  double va, mua;   /* fixed activity of a V2 fit without --joint */
  int fits_activity; /* v_a, mu_a are theta[0], theta[1] (V1 and joint V2) */
  int sigma_known;
  int ngroups;
  char name_buf[LR_NLS_MAXP][40];
  const char *names[LR_NLS_MAXP];
} lr_ringfit;

/* Fits V1 to n points (r_i > 0 in um, v_i in um/h, optional sigma_i). */
int lr_ringfit_v1(const double *r, const double *v, const double *sigma, size_t n,
                  const lr_ringfit_options *o, lr_ringfit *out, lr_error *err);

/* Fits V2 to n double-ring points labelled group[i] in 0..ngroups-1 (names[g] the mode name).
   With single == NULL, v_a and mu_a are fixed at va, mua and one B per group is fitted;
   otherwise v_a, mu_a and the B's are fitted jointly with nsingle single-ring points (B = 1). */
int lr_ringfit_v2(const double *r, const double *v, const double *sigma, const int *group, size_t n,
                  const char *const *names, int ngroups, double va, double mua,
                  const double *single_r, const double *single_v, const double *single_sigma,
                  size_t nsingle, const lr_ringfit_options *o, lr_ringfit *out, lr_error *err);

/* The fitted curve and its confidence and prediction bands at radius r (group as in the fit;
   -1 is a single ring for V2 joint fits). */
void lr_ringfit_band(const lr_ringfit *f, double r, int group, double level, double *y, double *lo,
                     double *hi, double *pred_lo, double *pred_hi);

#endif
