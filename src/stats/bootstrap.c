/* Nonparametric bootstrap: seeded resampling, jackknife acceleration, interval construction. */
#include "stats/bootstrap.h"

#include "stats/describe.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_rng.h>
#include <gsl/gsl_sort.h>
#include <math.h>
#include <stdlib.h>

const char *lr_boot_stat_name(lr_boot_stat s)
{
  static const char *names[] = {"mean", "median", "sd", "diff"};
  return names[s];
}

const char *lr_boot_method_name(lr_boot_method m)
{
  static const char *names[] = {"percentile", "basic", "bca"};
  return names[m];
}

/* The statistic of one sample; scratch has room for n values (the median sorts it). */
static double stat1(lr_boot_stat stat, const double *x, size_t n, double *scratch)
{
  switch (stat) {
  case LR_BOOT_MEDIAN:
    for (size_t i = 0; i < n; i++)
      scratch[i] = x[i];
    return lr_describe_median_inplace(scratch, n);
  case LR_BOOT_SD: return lr_describe_sd(x, n);
  default: return lr_describe_mean(x, n);
  }
}

static double stat_of(lr_boot_stat stat, const double *x, size_t nx, const double *y, size_t ny,
                      double *scratch)
{
  if (stat == LR_BOOT_DIFF)
    return lr_describe_mean(x, nx) - lr_describe_mean(y, ny);
  return stat1(stat, x, nx, scratch);
}

double lr_boot_quantile(const double *t, size_t R, double alpha)
{
  /* boot:::norm.inter: rk = (R + 1) alpha, k = trunc(rk); an integer rk (to rounding) picks
     the order statistic, the extremes are clamped, otherwise interpolate in Phi^-1. */
  double rr = (double)R, rk = (rr + 1) * alpha, k = round(rk);
  int integer = fabs(rk - k) <= 1e-9 * (rk > 1 ? rk : 1);
  if (!integer)
    k = floor(rk);
  if (k < 1)
    return t[0];
  if (k >= rr)
    return t[R - 1];
  size_t i = (size_t)k - 1;
  if (integer)
    return t[i];
  double tk = gsl_cdf_ugaussian_Pinv(k / (rr + 1));
  double tk1 = gsl_cdf_ugaussian_Pinv((k + 1) / (rr + 1));
  double ta = gsl_cdf_ugaussian_Pinv(alpha);
  return t[i] + (ta - tk) / (tk1 - tk) * (t[i + 1] - t[i]);
}

double lr_boot_accel(const double *jack, size_t n)
{
  double m = lr_describe_mean(jack, n), s2 = 0, s3 = 0;
  for (size_t i = 0; i < n; i++) {
    double L = m - jack[i];
    s2 += L * L;
    s3 += L * L * L;
  }
  return s2 > 0 ? s3 / (6 * pow(s2, 1.5)) : 0;
}

int lr_boot_interval(const double *t, size_t R, lr_boot_method method, double level, double accel,
                     lr_boot_result *r, lr_error *err)
{
  if (!(level > 0 && level < 1))
    return lr_error_set(err, LR_EINVAL, "confidence level %g is not in (0, 1)", level);
  double lo = (1 - level) / 2, hi = 1 - lo, t0 = r->estimate;
  r->z0 = 0;
  r->accel = 0;
  if (method == LR_BOOT_BCA) {
    /* z0 = Phi^-1(#{t* < t0} / R); alpha' = Phi(z0 + (z0 + z_alpha) / (1 - a (z0 + z_alpha))). */
    size_t below = 0;
    for (size_t i = 0; i < R; i++)
      below += t[i] < t0;
    if (below == 0 || below == R)
      return lr_error_set(err, LR_ENUM,
                          "BCa: the estimate lies outside all %zu replicates (the percentile method still applies)",
                          R);
    double z0 = gsl_cdf_ugaussian_Pinv((double)below / (double)R);
    double za = gsl_cdf_ugaussian_Pinv(lo), zb = gsl_cdf_ugaussian_Pinv(hi);
    lo = gsl_cdf_ugaussian_P(z0 + (z0 + za) / (1 - accel * (z0 + za)));
    hi = gsl_cdf_ugaussian_P(z0 + (z0 + zb) / (1 - accel * (z0 + zb)));
    r->z0 = z0;
    r->accel = accel;
  }
  double qlo = lr_boot_quantile(t, R, lo), qhi = lr_boot_quantile(t, R, hi);
  if (method == LR_BOOT_BASIC) {
    /* Basic (reverse percentile): 2 t0 - q_{1-alpha/2}, 2 t0 - q_{alpha/2}. */
    r->ci_low = 2 * t0 - qhi;
    r->ci_high = 2 * t0 - qlo;
  } else {
    r->ci_low = qlo;
    r->ci_high = qhi;
  }
  return LR_OK;
}

/* Jackknife values for BCa: each observation left out of its own group in turn. */
static double *jackknife(const double *x, size_t nx, const double *y, size_t ny, lr_boot_stat stat,
                         double *buf, double *scratch)
{
  size_t n = nx + ny;
  double *jack = malloc(n * sizeof *jack);
  if (!jack)
    return NULL;
  for (size_t i = 0; i < n; i++) {
    const double *src = i < nx ? x : y;
    size_t ns = i < nx ? nx : ny, skip = i < nx ? i : i - nx, m = 0;
    for (size_t j = 0; j < ns; j++)
      if (j != skip)
        buf[m++] = src[j];
    if (stat == LR_BOOT_DIFF)
      jack[i] = i < nx ? lr_describe_mean(buf, m) - lr_describe_mean(y, ny)
                       : lr_describe_mean(x, nx) - lr_describe_mean(buf, m);
    else
      jack[i] = stat1(stat, buf, m, scratch);
  }
  return jack;
}

int lr_bootstrap(const double *x, size_t nx, const double *y, size_t ny, lr_boot_stat stat,
                 lr_boot_method method, double level, size_t reps, unsigned long seed,
                 lr_boot_result *r, lr_error *err)
{
  size_t need = stat == LR_BOOT_SD || method == LR_BOOT_BCA ? 3 : 2;
  if (nx < need || (stat == LR_BOOT_DIFF && ny < need))
    return lr_error_set(err, LR_EINVAL, "the bootstrap of %s with %s needs at least %zu values per group",
                        lr_boot_stat_name(stat), lr_boot_method_name(method), need);
  if (reps < 10)
    return lr_error_set(err, LR_EINVAL, "too few resamples (%zu): use at least 10", reps);
  size_t nmax = nx > ny ? nx : ny;
  double *t = malloc(reps * sizeof *t);
  double *bx = malloc(3 * nmax * sizeof *bx);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  double *jack = NULL;
  int status = LR_OK;
  if (!t || !bx || !rng) {
    status = lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  double *by = bx + nmax, *scratch = by + nmax;
  gsl_rng_set(rng, seed);
  r->estimate = stat_of(stat, x, nx, y, ny, scratch);
  for (size_t b = 0; b < reps; b++) {
    for (size_t i = 0; i < nx; i++)
      bx[i] = x[gsl_rng_uniform_int(rng, nx)];
    if (stat == LR_BOOT_DIFF)
      for (size_t i = 0; i < ny; i++)
        by[i] = y[gsl_rng_uniform_int(rng, ny)];
    t[b] = stat_of(stat, bx, nx, by, ny, scratch);
  }
  gsl_sort(t, 1, reps);
  double accel = 0;
  if (method == LR_BOOT_BCA) {
    size_t n = nx + (stat == LR_BOOT_DIFF ? ny : 0);
    jack = jackknife(x, nx, y, stat == LR_BOOT_DIFF ? ny : 0, stat, bx, scratch);
    if (!jack) {
      status = lr_error_set(err, LR_ENOMEM, "out of memory");
      goto done;
    }
    accel = lr_boot_accel(jack, n);
  }
  status = lr_boot_interval(t, reps, method, level, accel, r, err);
done:
  free(jack);
  gsl_rng_free(rng);
  free(bx);
  free(t);
  return status;
}
