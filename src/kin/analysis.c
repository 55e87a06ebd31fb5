/* Kinematic analysis of a simulated run. */
#include "kin/analysis.h"

#include "kin/fields.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void lr_analysis_free(lr_analysis *a)
{
  free(a->sample), free(a->eps_dev), free(a->rate_dev), free(a->total_dev), free(a->indirect_dev), free(a->velocity);
  free(a->rings);
  a->sample = a->eps_dev = a->rate_dev = a->total_dev = a->indirect_dev = a->velocity = a->rings = NULL;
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

/* A double ring: a grid across the contact; any other pattern: 16 points on each ring's
   mid-radius (every ring of a concentric run). NULL when out of memory. */
static double *default_points(const lr_run *r, double L, int *n)
{
  double *pts;
  *n = 0;
  if (!strcmp(r->geometry, "double") && r->nr == 2) {
    if (!(pts = malloc(5 * 7 * 2 * sizeof *pts)))
      return NULL;
    double mx = 0.5 * (r->ring_center[0] + r->ring_center[2]), my = 0.5 * (r->ring_center[1] + r->ring_center[3]);
    for (int i = -2; i <= 2; i++)
      for (int j = -3; j <= 3; j++) {
        pts[2 * *n] = mx + 0.5 * L * i, pts[2 * *n + 1] = my + L * j;
        (*n)++;
      }
    return pts;
  }
  if (!(pts = malloc((size_t)(r->nr > 0 ? r->nr : 1) * 16 * 2 * sizeof *pts)))
    return NULL;
  for (int ring = 0; ring < r->nr; ring++) {
    double rm = 0.5 * (r->ring_rin[ring] + r->ring_rout[ring]);
    for (int k = 0; k < 16; k++, (*n)++) {
      pts[2 * *n] = r->ring_center[2 * ring] + rm * cos(2 * M_PI * k / 16);
      pts[2 * *n + 1] = r->ring_center[2 * ring + 1] + rm * sin(2 * M_PI * k / 16);
    }
  }
  return pts;
}

/* Ring velocities over frames f0..f1 (nw of them) and the double ring's mode. */
static int ring_velocities(const lr_run *r, int f0, int f1, lr_analysis *out, lr_error *err)
{
  int nw = f1 - f0 + 1;
  double *w = malloc((size_t)nw * (r->nr > 2 ? r->nr : 2) * sizeof *w);
  out->rings = malloc((size_t)(r->nr > 0 ? r->nr : 1) * 6 * sizeof *out->rings);
  if (!w || !out->rings) {
    free(w);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  out->v_mean = 0;
  out->nrings = r->nr;
  for (int k = 0; k < 2; k++)
    out->omega[k] = out->v[k] = NAN;
  for (int k = 0; k < r->nr; k++) {
    double s = 0, *row = out->rings + 6 * k, *wk = w + (size_t)k * nw;
    for (int f = f0; f <= f1; f++)
      s += (wk[f - f0] = r->omega[(size_t)f * r->nr + k]);
    double rr = sqrt(0.5 * (r->ring_rin[k] * r->ring_rin[k] + r->ring_rout[k] * r->ring_rout[k]));
    row[0] = r->ring_rin[k], row[1] = r->ring_rout[k], row[2] = rr, row[3] = s / nw;
    row[4] = fabs(row[3]) * rr, row[5] = lr_kin_ring_agreement(wk, (size_t)nw);
    if (k < 2) {
      out->omega[k] = row[3], out->v[k] = row[4];
      out->v_mean += out->v[k] / (r->nr < 2 ? r->nr : 2);
    }
  }
  snprintf(out->geometry, sizeof out->geometry, "%s", r->geometry);
  out->has_mode = r->nr == 2 && !strcmp(r->geometry, "double"); /* concentric rings do not touch */
  if (out->has_mode)
    out->mode = lr_kin_mode(w, w + nw, (size_t)nw);
  free(w);
  return LR_OK;
}

/* The window's frames for the fields: centres, neighbours (cells sharing an edge), outlines. */
typedef struct {
  lr_kin_frame *fr;
  int *nbp, *nb, *vc, *pp;
  double *poly, *grad, *pv; /* outlines; the cells' velocity gradients and one outline's velocities */
} window_frames;

static void window_free(window_frames *w)
{
  free(w->fr), free(w->nbp), free(w->nb), free(w->vc), free(w->pp), free(w->poly), free(w->grad), free(w->pv);
}

/* Frame f's cells' velocity gradients from their outlines' vertex velocities into g (4 nc). */
static void cell_gradients(const lr_run *r, int f, const double *poly, double *pv, double *g)
{
  const int *ptr = r->ptr + (size_t)f * (r->nc + 1), *idx = r->index + r->start[f];
  const double *vv = r->vertex_velocity + (size_t)f * r->nv * 2;
  for (int c = 0; c < r->nc; c++) {
    int n = ptr[c + 1] - ptr[c];
    for (int k = 0; k < n; k++)
      pv[2 * k] = vv[2 * idx[ptr[c] + k]], pv[2 * k + 1] = vv[2 * idx[ptr[c] + k] + 1];
    lr_kin_cell_gradient(poly + 2 * ptr[c], pv, n, g + 4 * (size_t)c);
  }
}

static int window_build(const lr_run *r, int f0, int f1, window_frames *w, lr_error *err)
{
  int nw = f1 - f0 + 1;
  long total = 0, used = 0;
  for (int f = f0; f <= f1; f++)
    total += r->ptr[(size_t)f * (r->nc + 1) + r->nc];
  w->fr = calloc((size_t)nw, sizeof *w->fr);
  w->nbp = malloc((size_t)nw * (r->nc + 1) * sizeof *w->nbp), w->nb = malloc((size_t)nw * r->nc * 24 * sizeof *w->nb);
  w->vc = malloc((size_t)r->nv * 3 * sizeof *w->vc), w->pp = malloc((size_t)nw * (r->nc + 1) * sizeof *w->pp);
  w->poly = malloc((size_t)(total + 1) * 2 * sizeof *w->poly);
  if (r->vertex_velocity) {
    w->grad = malloc((size_t)nw * r->nc * 4 * sizeof *w->grad);
    w->pv = malloc((size_t)r->nv * 2 * sizeof *w->pv); /* a cell has at most nv vertices */
  }
  if (!w->fr || !w->nbp || !w->nb || !w->vc || !w->pp || !w->poly || (r->vertex_velocity && (!w->grad || !w->pv)))
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  for (int f = f0; f <= f1; f++) {
    int i = f - f0, *fnbp = w->nbp + (size_t)i * (r->nc + 1), *fnb = w->nb + (size_t)i * r->nc * 24;
    int *fpp = w->pp + (size_t)i * (r->nc + 1);
    neighbours(r, f, fnbp, fnb, w->vc);
    const int *ptr = r->ptr + (size_t)f * (r->nc + 1), *idx = r->index + r->start[f];
    const double *vx = r->vertex + (size_t)f * r->nv * 2;
    for (int c = 0; c <= r->nc; c++)
      fpp[c] = ptr[c];
    for (int k = 0; k < ptr[r->nc]; k++)
      w->poly[2 * (used + k)] = vx[2 * idx[k]], w->poly[2 * (used + k) + 1] = vx[2 * idx[k] + 1];
    double *grad = w->grad ? w->grad + (size_t)i * r->nc * 4 : NULL;
    if (grad)
      cell_gradients(r, f, w->poly + 2 * used, w->pv, grad);
    w->fr[i] = (lr_kin_frame){r->nc, r->center + (size_t)f * r->nc * 2, fnbp, fnb, fpp, w->poly + 2 * used,
                              r->velocity + (size_t)f * r->nc * 2, r->time[f], grad};
    used += ptr[r->nc];
  }
  return LR_OK;
}

/* The link changes of the window's events (into links, room for 2 ne), placed at the mean of
   the cells' centres; counts the events in out->n_t1. Returns the number of links. */
static long window_links(const lr_run *r, int f0, int f1, lr_kin_link *links, lr_analysis *out)
{
  long nl = 0;
  out->n_t1 = 0;
  for (int e = 0; e < r->ne; e++) {
    if (r->ev_time[e] <= r->time[f0] || r->ev_time[e] > r->time[f1])
      continue;
    const int *cc = r->ev_cells + 4 * e;
    const double *xy = r->ev_centers + 8 * e;
    double ex = 0, ey = 0;
    int nce = 0;
    for (int k = 0; k < 4; k++)
      if (cc[k] >= 0)
        ex += xy[2 * k], ey += xy[2 * k + 1], nce++;
    if (nce == 0)
      continue;
    out->n_t1++;
    if (cc[0] >= 0 && cc[1] >= 0)
      links[nl++] = (lr_kin_link){ex / nce, ey / nce, xy[2] - xy[0], xy[3] - xy[1], 0};
    if (cc[2] >= 0 && cc[3] >= 0)
      links[nl++] = (lr_kin_link){ex / nce, ey / nce, xy[6] - xy[4], xy[7] - xy[5], 1};
  }
  return nl;
}

/* Whether c is among a's neighbours in frame f before position end (end < 0: anywhere). */
static int is_neighbour(const lr_kin_frame *f, int a, int c, int end)
{
  for (int k = f->nb_ptr[a]; k < (end < 0 ? f->nb_ptr[a + 1] : end); k++)
    if (f->nb[k] == c)
      return 1;
  return 0;
}

/* The links that differ between frames `every` apart (from the first), each at its
   frame's positions: a link of the earlier frame missing from the later one disappeared, one
   of the later frame missing from the earlier appeared. Into *links (allocated); returns their
   number, or -1 when out of memory. */
static long frame_links(const lr_kin_frame *fr, int nf, int every, lr_kin_link **links)
{
  long nl = 0, cap = 1024;
  lr_kin_link *l = malloc((size_t)cap * sizeof *l);
  for (int i = every; i < nf && l; i += every)
    for (int appeared = 0; appeared < 2 && l; appeared++) {
      const lr_kin_frame *g = &fr[appeared ? i : i - every], *h = &fr[appeared ? i - every : i];
      for (int a = 0; a < g->n && l; a++)
        for (int k = g->nb_ptr[a]; k < g->nb_ptr[a + 1]; k++) {
          int c = g->nb[k];
          if (c <= a || is_neighbour(g, a, c, k) || is_neighbour(h, a, c, -1))
            continue;
          if (nl == cap) {
            lr_kin_link *m = realloc(l, (size_t)(cap *= 2) * sizeof *l);
            if (!m) {
              free(l), l = NULL;
              break;
            }
            l = m;
          }
          const double *pa = g->xy + 2 * a, *pc = g->xy + 2 * c;
          l[nl++] = (lr_kin_link){0.5 * (pa[0] + pc[0]), 0.5 * (pa[1] + pc[1]), pc[0] - pa[0], pc[1] - pa[1], appeared};
        }
    }
  *links = l;
  return l ? nl : -1;
}

void lr_analysis_window_bounds(const lr_analysis_options *o, double t_end, double *from, double *to)
{
  *from = isnan(o->from_h) ? 0.5 * t_end : o->from_h;
  *to = isnan(o->to_h) ? t_end : o->to_h;
}

/* The window of o over frames at time[nf]: its bounds and first and last frames; an error when
   it holds fewer than 2 frames, or fewer than frame_links + 1. */
static int window(const double *time, int nf, const lr_analysis_options *o, double *from, double *to, int *f0,
                  int *f1, lr_error *err)
{
  double tend = nf > 0 ? time[nf - 1] : 0;
  lr_analysis_window_bounds(o, tend, from, to);
  if (lr_kin_window(time, nf, *from, *to, f0, f1))
    return lr_error_set(err, LR_EINVAL, "the window %g to %g h holds fewer than 2 frames (run: 0 to %g h)", *from,
                        *to, tend);
  if (o->frame_links > *f1 - *f0)
    return lr_error_set(err, LR_EINVAL, "link changes every %d frames: the window holds only %d frames",
                        o->frame_links, *f1 - *f0 + 1);
  return LR_OK;
}

int lr_analysis_check_window(const double *time, int nf, const lr_analysis_options *o, lr_error *err)
{
  double from, to;
  int f0, f1;
  return window(time, nf, o, &from, &to, &f0, &f1, err);
}

int lr_analysis_run(const lr_run *r, const lr_analysis_options *o, lr_analysis *out, lr_error *err)
{
  memset(out, 0, sizeof *out);
  int f0, f1, st = window(r->time, r->nf, o, &out->from_h, &out->to_h, &f0, &f1, err);
  if (st)
    return st;
  st = ring_velocities(r, f0, f1, out, err);
  if (st)
    return st;
  double L = sqrt(r->cell_area);
  lr_kin_field_options fo = {o->sigma_cells * L, o->cutoff_sigmas * o->sigma_cells * L,
                             lr_kin_hex_m0(r->cell_area), o->intercept};
  int np = o->npts;
  double *pts = np > 0 ? malloc((size_t)np * 2 * sizeof *pts) : default_points(r, L, &np);
  if (pts && o->npts > 0)
    memcpy(pts, o->pts, (size_t)np * 2 * sizeof *pts);
  window_frames w = {0};
  lr_kin_link *links = malloc((size_t)(2 * r->ne + 1) * sizeof *links);
  if (!pts || !links)
    st = lr_error_set(err, LR_ENOMEM, "out of memory");
  if (!st)
    st = window_build(r, f0, f1, &w, err);
  lr_kin_fields kf;
  long nl = st ? 0 : window_links(r, f0, f1, links, out);
  double duration = r->time[f1] - r->time[f0];
  if (!st && o->frame_links > 0) {
    int k = o->frame_links, last = f0 + (f1 - f0) / k * k; /* the last frame compared */
    duration = r->time[last] - r->time[f0];
    free(links);
    if ((nl = frame_links(w.fr, f1 - f0 + 1, k, &links)) < 0)
      st = lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  if (!st)
    st = lr_kin_fields_compute(w.fr, f1 - f0 + 1, duration, links, nl, pts, np, &fo, &kf, err);
  window_free(&w), free(links);
  if (st) {
    free(pts);
    return st;
  }
  out->nsample = np;
  out->sample = pts;
  out->eps_dev = kf.eps_dev;
  out->rate_dev = kf.rate_dev;
  out->tau_min = kf.tau_min, out->tau_r2 = kf.tau_r2, out->n_points = kf.n_points;
  out->elongation = kf.elongation;
  out->total_dev = kf.total_dev, out->indirect_dev = kf.indirect_dev, out->tau_indirect_min = kf.tau_indirect_min;
  out->rearrangement_share = kf.rearrangement_share;
  out->velocity = kf.velocity;
  snprintf(out->note, sizeof out->note, "%s", kf.note[0] || r->vertex_velocity ? kf.note
           : "no /frames/vertex_velocity (a file written before rheo-sim recorded it): the flow's "
             "gradient is the plane through the cells' velocities");
  return LR_OK;
}

const char *const lr_analysis_summary_names[LR_ANALYSIS_NSUMMARY] = {
    "mode", "omega1", "omega2", "v1", "v2", "v_mean", "tau_min", "tau_r2", "n_points", "elongation",
    "n_t1", "from_h", "to_h", "tau_indirect_min", "rearrangement_share"};

int lr_analysis_summary_column(const char *name)
{
  for (int k = 0; k < LR_ANALYSIS_NSUMMARY; k++)
    if (!strcmp(lr_analysis_summary_names[k], name))
      return k;
  return -1;
}

void lr_analysis_summary(const lr_analysis *a, double *v)
{
  double row[LR_ANALYSIS_NSUMMARY] = {a->has_mode ? (double)a->mode : NAN, a->omega[0], a->omega[1], a->v[0],
                                      a->v[1], a->v_mean, a->tau_min, a->tau_r2, (double)a->n_points,
                                      a->elongation, (double)a->n_t1, a->from_h, a->to_h, a->tau_indirect_min,
                                      a->rearrangement_share};
  memcpy(v, row, sizeof row);
}

const char *lr_analysis_mode_text(const lr_analysis *a)
{
  return a->has_mode ? lr_kin_mode_name(a->mode) : a->no_rings ? "-" : a->geometry;
}

const char *const lr_analysis_option_names[LR_ANALYSIS_NOPTIONS] = {
    "sigma_cells", "cutoff_sigmas", "intercept", "frame_links", "ring_velocity_by_band", "flow_gradient_by_cells"};

void lr_analysis_option_values(const lr_analysis_options *o, double *v)
{
  v[0] = o->sigma_cells, v[1] = o->cutoff_sigmas, v[2] = o->intercept, v[3] = o->frame_links, v[4] = 1, v[5] = 1;
}

void lr_analysis_option_args(const lr_analysis_options *o, char *buf, size_t len)
{
  size_t n = 0;
  buf[0] = '\0';
  if (!isnan(o->from_h))
    n += (size_t)snprintf(buf + n, len - n, " --from %.17g", o->from_h);
  if (!isnan(o->to_h) && n < len)
    n += (size_t)snprintf(buf + n, len - n, " --to %.17g", o->to_h);
  if (n < len)
    n += (size_t)snprintf(buf + n, len - n, " --sigma %.17g --cutoff %.17g%s", o->sigma_cells, o->cutoff_sigmas,
                          o->intercept ? " --intercept" : "");
  if (o->frame_links && n < len)
    snprintf(buf + n, len - n, " --frame-links %d", o->frame_links);
}

int lr_analysis_store(const char *path, const lr_analysis *a, const lr_analysis_options *o, lr_error *err)
{
  enum { N = LR_ANALYSIS_NSUMMARY + LR_ANALYSIS_NOPTIONS };
  double vals[N], *fl = malloc(((size_t)a->nsample * 3 * 7 + 1) * sizeof *fl);
  const char *names[N];
  if (!fl)
    return lr_error_set(err, LR_ENOMEM, "%s: out of memory for the analysis fields", path);
  lr_analysis_summary(a, vals);
  lr_analysis_option_values(o, vals + LR_ANALYSIS_NSUMMARY);
  memcpy(names, lr_analysis_summary_names, sizeof lr_analysis_summary_names);
  memcpy(names + LR_ANALYSIS_NSUMMARY, lr_analysis_option_names, sizeof lr_analysis_option_names);
  for (int p = 0; p < a->nsample; p++)
    for (int k = 0; k < 3; k++) {
      double *row = fl + 7 * (3 * p + k);
      row[0] = a->sample[2 * p], row[1] = a->sample[2 * p + 1], row[2] = k;
      row[3] = a->eps_dev[3 * p + k], row[4] = a->rate_dev[3 * p + k];
      row[5] = a->total_dev[3 * p + k], row[6] = a->indirect_dev[3 * p + k];
    }
  int st = lr_run_write_analysis(path, names, vals, N, fl, 3 * a->nsample, 7, err);
  free(fl);
  return st;
}
