/* Coarse-grained kinematic fields shared by simulated runs and tracked experiments. */
#include "kin/fields.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void lr_kin_fields_free(lr_kin_fields *f)
{
  free(f->eps_dev), free(f->rate_dev), free(f->total_dev), free(f->indirect_dev);
  f->eps_dev = f->rate_dev = f->total_dev = f->indirect_dev = NULL;
}

/* Weighted least-squares gradient of the velocity about (px, py): v = v0 + G (r - p). Returns 0
   when the weighted positions do not span the plane. */
static int velocity_gradient(const lr_kin_frame *fr, double px, double py, double sigma, double cut, double *g)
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
    for (int k = 1; k < 3; k++) { /* solve for unknown k: replace column k by the rhs */
      double m[3][3];
      for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++)
          m[i][j] = j == k ? rhs[comp][i] : a[i][j];
      double dk = m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) - m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
                  m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      g[2 * comp + (k - 1)] = dk / det; /* g = [dvx/dx, dvx/dy, dvy/dx, dvy/dy] */
    }
  return 1;
}

/* The frame's advection of the kernel-averaged strain, v . grad eps, which the material rate of
   change D eps/Dt = d eps/dt + v . grad eps adds to the rate at the point: grad eps =
   sum_c grad w_c (e_c - eps) / sum_c w_c with grad w_c = (r_c - p) w_c / sigma^2 (Gaussian). */
static lr_sym2 advection(lr_sym2 se, lr_sym2 sdx, lr_sym2 sdy, double sw, const double *swd, const double *swv,
                         double sigma)
{
  lr_sym2 e = lr_sym2_scale(se, 1 / sw);
  double s2 = sigma * sigma, vx = swv[0] / sw, vy = swv[1] / sw;
  lr_sym2 gx = lr_sym2_scale(lr_sym2_add(sdx, lr_sym2_scale(e, -swd[0])), 1 / (s2 * sw));
  lr_sym2 gy = lr_sym2_scale(lr_sym2_add(sdy, lr_sym2_scale(e, -swd[1])), 1 / (s2 * sw));
  return lr_sym2_add(lr_sym2_scale(gx, vx), lr_sym2_scale(gy, vy));
}

int lr_kin_fields_compute(const lr_kin_frame *frames, int nf, double duration, const lr_kin_link *links,
                          long nl, const double *pts, int np, const lr_kin_field_options *o,
                          lr_kin_fields *out, lr_error *err)
{
  memset(out, 0, sizeof *out);
  lr_sym2 *eps = calloc((size_t)np, sizeof *eps), *M = calloc((size_t)np, sizeof *M);
  lr_sym2 *I = calloc((size_t)np, sizeof *I), *T = calloc((size_t)np, sizeof *T);
  double *nlink = calloc((size_t)np, sizeof *nlink), *x = malloc((size_t)np * 3 * sizeof *x);
  double *y = malloc((size_t)np * 3 * sizeof *y);
  int *seen = calloc((size_t)np, sizeof *seen), *seen_i = calloc((size_t)np, sizeof *seen_i);
  out->eps_dev = malloc((size_t)np * 3 * sizeof *out->eps_dev);
  out->rate_dev = malloc((size_t)np * 3 * sizeof *out->rate_dev);
  out->total_dev = malloc((size_t)np * 3 * sizeof *out->total_dev);
  out->indirect_dev = malloc((size_t)np * 3 * sizeof *out->indirect_dev);
  /* per point: summed velocity gradients, and sums for the slope of eps in time */
  double *grad = calloc((size_t)np * 4, sizeof *grad), *ts = calloc((size_t)np * 9, sizeof *ts);
  int *seen_g = calloc((size_t)np, sizeof *seen_g);
  lr_sym2 *conv = calloc((size_t)np, sizeof *conv); /* frame sums of v . grad eps */
  int *seen_c = calloc((size_t)np, sizeof *seen_c);
  int st = LR_OK;
  if (!eps || !M || !I || !T || !nlink || !x || !y || !seen || !seen_i || !out->eps_dev || !out->rate_dev ||
      !out->total_dev || !out->indirect_dev || !grad || !ts || !seen_g || !conv || !seen_c) {
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
    goto done;
  }
  out->nsample = np;
  double nbxy[2 * 64];
  for (int f = 0; f < nf; f++) {
    const lr_kin_frame *fr = &frames[f];
    for (int p = 0; p < np; p++) {
      lr_sym2 se = {0, 0, 0}, sm = {0, 0, 0}, si = {0, 0, 0}, sdx = {0, 0, 0}, sdy = {0, 0, 0};
      double sw = 0, swi = 0, sl = 0, swd[2] = {0, 0}, swv[2] = {0, 0};
      for (int c = 0; c < fr->n; c++) {
        const double *rc = fr->xy + 2 * c;
        int nn = fr->nb_ptr[c + 1] - fr->nb_ptr[c];
        for (int k = 0; k < nn; k++) { /* each link once, at its midpoint */
          int d = fr->nb[fr->nb_ptr[c] + k];
          if (d > c)
            sl += lr_kin_kernel(0.5 * (rc[0] + fr->xy[2 * d]) - pts[2 * p],
                                0.5 * (rc[1] + fr->xy[2 * d + 1]) - pts[2 * p + 1], o->sigma, o->cutoff);
        }
        double wc = lr_kin_kernel(rc[0] - pts[2 * p], rc[1] - pts[2 * p + 1], o->sigma, o->cutoff);
        if (wc == 0 || nn == 0)
          continue;
        int m = nn < 64 ? nn : 64;
        for (int k = 0; k < m; k++) {
          int d = fr->nb[fr->nb_ptr[c] + k];
          nbxy[2 * k] = fr->xy[2 * d], nbxy[2 * k + 1] = fr->xy[2 * d + 1];
        }
        lr_sym2 mj = lr_kin_texture(rc[0], rc[1], nbxy, m), ec = lr_kin_strain(mj, o->m0);
        double dx = rc[0] - pts[2 * p], dy = rc[1] - pts[2 * p + 1];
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
      nlink[p] += sl / nf;
      if (sw > 0) {
        lr_sym2 ef = lr_sym2_scale(se, 1 / sw);
        eps[p] = lr_sym2_add(eps[p], ef);
        M[p] = lr_sym2_add(M[p], lr_sym2_scale(sm, 1 / sw));
        seen[p]++;
        double *q = ts + 9 * p; /* n, sum t, sum t^2, sum e_k, sum e_k t (k = xx, xy, yy) */
        double e3[3] = {ef.xx, ef.xy, ef.yy};
        q[0] += 1, q[1] += fr->t, q[2] += fr->t * fr->t;
        for (int k = 0; k < 3; k++)
          q[3 + k] += e3[k], q[6 + k] += e3[k] * fr->t;
      }
      double g[4];
      if (fr->v && velocity_gradient(fr, pts[2 * p], pts[2 * p + 1], o->sigma, o->cutoff, g)) {
        for (int k = 0; k < 4; k++)
          grad[4 * p + k] += g[k];
        seen_g[p]++;
        if (sw > 0) {
          lr_sym2 c = advection(se, sdx, sdy, sw, swd, swv, o->sigma);
          conv[p] = lr_sym2_add(conv[p], c);
          seen_c[p]++;
        }
      }
      if (swi > 0) {
        I[p] = lr_sym2_add(I[p], lr_sym2_scale(si, 1 / swi));
        seen_i[p]++;
      }
    }
  }
  for (long e = 0; e < nl; e++) {
    lr_sym2 d = lr_sym2_scale(lr_sym2_outer(links[e].lx, links[e].ly), links[e].appeared ? 1 : -1);
    for (int p = 0; p < np; p++)
      T[p] = lr_sym2_add(T[p], lr_sym2_scale(d, lr_kin_kernel(links[e].x - pts[2 * p], links[e].y - pts[2 * p + 1],
                                                              o->sigma, o->cutoff)));
  }
  out->n_links = nl;
  int n = 0, nel = 0;
  double el = 0;
  for (int p = 0; p < np; p++) {
    double k = seen[p] ? 1.0 / seen[p] : NAN;
    lr_sym2 ed = lr_sym2_dev(lr_sym2_scale(eps[p], k));
    lr_sym2 rate = nlink[p] > 0 && duration > 0
                       ? lr_kin_rearrangement_rate(lr_sym2_scale(M[p], k), lr_sym2_scale(T[p], 1 / (duration * nlink[p])))
                       : (lr_sym2){NAN, NAN, NAN};
    lr_sym2 rd = lr_sym2_dev(rate);
    double ev[3] = {ed.xx, ed.yy, ed.xy}, rv[3] = {rd.xx, rd.yy, rd.xy};
    for (int c = 0; c < 3; c++) {
      out->eps_dev[3 * p + c] = ev[c], out->rate_dev[3 * p + c] = rv[c];
      if (isfinite(ev[c]) && isfinite(rv[c]))
        x[n] = rv[c], y[n] = ev[c], n++;
    }
    /* indirect: total strain rate sym(G) minus D eps_cell / Dt (time slope plus advection) */
    lr_sym2 tot = {NAN, NAN, NAN}, ind = {NAN, NAN, NAN};
    if (seen_g[p]) {
      const double *g = grad + 4 * p;
      tot = lr_sym2_scale((lr_sym2){g[0], 0.5 * (g[1] + g[2]), g[3]}, 1.0 / seen_g[p]);
      const double *q = ts + 9 * p;
      double den = q[0] * q[2] - q[1] * q[1], de[3];
      for (int j = 0; j < 3; j++)
        de[j] = den > 0 ? (q[0] * q[6 + j] - q[1] * q[3 + j]) / den : NAN;
      ind = (lr_sym2){tot.xx - de[0], tot.xy - de[1], tot.yy - de[2]};
      if (seen_c[p]) {
        lr_sym2 c = lr_sym2_scale(conv[p], 1.0 / seen_c[p]);
        ind = (lr_sym2){ind.xx - c.xx, ind.xy - c.xy, ind.yy - c.yy};
      }
    }
    lr_sym2 td = lr_sym2_dev(tot), id = lr_sym2_dev(ind);
    double tv[3] = {td.xx, td.yy, td.xy}, iv[3] = {id.xx, id.yy, id.xy};
    for (int c = 0; c < 3; c++)
      out->total_dev[3 * p + c] = tv[c], out->indirect_dev[3 * p + c] = iv[c];
    if (seen_i[p])
      el += lr_kin_elongation(lr_sym2_scale(I[p], 1.0 / seen_i[p])), nel++;
  }
  out->n_points = n;
  out->elongation = nel ? el / nel : NAN;
  out->tau_min = out->tau_r2 = NAN;
  double b;
  if (nl == 0)
    snprintf(out->note, sizeof out->note, "no topological change in the window: tau is undefined");
  else if (n < 2)
    snprintf(out->note, sizeof out->note, "fewer than 2 sample components: tau is undefined");
  else
    out->tau_min = 60 * lr_kin_slope(x, y, (size_t)n, o->intercept, &out->tau_r2, &b);
  /* tau from the indirect estimate, over the same components */
  int ni = 0;
  for (int p = 0; p < np; p++)
    for (int c = 0; c < 3; c++)
      if (isfinite(out->indirect_dev[3 * p + c]) && isfinite(out->eps_dev[3 * p + c]))
        x[ni] = out->indirect_dev[3 * p + c], y[ni] = out->eps_dev[3 * p + c], ni++;
  double r2i;
  out->tau_indirect_min = ni >= 2 ? 60 * lr_kin_slope(x, y, (size_t)ni, o->intercept, &r2i, &b) : NAN;
  if (nel == 0 && !out->note[0])
    snprintf(out->note, sizeof out->note, "no cell outlines: the elongation is undefined");
done:
  free(eps), free(M), free(I), free(T), free(nlink), free(x), free(y), free(seen), free(seen_i);
  free(grad), free(ts), free(seen_g), free(conv), free(seen_c);
  if (st)
    lr_kin_fields_free(out);
  return st;
}
