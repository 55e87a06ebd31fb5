/* Coarse-grained kinematic fields shared by simulated runs and tracked experiments. */
#include "kin/fields.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void lr_kin_fields_free(lr_kin_fields *f)
{
  free(f->eps_dev), free(f->rate_dev), free(f->total_dev), free(f->indirect_dev), free(f->velocity);
  f->eps_dev = f->rate_dev = f->total_dev = f->indirect_dev = f->velocity = NULL;
}

/* Weighted least-squares fit of the velocity about (px, py): v = v0 + G (r - p). Returns 0
   when the weighted positions do not span the plane. */
static int velocity_fit(const lr_kin_frame *fr, double px, double py, double sigma, double cut, double *g,
                        double *v0)
{
  double a[3][3] = {{0}}, bx[3] = {0}, by[3] = {0};
  for (int c = 0; c < fr->n; c++) {
    double dx = fr->xy[2 * c] - px, dy = fr->xy[2 * c + 1] - py, w = lr_kin_kernel(dx, dy, sigma, cut);
    if (w == 0)
      continue;
    double u[3] = {1, dx, dy};
    for (int i = 0; i < 3; i++) {
      for (int j = 0; j < 3; j++)
        a[i][j] += w * u[i] * u[j];
      bx[i] += w * u[i] * fr->v[2 * c], by[i] += w * u[i] * fr->v[2 * c + 1];
    }
  }
  /* Cramer's rule on the 3x3 normal equations */
  double det = a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2] - a[1][2] * a[2][0]) +
               a[0][2] * (a[1][0] * a[2][1] - a[1][1] * a[2][0]);
  if (!(fabs(det) > 1e-12 * (a[0][0] * a[1][1] * a[2][2] + 1e-300)))
    return 0;
  const double *rhs[2] = {bx, by};
  for (int comp = 0; comp < 2; comp++)
    for (int k = 0; k < 3; k++) { /* solve for unknown k: replace column k by the rhs */
      double m[3][3];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          m[i][j] = j == k ? rhs[comp][i] : a[i][j];
      double dk = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
                  m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                  m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      if (k == 0)
        v0[comp] = dk / det;
      else
        g[2 * comp + (k - 1)] = dk / det; /* g = [dvx/dx, dvx/dy, dvy/dx, dvy/dy] */
    }
  return 1;
}

/* The frame's advection of the kernel-averaged strain, v . grad eps, which the material rate of
   change D eps/Dt = d eps/dt + v . grad eps adds to the rate at the point: grad eps =
   sum_c grad w_c (e_c - eps) / sum_c w_c with grad w_c = (r_c - p) w_c / sigma^2 (Gaussian); e is
   the kernel average eps. */
static lr_sym2 advection(lr_sym2 e, lr_sym2 sdx, lr_sym2 sdy, double sw, const double *swd, const double *swv,
                         double sigma)
{
  double s2 = sigma * sigma, vx = swv[0] / sw, vy = swv[1] / sw;
  lr_sym2 gx = lr_sym2_scale(lr_sym2_add(sdx, lr_sym2_scale(e, -swd[0])), 1 / (s2 * sw));
  lr_sym2 gy = lr_sym2_scale(lr_sym2_add(sdy, lr_sym2_scale(e, -swd[1])), 1 / (s2 * sw));
  return lr_sym2_add(lr_sym2_scale(gx, vx), lr_sym2_scale(gy, vy));
}

/* The affine part of the strain's rate beyond sym G: links carried by the flow, dM/dt = G M +
   M G^T, change eps = (M - M0) / (2 M0) at sym G + G eps + eps G^T, exactly (g as velocity_fit
   leaves it). */
static lr_sym2 affine_change(const double *g, lr_sym2 e)
{
  return (lr_sym2){2 * (g[0] * e.xx + g[1] * e.xy), g[0] * e.xy + g[1] * e.yy + g[2] * e.xx + g[3] * e.xy,
                   2 * (g[2] * e.xy + g[3] * e.yy)};
}

/* One sample point's sums over the frames (and the link changes). */
typedef struct {
  lr_sym2 eps, M, I, T, conv; /* strain, texture, outline moment, link changes, v . grad eps */
  lr_sym2 affine;             /* G eps + eps G^T, the affine flow's change of the strain beyond sym G */
  double nlink;               /* mean kernel-weighted number of links */
  double grad[4], vel[2];     /* velocity gradients, velocity at the point */
  double ts[9];               /* for the strain's slope in time: n, sum t, sum t^2, sum e_k, sum e_k t */
  int seen, seen_i, seen_g, seen_v, seen_c;
} point_sums;

/* Adds frame fr's kernel averages about pt to ps (nf frames in all). */
static void frame_sums(const lr_kin_frame *fr, const double *pt, const lr_kin_field_options *o, int nf,
                       point_sums *ps)
{
  double nbxy[2 * 64];
  lr_sym2 se = {0, 0, 0}, sm = {0, 0, 0}, si = {0, 0, 0}, sdx = {0, 0, 0}, sdy = {0, 0, 0};
  double sw = 0, swi = 0, sl = 0, swd[2] = {0, 0}, swv[2] = {0, 0}, sg[4] = {0, 0, 0, 0}, swg = 0;
  for (int c = 0; c < fr->n; c++) {
    const double *rc = fr->xy + 2 * c;
    int nn = fr->nb_ptr[c + 1] - fr->nb_ptr[c];
    for (int k = 0; k < nn; k++) { /* each link once, at its midpoint */
      int d = fr->nb[fr->nb_ptr[c] + k];
      if (d > c)
        sl += lr_kin_kernel(0.5 * (rc[0] + fr->xy[2 * d]) - pt[0], 0.5 * (rc[1] + fr->xy[2 * d + 1]) - pt[1], o->sigma,
                            o->cutoff);
    }
    double wc = lr_kin_kernel(rc[0] - pt[0], rc[1] - pt[1], o->sigma, o->cutoff);
    if (wc > 0 && fr->grad && isfinite(fr->grad[4 * c])) {
      for (int k = 0; k < 4; k++)
        sg[k] += wc * fr->grad[4 * c + k];
      swg += wc;
    }
    if (wc == 0 || nn == 0)
      continue;
    int m = nn < 64 ? nn : 64;
    for (int k = 0; k < m; k++) {
      int d = fr->nb[fr->nb_ptr[c] + k];
      nbxy[2 * k] = fr->xy[2 * d], nbxy[2 * k + 1] = fr->xy[2 * d + 1];
    }
    lr_sym2 mj = lr_kin_texture(rc[0], rc[1], nbxy, m), ec = lr_kin_strain(mj, o->m0);
    double dx = rc[0] - pt[0], dy = rc[1] - pt[1];
    se = lr_sym2_add(se, lr_sym2_scale(ec, wc));
    sdx = lr_sym2_add(sdx, lr_sym2_scale(ec, wc * dx)), sdy = lr_sym2_add(sdy, lr_sym2_scale(ec, wc * dy));
    swd[0] += wc * dx, swd[1] += wc * dy;
    if (fr->v)
      swv[0] += wc * fr->v[2 * c], swv[1] += wc * fr->v[2 * c + 1];
    sm = lr_sym2_add(sm, lr_sym2_scale(mj, wc));
    sw += wc;
    if (fr->poly_ptr) {
      int a = fr->poly_ptr[c], len = fr->poly_ptr[c + 1] - a;
      si = lr_sym2_add(si, lr_sym2_scale(lr_kin_boundary_moment(fr->poly_xy + 2 * a, len, rc[0], rc[1]), wc));
      swi += wc;
    }
  }
  ps->nlink += sl / nf;
  lr_sym2 ef = sw > 0 ? lr_sym2_scale(se, 1 / sw) : se;
  if (sw > 0) {
    ps->eps = lr_sym2_add(ps->eps, ef);
    ps->M = lr_sym2_add(ps->M, lr_sym2_scale(sm, 1 / sw));
    ps->seen++;
    double *q = ps->ts, e3[3] = {ef.xx, ef.xy, ef.yy};
    q[0] += 1, q[1] += fr->t, q[2] += fr->t * fr->t;
    for (int k = 0; k < 3; k++)
      q[3 + k] += e3[k], q[6 + k] += e3[k] * fr->t;
  }
  double g[4], v0[2];
  int plane = fr->v && velocity_fit(fr, pt[0], pt[1], o->sigma, o->cutoff, g, v0);
  if (plane)
    ps->vel[0] += v0[0], ps->vel[1] += v0[1], ps->seen_v++;
  if (fr->grad)
    for (int k = 0; k < 4; k++)
      g[k] = swg > 0 ? sg[k] / swg : NAN;
  if (fr->grad ? swg > 0 : plane) {
    for (int k = 0; k < 4; k++)
      ps->grad[k] += g[k];
    ps->seen_g++;
    if (sw > 0) {
      ps->conv = lr_sym2_add(ps->conv, advection(ef, sdx, sdy, sw, swd, swv, o->sigma));
      ps->affine = lr_sym2_add(ps->affine, affine_change(g, ef));
      ps->seen_c++;
    }
  }
  if (swi > 0) {
    ps->I = lr_sym2_add(ps->I, lr_sym2_scale(si, 1 / swi));
    ps->seen_i++;
  }
}

/* Point p's fields from its sums: strain, rearrangement rate, total and indirect rates. */
static void point_fields(const point_sums *ps, double duration, double m0, int p, lr_kin_fields *out)
{
  double k = ps->seen ? 1.0 / ps->seen : NAN;
  lr_sym2 ed = lr_sym2_dev(lr_sym2_scale(ps->eps, k)), texture = lr_sym2_scale(ps->M, k);
  lr_sym2 rate = ps->nlink > 0 && duration > 0
                     ? lr_kin_rearrangement_rate(texture, lr_sym2_scale(ps->T, 1 / (duration * ps->nlink)))
                     : (lr_sym2){NAN, NAN, NAN};
  lr_sym2 rd = lr_sym2_dev(rate);
  double ev[3] = {ed.xx, ed.yy, ed.xy}, rv[3] = {rd.xx, rd.yy, rd.xy};
  /* indirect: what the affine flow would do to the strain, sym G + G eps + eps G^T, minus what
     it did, D eps_cell / Dt (time slope plus advection); that is the rearrangements' change of
     the texture over -2 M0, which -1/2 (M^-1 .)_sym turns into a rate as it does T */
  lr_sym2 tot = {NAN, NAN, NAN}, ind = {NAN, NAN, NAN};
  if (ps->seen_g) {
    const double *g = ps->grad, *q = ps->ts;
    tot = lr_sym2_scale((lr_sym2){g[0], 0.5 * (g[1] + g[2]), g[3]}, 1.0 / ps->seen_g);
    double den = q[0] * q[2] - q[1] * q[1], de[3];
    for (int j = 0; j < 3; j++)
      de[j] = den > 0 ? (q[0] * q[6 + j] - q[1] * q[3 + j]) / den : NAN;
    ind = (lr_sym2){tot.xx - de[0], tot.xy - de[1], tot.yy - de[2]};
    if (ps->seen_c) {
      lr_sym2 c = lr_sym2_scale(ps->conv, 1.0 / ps->seen_c), af = lr_sym2_scale(ps->affine, 1.0 / ps->seen_c);
      ind = (lr_sym2){ind.xx - c.xx + af.xx, ind.xy - c.xy + af.xy, ind.yy - c.yy + af.yy};
    }
    if (ps->seen)
      ind = lr_kin_rearrangement_rate(texture, lr_sym2_scale(ind, -2 * m0));
  }
  lr_sym2 td = lr_sym2_dev(tot), id = lr_sym2_dev(ind);
  double tv[3] = {td.xx, td.yy, td.xy}, iv[3] = {id.xx, id.yy, id.xy};
  for (int d = 0; d < 2; d++)
    out->velocity[2 * p + d] = ps->seen_v ? ps->vel[d] / ps->seen_v : NAN;
  for (int c = 0; c < 3; c++) {
    out->eps_dev[3 * p + c] = ev[c], out->rate_dev[3 * p + c] = rv[c];
    out->total_dev[3 * p + c] = tv[c], out->indirect_dev[3 * p + c] = iv[c];
  }
}

/* tau through the components where strain and rate (rates: rate, e.g. out->rate_dev) are
   finite, in minutes; NaN with fewer than 2; *n the count, x and y room for 3 np values. */
static double tau_of(const lr_kin_fields *out, const double *rates, int np, int intercept, double *r2, int *n,
                     double *x, double *y)
{
  double b;
  *n = 0;
  for (int p = 0; p < np; p++)
    for (int c = 0; c < 3; c++)
      if (isfinite(out->eps_dev[3 * p + c]) && isfinite(rates[3 * p + c]))
        x[*n] = rates[3 * p + c], y[*n] = out->eps_dev[3 * p + c], ++*n;
  return *n >= 2 ? 60 * lr_kin_slope(x, y, (size_t)*n, intercept, r2, &b) : NAN;
}

double lr_kin_rate_share(const double *rate, const double *total, int n)
{
  double rr = 0, tt = 0;
  for (int k = 0; k < n; k++)
    if (isfinite(rate[k]) && isfinite(total[k]))
      rr += rate[k] * rate[k], tt += total[k] * total[k];
  return tt > 0 ? sqrt(rr / tt) : NAN;
}

int lr_kin_fields_compute(const lr_kin_frame *frames, int nf, double duration, const lr_kin_link *links,
                          long nl, const double *pts, int np, const lr_kin_field_options *o,
                          lr_kin_fields *out, lr_error *err)
{
  memset(out, 0, sizeof *out);
  point_sums *ps = calloc((size_t)np + 1, sizeof *ps);
  double *x = malloc((size_t)np * 3 * sizeof *x + 1), *y = malloc((size_t)np * 3 * sizeof *y + 1);
  out->eps_dev = malloc((size_t)np * 3 * sizeof *out->eps_dev + 1);
  out->rate_dev = malloc((size_t)np * 3 * sizeof *out->rate_dev + 1);
  out->total_dev = malloc((size_t)np * 3 * sizeof *out->total_dev + 1);
  out->indirect_dev = malloc((size_t)np * 3 * sizeof *out->indirect_dev + 1);
  out->velocity = malloc((size_t)np * 2 * sizeof *out->velocity + 1);
  if (!ps || !x || !y || !out->eps_dev || !out->rate_dev || !out->total_dev || !out->indirect_dev || !out->velocity) {
    free(ps), free(x), free(y);
    lr_kin_fields_free(out);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  out->nsample = np;
  for (int f = 0; f < nf; f++)
    for (int p = 0; p < np; p++)
      frame_sums(&frames[f], pts + 2 * p, o, nf, &ps[p]);
  for (long e = 0; e < nl; e++) {
    lr_sym2 d = lr_sym2_scale(lr_sym2_outer(links[e].lx, links[e].ly), links[e].appeared ? 1 : -1);
    for (int p = 0; p < np; p++)
      ps[p].T = lr_sym2_add(
          ps[p].T, lr_sym2_scale(d, lr_kin_kernel(links[e].x - pts[2 * p], links[e].y - pts[2 * p + 1],
                                                  o->sigma, o->cutoff)));
  }
  out->n_links = nl;
  int nel = 0, ni;
  double el = 0, r2i;
  for (int p = 0; p < np; p++) {
    point_fields(&ps[p], duration, o->m0, p, out);
    if (ps[p].seen_i)
      el += lr_kin_elongation(lr_sym2_scale(ps[p].I, 1.0 / ps[p].seen_i)), nel++;
  }
  out->elongation = nel ? el / nel : NAN;
  out->tau_min = tau_of(out, out->rate_dev, np, o->intercept, &out->tau_r2, &out->n_points, x, y);
  if (nl == 0 || out->n_points < 2) {
    out->tau_min = out->tau_r2 = NAN;
    snprintf(out->note, sizeof out->note, nl == 0 ? "no topological change in the window: tau is undefined"
                                                  : "fewer than 2 sample components: tau is undefined");
  }
  out->tau_indirect_min = tau_of(out, out->indirect_dev, np, o->intercept, &r2i, &ni, x, y);
  out->rearrangement_share = lr_kin_rate_share(out->rate_dev, out->total_dev, 3 * np);
  if (nel == 0 && !out->note[0])
    snprintf(out->note, sizeof out->note, "no cell outlines: the elongation is undefined");
  free(ps), free(x), free(y);
  return LR_OK;
}
