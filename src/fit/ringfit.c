/* Fits of the ring laws V1 and V2 with Wald, profile and bootstrap intervals. */
#include "fit/ringfit.h"

#include "fit/ringlaw.h"
#include "stats/describe.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Search bounds: wide enough never to bind on real data (um/h, 1/h). */
#define VA_MIN 1e-3
#define VA_MAX 1e4
#define MUA_MIN 1e-4
#define MUA_MAX 1e3
#define B_MIN 1e-6
#define B_MAX 1.0

const char *lr_ringfit_ci_method_name(lr_ci_method m)
{
  static const char *names[] = {"wald", "profile", "bootstrap"};
  return names[m];
}

static double model_v1(const double *th, double x, int group, double *grad, const void *ctx)
{
  (void)group, (void)ctx;
  return lr_ringlaw_v1(x, th[0], th[1], grad);
}

/* V2 with v_a, mu_a fixed: theta = B per group. */
static double model_v2_fixed(const double *th, double x, int group, double *grad, const void *ctx)
{
  const lr_ringfit *f = ctx;
  double g[3];
  double v = lr_ringlaw_v2(x, f->va, f->mua, th[group], grad ? g : NULL);
  if (grad)
    for (int k = 0; k < f->ngroups; k++)
      grad[k] = k == group ? g[2] : 0;
  return v;
}

/* V2 joint: theta = (v_a, mu_a, B per group); group -1 is a single ring (B = 1). */
static double model_v2_joint(const double *th, double x, int group, double *grad, const void *ctx)
{
  const lr_ringfit *f = ctx;
  double g[3];
  double v = lr_ringlaw_v2(x, th[0], th[1], group < 0 ? 1 : th[2 + group], grad ? g : NULL);
  if (grad) {
    grad[0] = g[0];
    grad[1] = g[1];
    for (int k = 0; k < f->ngroups; k++)
      grad[2 + k] = k == group ? g[2] : 0;
  }
  return v;
}

static int check_points(const double *r, const double *v, const double *sigma, size_t n,
                        lr_error *err)
{
  for (size_t i = 0; i < n; i++) {
    if (!isfinite(r[i]) || !isfinite(v[i]))
      return lr_error_set(err, LR_EINVAL, "point %zu: radius and velocity must be finite", i + 1);
    if (!(r[i] > 0))
      return lr_error_set(err, LR_EINVAL, "point %zu: radius %g is not > 0", i + 1, r[i]);
    if (sigma && !(sigma[i] > 0 && isfinite(sigma[i])))
      return lr_error_set(err, LR_EINVAL, "point %zu: sigma %g is not > 0", i + 1, sigma[i]);
  }
  return LR_OK;
}

/* Fills the parameter rows: estimates, se, the chosen interval and identifiability from the
   profile likelihood (computed whatever the method, since only it can say "unbounded"). */
static int finish(lr_ringfit *out, const lr_nls_data *d, const double *lo, const double *hi,
                  const double *r, size_t nr, const lr_ringfit_options *o, lr_error *err)
{
  const lr_nls_fit *fit = &out->fit;
  double q = lr_nls_quantile(fit, d->sigma != NULL, o->level);
  double blo[LR_NLS_MAXP], bhi[LR_NLS_MAXP];
  if (o->method == LR_CI_BOOTSTRAP &&
      lr_nls_bootstrap(&out->model, d, lo, hi, fit, o->level, o->reps, o->seed, blo, bhi,
                       &out->boot_failed, err))
    return LR_ENUM;
  out->np = fit->np;
  out->warning[0] = '\0';
  for (size_t j = 0; j < fit->np; j++) {
    lr_ringfit_param *p = &out->p[j];
    double plo, phi;
    snprintf(p->name, sizeof p->name, "%s", out->model.names[j]);
    p->estimate = fit->theta[j];
    p->se = fit->se[j];
    p->at_bound = fit->at_bound[j];
    lr_nls_profile(&out->model, d, lo, hi, fit, j, q, &plo, &phi, NULL);
    p->identifiable = isfinite(plo) && isfinite(phi) && !p->at_bound;
    if (o->method == LR_CI_WALD)
      lr_nls_wald(fit, j, q, &p->ci_low, &p->ci_high);
    else if (o->method == LR_CI_PROFILE)
      p->ci_low = plo, p->ci_high = phi;
    else
      p->ci_low = blo[j], p->ci_high = bhi[j];
    if (!p->identifiable) {
      /* an unbounded side is reported as the parameter's domain limit: 0 or +inf */
      if (!isfinite(plo) || fit->theta[j] - lo[j] <= 1e-9 * (fabs(lo[j]) + 1))
        p->ci_low = 0;
      if (!isfinite(phi) || hi[j] - fit->theta[j] <= 1e-9 * (fabs(hi[j]) + 1))
        p->ci_high = INFINITY;
      if (!out->warning[0]) {
        double rmin = INFINITY, rmax = 0;
        for (size_t i = 0; i < nr; i++)
          rmin = r[i] < rmin ? r[i] : rmin, rmax = r[i] > rmax ? r[i] : rmax;
        double va = out->fits_activity ? fit->theta[0] : out->va;
        double mua = out->fits_activity ? fit->theta[1] : out->mua;
        double rc = va / mua;
        const char *why = rmin > rc   ? "all r >> v_a/mu_a"
                          : rmax < rc ? "all r << v_a/mu_a"
                                      : "the radii do not bound it";
        snprintf(out->warning, sizeof out->warning,
                 "%s is not identifiable from these radii (%s: r from %.3g to %.3g um, v_a/mu_a = %.3g um); "
                 "its %g%% interval is unbounded",
                 p->name, why, rmin, rmax, rc, 100 * o->level);
      }
    }
  }
  return LR_OK;
}

/* The median of x[0..n-1]; NaN when out of memory (no starting points follow). */
static double median_of(const double *x, size_t n)
{
  double *t = malloc(n * sizeof *t);
  if (!t)
    return NAN;
  memcpy(t, x, n * sizeof *t);
  double m = lr_describe_median_inplace(t, n);
  free(t);
  return m;
}

/* Starting points for (v_a, mu_a): v_a near the largest speed, r_c = v_a/mu_a spread over two
   decades around the median radius. */
static size_t v1_starts(const double *r, const double *v, size_t n, double *starts, size_t stride,
                        size_t extra, const double *tail)
{
  double vmax = 0;
  for (size_t i = 0; i < n; i++)
    vmax = fabs(v[i]) > vmax ? fabs(v[i]) : vmax;
  if (vmax <= 0)
    vmax = 1;
  double rmed = median_of(r, n);
  if (isnan(rmed))
    return 0;
  const double vf[] = {1.05, 2.0}, rf[] = {0.1, 1.0, 10.0};
  size_t k = 0;
  for (int a = 0; a < 2; a++)
    for (int b = 0; b < 3; b++) {
      double *s = starts + k * stride;
      s[0] = vf[a] * vmax;
      s[1] = s[0] / (rf[b] * rmed);
      for (size_t e = 0; e < extra; e++)
        s[2 + e] = tail[e];
      k++;
    }
  return k;
}

int lr_ringfit_v1(const double *r, const double *v, const double *sigma, size_t n,
                  const lr_ringfit_options *o, lr_ringfit *out, lr_error *err)
{
  static const char *const names[] = {"v_a", "mu_a"};
  memset(out, 0, sizeof *out);
  if (check_points(r, v, sigma, n, err))
    return LR_EINVAL;
  if (n < 3)
    return lr_error_set(err, LR_EINVAL, "%zu points: fitting v_a and mu_a needs at least 3", n);
  size_t other = 1;
  while (other < n && r[other] == r[0])
    other++;
  if (other == n) /* V1(r0) = v fixes one combination of the two: a curve of equal fits */
    return lr_error_set(err, LR_EINVAL, "every point is at one radius (%g um): v_a and mu_a need at least two "
                        "radii (any pair on a curve fits one)", r[0]);
  out->fits_activity = 1;
  out->sigma_known = sigma != NULL;
  out->model = (lr_nls_model){2, names, model_v1, out};
  double lo[] = {VA_MIN, MUA_MIN}, hi[] = {VA_MAX, MUA_MAX}, starts[12];
  size_t ns = v1_starts(r, v, n, starts, 2, 0, NULL);
  if (ns == 0)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  lr_nls_data d = {n, r, v, sigma, NULL};
  if (lr_nls_fit_run(&out->model, &d, lo, hi, starts, ns, &out->fit, err))
    return LR_ENUM;
  return finish(out, &d, lo, hi, r, n, o, err);
}

int lr_ringfit_v2(const double *r, const double *v, const double *sigma, const int *group, size_t n,
                  const char *const *names, int ngroups, double va, double mua,
                  const double *single_r, const double *single_v, const double *single_sigma,
                  size_t nsingle, const lr_ringfit_options *o, lr_ringfit *out, lr_error *err)
{
  memset(out, 0, sizeof *out);
  int joint = single_r != NULL;
  if (ngroups < 1 || ngroups > LR_NLS_MAXP - 2)
    return lr_error_set(err, LR_EINVAL, "V2 needs 1 to %d modes (got %d)", LR_NLS_MAXP - 2, ngroups);
  if (check_points(r, v, sigma, n, err) ||
      (joint && check_points(single_r, single_v, single_sigma, nsingle, err)))
    return LR_EINVAL;
  if (!joint && !(va > 0 && mua > 0))
    return lr_error_set(err, LR_EINVAL, "fixed v_a = %g and mu_a = %g must be > 0", va, mua);
  if (joint && (sigma != NULL) != (single_sigma != NULL))
    return lr_error_set(err, LR_EINVAL, "give sigma for both the double- and single-ring points, or for neither");
  out->va = va;
  out->mua = mua;
  out->fits_activity = joint;
  out->sigma_known = sigma != NULL;
  out->ngroups = ngroups;
  size_t off = joint ? 2 : 0, np = off + (size_t)ngroups;
  if (joint)
    out->names[0] = "v_a", out->names[1] = "mu_a";
  for (int g = 0; g < ngroups; g++) {
    snprintf(out->name_buf[g], sizeof out->name_buf[g], "B_%s", names[g]);
    out->names[off + (size_t)g] = out->name_buf[g];
  }
  out->model = (lr_nls_model){np, out->names, joint ? model_v2_joint : model_v2_fixed, out};
  /* concatenate the points: double rings (their group) then single rings (group -1) */
  size_t nt = n + (joint ? nsingle : 0);
  double *x = malloc(3 * nt * sizeof *x);
  int *gr = malloc(nt * sizeof *gr);
  if (!x || !gr) {
    free(x), free(gr);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  double *y = x + nt, *s = y + nt;
  for (size_t i = 0; i < nt; i++) {
    int single = i >= n;
    size_t k = single ? i - n : i;
    x[i] = single ? single_r[k] : r[k];
    y[i] = single ? single_v[k] : v[k];
    s[i] = sigma ? (single ? single_sigma[k] : sigma[k]) : 1;
    gr[i] = single ? -1 : group[k];
    if (!single && (group[k] < 0 || group[k] >= ngroups)) {
      free(x), free(gr);
      return lr_error_set(err, LR_EINVAL, "point %zu has mode %d outside 0..%d", k + 1, group[k], ngroups - 1);
    }
  }
  double lo[LR_NLS_MAXP], hi[LR_NLS_MAXP], starts[LR_NLS_MAXP * 12];
  for (size_t k = 0; k < np; k++)
    lo[k] = B_MIN, hi[k] = B_MAX;
  size_t ns;
  if (joint) {
    lo[0] = VA_MIN, hi[0] = VA_MAX, lo[1] = MUA_MIN, hi[1] = MUA_MAX;
    double tail[LR_NLS_MAXP];
    for (int g = 0; g < ngroups; g++)
      tail[g] = 0.7;
    ns = v1_starts(single_r, single_v, nsingle ? nsingle : 1, starts, np, (size_t)ngroups, tail);
  } else {
    const double b0[] = {0.3, 0.7, 0.95};
    ns = 3;
    for (size_t k = 0; k < ns; k++)
      for (size_t j = 0; j < np; j++)
        starts[k * np + j] = b0[k];
  }
  lr_nls_data d = {nt, x, y, sigma ? s : NULL, gr};
  int st = ns == 0 ? lr_error_set(err, LR_ENOMEM, "out of memory")
                   : lr_nls_fit_run(&out->model, &d, lo, hi, starts, ns, &out->fit, err);
  if (!st)
    st = finish(out, &d, lo, hi, x, nt, o, err);
  free(x), free(gr);
  return st;
}

void lr_ringfit_band(const lr_ringfit *f, double r, int group, double level, double *y, double *lo,
                     double *hi, double *pred_lo, double *pred_hi)
{
  double q = lr_nls_quantile(&f->fit, f->sigma_known, level);
  lr_nls_band(&f->model, &f->fit, r, group, q, y, lo, hi, pred_lo, pred_hi);
}
