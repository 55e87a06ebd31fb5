/* Bounded nonlinear least squares with honest uncertainty: NLopt BOBYQA from several starts,
   Jacobian standard errors, Wald, profile-likelihood and bootstrap intervals, curve bands. */
#ifndef LR_NLS_H
#define LR_NLS_H

#include "base/error.h"

#include <stddef.h>

#define LR_NLS_MAXP 8

/* A model y = f(theta; x, group); grad (may be NULL) receives df/dtheta. */
typedef struct {
  size_t np;
  const char *const *names;
  double (*f)(const double *theta, double x, int group, double *grad, const void *ctx);
  const void *ctx;
} lr_nls_model;

/* n points (x_i, y_i) with optional sd sigma_i (NULL: unknown, estimated from the residuals)
   and optional group labels (NULL: all 0). */
typedef struct {
  size_t n;
  const double *x, *y, *sigma;
  const int *group;
} lr_nls_data;

typedef struct {
  size_t np, n;
  double theta[LR_NLS_MAXP];
  double se[LR_NLS_MAXP];
  double cov[LR_NLS_MAXP * LR_NLS_MAXP];
  double rss;   /* sum of (weighted) squared residuals */
  double dof;   /* n - np */
  double scale; /* residual variance used for the covariance: rss/dof, or 1 with sigma */
  int at_bound[LR_NLS_MAXP];
  int nlopt_status; /* the best start's nlopt_result */
  int evaluations;
} lr_nls_fit;

/* Minimises sum w_i (y_i - f_i)^2 (w_i = 1/sigma_i^2, or 1) over lower <= theta <= upper with
   NLopt's LN_BOBYQA (derivative-free quadratic models, native bounds; xtol_rel 1e-12) from each
   of nstarts starting points (np values each), keeps the best, clamps it to the bounds, and
   fills the covariance scale * (J^T W J)^-1 from the analytic Jacobian. Needs n > np. */
int lr_nls_fit_run(const lr_nls_model *m, const lr_nls_data *d, const double *lower,
                   const double *upper, const double *starts, size_t nstarts, lr_nls_fit *out,
                   lr_error *err);

/* The quantile that bounds the intervals at `level`: Student's t with dof degrees of freedom
   when sigma is estimated, the normal quantile when sigma is given. */
double lr_nls_quantile(const lr_nls_fit *fit, int sigma_known, double level);

/* Wald interval theta_j +- q se_j. */
void lr_nls_wald(const lr_nls_fit *fit, size_t j, double q, double *lo, double *hi);

/* Profile-likelihood interval of theta_j: where (S_j(c) - S_min) / scale = q^2, S_j the residual
   sum minimised over the other parameters (as R's confint for nls). A side that does not reach
   the cut-off within the bounds is returned as -inf / +inf: the data do not bound it. */
int lr_nls_profile(const lr_nls_model *m, const lr_nls_data *d, const double *lower,
                   const double *upper, const lr_nls_fit *fit, size_t j, double q, double *lo,
                   double *hi, lr_error *err);

/* Case-resampling bootstrap (within groups) with percentile intervals for every parameter;
   lo and hi hold np values. Resamples whose fit fails are skipped and counted in *failed. */
int lr_nls_bootstrap(const lr_nls_model *m, const lr_nls_data *d, const double *lower,
                     const double *upper, const lr_nls_fit *fit, double level, size_t reps,
                     unsigned long seed, double *lo, double *hi, size_t *failed, lr_error *err);

/* The fitted curve at x with its confidence band fit +- q sqrt(g^T Sigma g) and the prediction
   band fit +- q sqrt(g^T Sigma g + scale). */
void lr_nls_band(const lr_nls_model *m, const lr_nls_fit *fit, double x, int group, double q,
                 double *y, double *lo, double *hi, double *pred_lo, double *pred_hi);

#endif
