/* Kinematic analysis of a simulated run. */
#include "kin/analysis.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void lr_analysis_free(lr_analysis *a)
{
  free(a->sample), free(a->eps_dev), free(a->rate_dev);
  a->sample = a->eps_dev = a->rate_dev = NULL;
}

/* Neighbour lists of one frame: cells sharing an edge (two consecutive vertices). */
static int neighbours(const lr_run *r, int f, int *nb_ptr, int *nb, int *vc)
{
  const int *ptr = r->ptr + (size_t)f * (r->nc + 1), *idx = r->index + r->start[f];
  for (int v = 0; v < 3 * r->nv; v++)
    vc[v] = -1;
  for (int c = 0; c < r->nc; c++)
    for (int k = ptr[c]; k < ptr[c + 1]; k++) {
      int v = idx[k];
      for (int j = 0; j < 3; j++)
        if (vc[3 * v + j] < 0) {
          vc[3 * v + j] = c;
          break;
        }
    }
  int n = 0;
  for (int c = 0; c < r->nc; c++) {
    nb_ptr[c] = n;
    int len = ptr[c + 1] - ptr[c];
    for (int k = 0; k < len; k++) {
      int a = idx[ptr[c] + k], b = idx[ptr[c] + (k + 1) % len];
      for (int j = 0; j < 3; j++) { /* the other cell holding both a and b */
        int d = vc[3 * a + j];
        if (d < 0 || d == c)
          continue;
        for (int q = 0; q < 3; q++)
          if (vc[3 * b + q] == d)
            nb[n++] = d;
      }
    }
  }
  nb_ptr[r->nc] = n;
  return n;
}

static void default_points(const lr_run *r, double L, double **pts, int *n)
{
  if (r->nr == 2) {
    *n = 0;
    *pts = malloc(5 * 7 * 2 * sizeof **pts);
    double mx = 0.5 * (r->ring_center[0] + r->ring_center[2]), my = 0.5 * (r->ring_center[1] + r->ring_center[3]);
    for (int i = -2; i <= 2; i++)
      for (int j = -3; j <= 3; j++) {
        (*pts)[2 * *n] = mx + 0.5 * L * i, (*pts)[2 * *n + 1] = my + L * j;
        (*n)++;
      }
  } else {
    *n = 16;
    *pts = malloc(16 * 2 * sizeof **pts);
    double rm = 0.5 * (r->ring_rin[0] + r->ring_rout[0]);
    for (int k = 0; k < 16; k++) {
      (*pts)[2 * k] = r->ring_center[0] + rm * cos(2 * M_PI * k / 16);
      (*pts)[2 * k + 1] = r->ring_center[1] + rm * sin(2 * M_PI * k / 16);
    }
  }
}

int lr_analysis_run(const lr_run *r, const lr_analysis_options *o, lr_analysis *out, lr_error *err)
{
  memset(out, 0, sizeof *out);
  double tend = r->time[r->nf - 1];
  out->from_h = isnan(o->from_h) ? 0.5 * tend : o->from_h;
  out->to_h = isnan(o->to_h) ? tend : o->to_h;
  int f0 = -1, f1 = -1;
  for (int f = 0; f < r->nf; f++)
    if (r->time[f] >= out->from_h - 1e-9 && r->time[f] <= out->to_h + 1e-9) {
      if (f0 < 0)
        f0 = f;
      f1 = f;
    }
  if (f0 < 0 || f1 <= f0)
    return lr_error_set(err, LR_EINVAL, "the window %g to %g h holds fewer than 2 frames (run: 0 to %g h)",
                        out->from_h, out->to_h, tend);
  int nw = f1 - f0 + 1;
  /* ring velocities and mode */
  double *w = malloc((size_t)nw * 2 * sizeof *w);
  if (!w)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  out->v_mean = 0;
  for (int k = 0; k < 2; k++)
    out->omega[k] = out->v[k] = NAN;
  for (int k = 0; k < r->nr && k < 2; k++) {
    double s = 0;
    for (int f = f0; f <= f1; f++)
      s += (w[(f - f0) + k * nw] = r->omega[(size_t)f * r->nr + k]);
    out->omega[k] = s / nw;
    double rr = sqrt(0.5 * (r->ring_rin[k] * r->ring_rin[k] + r->ring_rout[k] * r->ring_rout[k]));
    out->v[k] = fabs(out->omega[k]) * rr;
    out->v_mean += out->v[k] / (r->nr < 2 ? r->nr : 2);
  }
  out->has_mode = r->nr == 2;
  if (out->has_mode)
    out->mode = lr_kin_mode(w, w + nw, (size_t)nw);
  free(w);

  /* fields at the sample points, averaged over the window's frames */
  double L = sqrt(r->cell_area), sigma = o->sigma_cells * L, cut = o->cutoff_sigmas * sigma;
  double m0 = lr_kin_hex_m0(r->cell_area);
  double *pts;
  int np;
  if (o->npts > 0) {
    np = o->npts;
    pts = malloc((size_t)np * 2 * sizeof *pts);
    if (pts)
      memcpy(pts, o->pts, (size_t)np * 2 * sizeof *pts);
  } else
    default_points(r, L, &pts, &np);
  int *nb_ptr = malloc((size_t)(r->nc + 1) * sizeof *nb_ptr), *nb = malloc((size_t)r->nc * 24 * sizeof *nb);
  int *vc = malloc((size_t)r->nv * 3 * sizeof *vc);
  lr_sym2 *eps = calloc((size_t)np, sizeof *eps), *M = calloc((size_t)np, sizeof *M), *I = calloc((size_t)np, sizeof *I);
  lr_sym2 *T = calloc((size_t)np, sizeof *T);
  double *links = calloc((size_t)np, sizeof *links), *poly = malloc(2 * 64 * sizeof *poly);
  int *frames_seen = calloc((size_t)np, sizeof *frames_seen);
  if (!pts || !nb_ptr || !nb || !vc || !eps || !M || !I || !T || !links || !poly || !frames_seen) {
    free(pts), free(nb_ptr), free(nb), free(vc), free(eps), free(M), free(I), free(T), free(links), free(poly), free(frames_seen);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  double nbxy[48];
  for (int f = f0; f <= f1; f++) {
    neighbours(r, f, nb_ptr, nb, vc);
    const double *cen = r->center + (size_t)f * r->nc * 2, *vx = r->vertex + (size_t)f * r->nv * 2;
    const int *ptr = r->ptr + (size_t)f * (r->nc + 1), *idx = r->index + r->start[f];
    for (int p = 0; p < np; p++) {
      lr_sym2 se = {0, 0, 0}, sm = {0, 0, 0}, si = {0, 0, 0};
      double sw = 0, sl = 0;
      for (int c = 0; c < r->nc; c++) {
        double wc = lr_kin_kernel(cen[2 * c] - pts[2 * p], cen[2 * c + 1] - pts[2 * p + 1], sigma, cut);
        int nn = nb_ptr[c + 1] - nb_ptr[c];
        for (int k = 0; k < nn && k < 24; k++) { /* links, counted once, at their midpoints */
          int d = nb[nb_ptr[c] + k];
          if (d > c)
            sl += lr_kin_kernel(0.5 * (cen[2 * c] + cen[2 * d]) - pts[2 * p],
                                0.5 * (cen[2 * c + 1] + cen[2 * d + 1]) - pts[2 * p + 1], sigma, cut);
        }
        if (wc == 0 || nn == 0)
          continue;
        for (int k = 0; k < nn && k < 24; k++)
          nbxy[2 * k] = cen[2 * nb[nb_ptr[c] + k]], nbxy[2 * k + 1] = cen[2 * nb[nb_ptr[c] + k] + 1];
        lr_sym2 mj = lr_kin_texture(cen[2 * c], cen[2 * c + 1], nbxy, nn < 24 ? nn : 24);
        int len = ptr[c + 1] - ptr[c];
        for (int k = 0; k < len && k < 64; k++)
          poly[2 * k] = vx[2 * idx[ptr[c] + k]], poly[2 * k + 1] = vx[2 * idx[ptr[c] + k] + 1];
        se = lr_sym2_add(se, lr_sym2_scale(lr_kin_strain(mj, m0), wc));
        sm = lr_sym2_add(sm, lr_sym2_scale(mj, wc));
        si = lr_sym2_add(si, lr_sym2_scale(lr_kin_boundary_moment(poly, len, cen[2 * c], cen[2 * c + 1]), wc));
        sw += wc;
      }
      links[p] += sl / nw;
      if (sw > 0) {
        eps[p] = lr_sym2_add(eps[p], lr_sym2_scale(se, 1 / sw));
        M[p] = lr_sym2_add(M[p], lr_sym2_scale(sm, 1 / sw));
        I[p] = lr_sym2_add(I[p], lr_sym2_scale(si, 1 / sw));
        frames_seen[p]++;
      }
    }
  }
  /* the rearrangement tensor from the window's events */
  double dt = r->time[f1] - r->time[f0];
  out->n_t1 = 0;
  for (int e = 0; e < r->ne; e++) {
    if (r->ev_time[e] <= r->time[f0] || r->ev_time[e] > r->time[f1])
      continue;
    const int *cc = r->ev_cells + 4 * e;
    const double *xy = r->ev_centers + 8 * e;
    lr_sym2 d = {0, 0, 0};
    double ex = 0, ey = 0;
    int nce = 0;
    for (int k = 0; k < 4; k++)
      if (cc[k] >= 0)
        ex += xy[2 * k], ey += xy[2 * k + 1], nce++;
    if (nce == 0)
      continue;
    ex /= nce, ey /= nce;
    if (cc[0] >= 0 && cc[1] >= 0) /* disappearing link */
      d = lr_sym2_add(d, lr_sym2_scale(lr_sym2_outer(xy[2] - xy[0], xy[3] - xy[1]), -1));
    if (cc[2] >= 0 && cc[3] >= 0) /* appearing link */
      d = lr_sym2_add(d, lr_sym2_outer(xy[6] - xy[4], xy[7] - xy[5]));
    out->n_t1++;
    for (int p = 0; p < np; p++)
      T[p] = lr_sym2_add(T[p], lr_sym2_scale(d, lr_kin_kernel(ex - pts[2 * p], ey - pts[2 * p + 1], sigma, cut)));
  }
  out->nsample = np;
  out->sample = pts;
  out->eps_dev = malloc((size_t)np * 3 * sizeof *out->eps_dev);
  out->rate_dev = malloc((size_t)np * 3 * sizeof *out->rate_dev);
  double *x = malloc((size_t)np * 3 * sizeof *x), *y = malloc((size_t)np * 3 * sizeof *y), el = 0;
  int n = 0, nel = 0;
  for (int p = 0; p < np && out->eps_dev && out->rate_dev && x && y; p++) {
    double k = frames_seen[p] ? 1.0 / frames_seen[p] : NAN;
    lr_sym2 ed = lr_sym2_dev(lr_sym2_scale(eps[p], k));
    lr_sym2 rate = links[p] > 0 && dt > 0
                       ? lr_kin_rearrangement_rate(lr_sym2_scale(M[p], k), lr_sym2_scale(T[p], 1 / (dt * links[p])))
                       : (lr_sym2){NAN, NAN, NAN};
    lr_sym2 rd = lr_sym2_dev(rate);
    double ev[3] = {ed.xx, ed.yy, ed.xy}, rv[3] = {rd.xx, rd.yy, rd.xy};
    for (int c = 0; c < 3; c++) {
      out->eps_dev[3 * p + c] = ev[c], out->rate_dev[3 * p + c] = rv[c];
      if (isfinite(ev[c]) && isfinite(rv[c]))
        x[n] = rv[c], y[n] = ev[c], n++;
    }
    if (frames_seen[p]) {
      el += lr_kin_elongation(lr_sym2_scale(I[p], k));
      nel++;
    }
  }
  out->n_points = n;
  out->elongation = nel ? el / nel : NAN;
  double b;
  out->tau_min = NAN, out->tau_r2 = NAN;
  if (out->n_t1 == 0)
    snprintf(out->note, sizeof out->note, "no topological change in the window: tau is undefined");
  else if (n < 2)
    snprintf(out->note, sizeof out->note, "fewer than 2 sample components: tau is undefined");
  else
    out->tau_min = 60 * lr_kin_slope(x, y, (size_t)n, o->intercept, &out->tau_r2, &b);
  free(x), free(y), free(nb_ptr), free(nb), free(vc), free(eps), free(M), free(I), free(T), free(links), free(poly), free(frames_seen);
  if (!out->eps_dev || !out->rate_dev)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  return LR_OK;
}
