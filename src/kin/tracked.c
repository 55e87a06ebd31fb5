/* Kinematic analysis of tracked cells (experiments): the shared field computation over the
   window's frames and the link changes between them. */
#include "kin/tracked.h"

#include "kin/fields.h"
#include "kin/tracks.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int lr_analysis_tracked(const char *cells, const char *links, double dt_min, double um_px, double m0_um,
                        const lr_analysis_options *o, lr_analysis *a, lr_error *err)
{
  lr_tracks t;
  memset(a, 0, sizeof *a);
  int st = lr_tracks_read(cells, links, dt_min, um_px, &t, err);
  if (st)
    return st;
  a->from_h = isnan(o->from_h) ? t.time[0] : o->from_h;
  a->to_h = isnan(o->to_h) ? t.time[t.nf - 1] : o->to_h;
  int f0, f1;
  if (lr_kin_window(t.time, t.nf, a->from_h, a->to_h, &f0, &f1)) {
    lr_tracks_free(&t);
    return lr_error_set(err, LR_EINVAL, "%s: the window %g to %g h holds fewer than 2 frames", cells,
                        a->from_h, a->to_h);
  }
  int np = o->npts;
  double *pts = malloc((size_t)(np > 0 ? np : 25) * 2 * sizeof *pts);
  lr_kin_link *sel = malloc((size_t)(t.nlink + 1) * sizeof *sel);
  if (!pts || !sel) {
    free(pts), free(sel), lr_tracks_free(&t);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  if (np > 0)
    memcpy(pts, o->pts, (size_t)np * 2 * sizeof *pts);
  else { /* a 5 x 5 grid over the first frame's cells */
    const lr_kin_frame *fr = &t.frame[f0];
    double x0 = INFINITY, x1 = -INFINITY, y0 = INFINITY, y1 = -INFINITY;
    for (int c = 0; c < fr->n; c++)
      x0 = fmin(x0, fr->xy[2 * c]), x1 = fmax(x1, fr->xy[2 * c]), y0 = fmin(y0, fr->xy[2 * c + 1]),
      y1 = fmax(y1, fr->xy[2 * c + 1]);
    np = 25;
    for (int i = 0; i < 5; i++)
      for (int j = 0; j < 5; j++) {
        pts[2 * (5 * i + j)] = x0 + (x1 - x0) * (i + 0.5) / 5;
        pts[2 * (5 * i + j) + 1] = y0 + (y1 - y0) * (j + 0.5) / 5;
      }
  }
  long nl = 0;
  for (long k = 0; k < t.nlink; k++)
    if (t.link_time[k] > t.time[f0] && t.link_time[k] <= t.time[f1])
      sel[nl++] = t.link[k];
  double sigma_um = o->sigma_cells * m0_um;
  lr_kin_field_options fo = {sigma_um, o->cutoff_sigmas * sigma_um, m0_um * m0_um, o->intercept};
  lr_kin_fields kf;
  st = lr_kin_fields_compute(t.frame + f0, f1 - f0 + 1, t.time[f1] - t.time[f0], sel, nl, pts, np, &fo, &kf, err);
  free(sel);
  lr_tracks_free(&t);
  if (st) {
    free(pts);
    return st;
  }
  a->omega[0] = a->omega[1] = a->v[0] = a->v[1] = a->v_mean = NAN;
  a->nsample = np, a->sample = pts, a->eps_dev = kf.eps_dev, a->rate_dev = kf.rate_dev;
  a->tau_min = kf.tau_min, a->tau_r2 = kf.tau_r2, a->n_points = kf.n_points, a->elongation = kf.elongation;
  a->total_dev = kf.total_dev, a->indirect_dev = kf.indirect_dev, a->tau_indirect_min = kf.tau_indirect_min;
  a->rearrangement_share = kf.rearrangement_share;
  a->velocity = kf.velocity;
  a->n_t1 = nl;
  a->no_rings = 1;
  snprintf(a->note, sizeof a->note, "%s", kf.note);
  return LR_OK;
}

