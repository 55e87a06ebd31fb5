/* Bounded nonlinear least squares (NLopt BOBYQA) with Jacobian, profile and bootstrap errors. */
#include "fit/nls.h"

#include "stats/bootstrap.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <math.h>
#include <nlopt.h>
#include <stdlib.h>
#include <string.h>

/* The objective over the free parameters: all of them, or all but `fixed` held at fixval. */
typedef struct {
  const lr_nls_model *m;
  const lr_nls_data *d;
  int fixed;
  double fixval;
  int evals;
} objective_ctx;

static double weight(const lr_nls_data *d, size_t i)
{
  return d->sigma ? 1 / (d->sigma[i] * d->sigma[i]) : 1;
}

static int group_of(const lr_nls_data *d, size_t i) { return d->group ? d->group[i] : 0; }

static double residual_sum(const lr_nls_model *m, const lr_nls_data *d, const double *theta)
{
  double s = 0;
  for (size_t i = 0; i < d->n; i++) {
    double e = d->y[i] - m->f(theta, d->x[i], group_of(d, i), NULL, m->ctx);
    s += weight(d, i) * e * e;
  }
  return s;
}

static void expand(const objective_ctx *c, const double *free, double *theta)
{
  for (size_t k = 0, f = 0; k < c->m->np; k++)
    theta[k] = (int)k == c->fixed ? c->fixval : free[f++];
}

static double objective(unsigned n, const double *x, double *grad, void *p)
{
  objective_ctx *c = p;
  double theta[LR_NLS_MAXP];
  (void)n;
  (void)grad; /* BOBYQA is derivative-free */
  expand(c, x, theta);
  c->evals++;
  double s = residual_sum(c->m, c->d, theta);
  return isfinite(s) ? s : HUGE_VAL;
}

/* Minimises over dim free parameters from x (updated in place); returns the nlopt_result. */
static int minimise(objective_ctx *c, unsigned dim, double *x, const double *lb, const double *ub,
                    double *fmin)
{
  if (dim == 0) {
    *fmin = objective(0, x, NULL, c);
    return NLOPT_SUCCESS;
  }
  nlopt_opt opt = nlopt_create(NLOPT_LN_BOBYQA, dim);
  if (!opt)
    return NLOPT_OUT_OF_MEMORY;
  double step[LR_NLS_MAXP];
  for (unsigned k = 0; k < dim; k++) {
    x[k] = x[k] < lb[k] ? lb[k] : x[k] > ub[k] ? ub[k] : x[k];
    double s = 0.1 * fabs(x[k]) + 1e-8, room = (ub[k] - lb[k]) / 4;
    step[k] = s < room ? s : room;
  }
  nlopt_set_lower_bounds(opt, lb);
  nlopt_set_upper_bounds(opt, ub);
  nlopt_set_min_objective(opt, objective, c);
  nlopt_set_xtol_rel(opt, 1e-12);
  nlopt_set_ftol_abs(opt, 0);
  nlopt_set_maxeval(opt, 20000);
  nlopt_set_initial_step(opt, step);
  int st = nlopt_optimize(opt, x, fmin);
  nlopt_destroy(opt);
  for (unsigned k = 0; k < dim; k++) /* BOBYQA may step a hair outside: clamp */
    x[k] = x[k] < lb[k] ? lb[k] : x[k] > ub[k] ? ub[k] : x[k];
  *fmin = objective(dim, x, NULL, c);
  c->evals--;
  return st;
}

/* Fills cov, se from the Jacobian at theta: cov = scale (J^T W J)^-1 (inf when singular). */
static int covariance(const lr_nls_model *m, const lr_nls_data *d, lr_nls_fit *fit)
{
  size_t p = fit->np;
  gsl_matrix *a = gsl_matrix_calloc(p, p);
  double g[LR_NLS_MAXP];
  for (size_t i = 0; i < d->n; i++) {
    m->f(fit->theta, d->x[i], group_of(d, i), g, m->ctx);
    double w = weight(d, i);
    for (size_t j = 0; j < p; j++)
      for (size_t k = 0; k < p; k++)
        *gsl_matrix_ptr(a, j, k) += w * g[j] * g[k];
  }
  if (!a)
    return LR_ENOMEM;
  /* a singular matrix is an answer here, not an error: GSL's handler would abort */
  gsl_error_handler_t *handler = gsl_set_error_handler_off();
  int singular = gsl_linalg_cholesky_decomp1(a) != 0;
  if (!singular)
    singular = gsl_linalg_cholesky_invert(a) != 0;
  gsl_set_error_handler(handler);
  for (size_t j = 0; j < p; j++) {
    for (size_t k = 0; k < p; k++)
      fit->cov[j * p + k] = singular ? INFINITY : fit->scale * gsl_matrix_get(a, j, k);
    fit->se[j] = sqrt(fit->cov[j * p + j]);
  }
  gsl_matrix_free(a);
  return LR_OK;
}

static int check_data(const lr_nls_model *m, const lr_nls_data *d, lr_error *err)
{
  if (m->np == 0 || m->np > LR_NLS_MAXP)
    return lr_error_set(err, LR_EINVAL, "a model needs 1 to %d parameters", LR_NLS_MAXP);
  if (d->n <= m->np)
    return lr_error_set(err, LR_EINVAL, "%zu points for %zu parameters: a fit needs more points than parameters",
                        d->n, m->np);
  for (size_t i = 0; i < d->n; i++)
    if (!isfinite(d->x[i]) || !isfinite(d->y[i]) ||
        (d->sigma && !(d->sigma[i] > 0 && isfinite(d->sigma[i]))))
      return lr_error_set(err, LR_EINVAL, "point %zu is not finite (or its sigma is not > 0)", i + 1);
  return LR_OK;
}

int lr_nls_fit_run(const lr_nls_model *m, const lr_nls_data *d, const double *lower,
                   const double *upper, const double *starts, size_t nstarts, lr_nls_fit *out,
                   lr_error *err)
{
  if (check_data(m, d, err))
    return LR_EINVAL;
  size_t p = m->np;
  objective_ctx c = {m, d, -1, 0, 0};
  double best = INFINITY;
  int best_status = NLOPT_FAILURE;
  memset(out, 0, sizeof *out);
  for (size_t s = 0; s < nstarts; s++) {
    double x[LR_NLS_MAXP], f;
    memcpy(x, starts + s * p, p * sizeof *x);
    int st = minimise(&c, (unsigned)p, x, lower, upper, &f);
    if (st > 0 && f < best) {
      best = f;
      best_status = st;
      memcpy(out->theta, x, p * sizeof *x);
    }
  }
  if (!isfinite(best))
    return lr_error_set(err, LR_ENUM, "the fit did not converge from any of %zu starts", nstarts);
  out->np = p;
  out->n = d->n;
  out->rss = best;
  out->dof = (double)(d->n - p);
  out->scale = d->sigma ? 1 : best / out->dof;
  out->nlopt_status = best_status;
  out->evaluations = c.evals;
  for (size_t k = 0; k < p; k++) {
    double tol = 1e-9 * (fabs(upper[k]) + fabs(lower[k]) + 1);
    out->at_bound[k] = out->theta[k] - lower[k] < tol || upper[k] - out->theta[k] < tol;
  }
  if (covariance(m, d, out))
    return lr_error_set(err, LR_ENOMEM, "out of memory for the covariance");
  return LR_OK;
}

double lr_nls_quantile(const lr_nls_fit *fit, int sigma_known, double level)
{
  double a = 0.5 + level / 2;
  return sigma_known ? gsl_cdf_ugaussian_Pinv(a) : gsl_cdf_tdist_Pinv(a, fit->dof);
}

void lr_nls_wald(const lr_nls_fit *fit, size_t j, double q, double *lo, double *hi)
{
  *lo = fit->theta[j] - q * fit->se[j];
  *hi = fit->theta[j] + q * fit->se[j];
}

/* Profile excess: (S_j(c) - S_min) / scale - q^2, re-optimising the other parameters from *warm. */
typedef struct {
  const lr_nls_model *m;
  const lr_nls_data *d;
  const double *lower, *upper;
  const lr_nls_fit *fit;
  size_t j;
  double q;
  double warm[LR_NLS_MAXP];
} profile_ctx;

static double profile_excess(profile_ctx *pc, double value)
{
  objective_ctx c = {pc->m, pc->d, (int)pc->j, value, 0};
  double lb[LR_NLS_MAXP], ub[LR_NLS_MAXP], f;
  size_t dim = 0;
  for (size_t k = 0; k < pc->m->np; k++)
    if (k != pc->j) {
      lb[dim] = pc->lower[k];
      ub[dim] = pc->upper[k];
      dim++;
    }
  minimise(&c, (unsigned)dim, pc->warm, lb, ub, &f);
  return (f - pc->fit->rss) / pc->fit->scale - pc->q * pc->q;
}

/* Walks from the estimate towards `limit` until the excess turns positive, then bisects. */
static double profile_side(profile_ctx *pc, double limit)
{
  double t0 = pc->fit->theta[pc->j], dir = limit > t0 ? 1 : -1;
  double step = isfinite(pc->fit->se[pc->j]) && pc->fit->se[pc->j] > 0 ? pc->fit->se[pc->j]
                                                                         : 0.1 * fabs(t0) + 1e-6;
  size_t f = 0;
  for (size_t k = 0; k < pc->m->np; k++)
    if (k != pc->j)
      pc->warm[f++] = pc->fit->theta[k];
  double inside = t0, outside = NAN;
  for (int it = 0; it < 200; it++) {
    double c = inside + dir * step;
    if (dir * (c - limit) >= 0)
      c = limit;
    if (profile_excess(pc, c) > 0) {
      outside = c;
      break;
    }
    inside = c;
    if (c == limit)
      return dir * INFINITY;
    step *= 2;
  }
  if (isnan(outside))
    return dir * INFINITY;
  for (int it = 0; it < 100 && fabs(outside - inside) > 1e-10 * (fabs(inside) + 1e-12); it++) {
    double mid = 0.5 * (inside + outside);
    if (profile_excess(pc, mid) > 0)
      outside = mid;
    else
      inside = mid;
  }
  return 0.5 * (inside + outside);
}

int lr_nls_profile(const lr_nls_model *m, const lr_nls_data *d, const double *lower,
                   const double *upper, const lr_nls_fit *fit, size_t j, double q, double *lo,
                   double *hi, lr_error *err)
{
  if (j >= m->np)
    return lr_error_set(err, LR_EINVAL, "no parameter %zu", j);
  profile_ctx pc = {m, d, lower, upper, fit, j, q, {0}};
  *lo = profile_side(&pc, lower[j]);
  *hi = profile_side(&pc, upper[j]);
  return LR_OK;
}

int lr_nls_bootstrap(const lr_nls_model *m, const lr_nls_data *d, const double *lower,
                     const double *upper, const lr_nls_fit *fit, double level, size_t reps,
                     unsigned long seed, double *lo, double *hi, size_t *failed, lr_error *err)
{
  size_t n = d->n, p = m->np;
  double *x = malloc(3 * n * sizeof *x), *t = malloc(reps * p * sizeof *t);
  int *g = malloc(2 * n * sizeof *g);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (!x || !t || !g || !rng) {
    free(x), free(t), free(g), gsl_rng_free(rng);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  double *y = x + n, *s = y + n;
  int *members = g + n; /* point indices ordered by group; point i's group is a block of it */
  size_t *first = malloc(2 * n * sizeof *first), *count = first ? first + n : NULL;
  if (!first) {
    free(x), free(t), free(g), gsl_rng_free(rng);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  size_t filled = 0;
  for (size_t i = 0; i < n; i++) {
    size_t k = 0;
    while (k < i && group_of(d, k) != group_of(d, i))
      k++;
    if (k < i) { /* same group as an earlier point: share its block */
      first[i] = first[k], count[i] = count[k];
      continue;
    }
    first[i] = filled;
    for (size_t j = i; j < n; j++)
      if (group_of(d, j) == group_of(d, i))
        members[filled++] = (int)j;
    count[i] = filled - first[i];
  }
  gsl_rng_set(rng, seed);
  size_t good = 0;
  *failed = 0;
  for (size_t b = 0; b < reps; b++) {
    /* resample within each group so that every group keeps its size */
    for (size_t i = 0; i < n; i++) {
      size_t pick = (size_t)members[first[i] + gsl_rng_uniform_int(rng, count[i])];
      x[i] = d->x[pick];
      y[i] = d->y[pick];
      s[i] = d->sigma ? d->sigma[pick] : 1;
      g[i] = group_of(d, pick);
    }
    lr_nls_data bd = {n, x, y, d->sigma ? s : NULL, g};
    lr_nls_fit bf;
    if (lr_nls_fit_run(m, &bd, lower, upper, fit->theta, 1, &bf, NULL)) {
      (*failed)++;
      continue;
    }
    for (size_t k = 0; k < p; k++)
      t[k * reps + good] = bf.theta[k];
    good++;
  }
  int st = LR_OK;
  if (good < 10)
    st = lr_error_set(err, LR_ENUM, "bootstrap: only %zu of %zu resamples could be fitted", good, reps);
  for (size_t k = 0; !st && k < p; k++) {
    double *tk = t + k * reps;
    gsl_sort(tk, 1, good);
    lo[k] = lr_boot_quantile(tk, good, (1 - level) / 2);
    hi[k] = lr_boot_quantile(tk, good, (1 + level) / 2);
  }
  free(x), free(t), free(g), free(first), gsl_rng_free(rng);
  return st;
}

void lr_nls_band(const lr_nls_model *m, const lr_nls_fit *fit, double x, int group, double q,
                 double *y, double *lo, double *hi, double *pred_lo, double *pred_hi)
{
  double g[LR_NLS_MAXP], var = 0;
  size_t p = fit->np;
  *y = m->f(fit->theta, x, group, g, m->ctx);
  for (size_t j = 0; j < p; j++)
    for (size_t k = 0; k < p; k++)
      var += g[j] * fit->cov[j * p + k] * g[k];
  double half = q * sqrt(var), phalf = q * sqrt(var + fit->scale);
  *lo = *y - half;
  *hi = *y + half;
  *pred_lo = *y - phalf;
  *pred_hi = *y + phalf;
}
