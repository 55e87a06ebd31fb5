/* Rearrangements counted from the logged events against those counted between frames
   (lr_analysis_options.frame_links), on a hand-built run of four cells: left and right share
   the vertical central edge, top and bottom touch only at its ends; a T1 turns it into a
   horizontal edge between top and bottom. The lost link (left-right) is along x and the new
   one (top-bottom) along y, both centred on the origin in either count, so the two counts give
   the same fields, with epsdot_r,xx > 0 (the sign check of src/DESIGN.md, section 4). When a
   third frame has the first frame's neighbours again (the T1 undone, the cells moved apart),
   frames two apart show no change at all, and consecutive frames a net lost link along y and
   gained link along x, so epsdot_r,xx < 0. */
#include "kin/analysis.h"
#include "tap.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

enum { NC = 4, NV = 10, L = 0, R = 1, T = 2, B = 3 };
enum { V0, V1, TL, TR, BL, BR, T1V, T2V, B1V, B2V };

/* Vertex positions of the two topologies (a = half the central edge). */
static void place(double *x, int after)
{
  const double a = 0.5;
  double p[NV][2] = {{0, a}, {0, -a}, {-2, 2}, {2, 2}, {-2, -2}, {2, -2}, {2, 4}, {-2, 4}, {-2, -4}, {2, -4}};
  if (after)
    p[V0][0] = -a, p[V0][1] = 0, p[V1][0] = a, p[V1][1] = 0;
  memcpy(x, p, sizeof p);
}

/* The cells' counter-clockwise outlines; returns the number of indices written. */
static int outlines(int *ptr, int *idx, int after)
{
  static const int before_l[] = {V1, V0, TL, BL}, before_r[] = {V0, V1, BR, TR};
  static const int before_t[] = {TL, V0, TR, T1V, T2V}, before_b[] = {BR, V1, BL, B1V, B2V};
  static const int after_l[] = {TL, BL, V0}, after_r[] = {BR, TR, V1};
  static const int after_t[] = {TL, V0, V1, TR, T1V, T2V}, after_b[] = {BR, V1, V0, BL, B1V, B2V};
  const int *cell[NC] = {after ? after_l : before_l, after ? after_r : before_r, after ? after_t : before_t,
                         after ? after_b : before_b};
  int len[NC] = {after ? 3 : 4, after ? 3 : 4, after ? 6 : 5, after ? 6 : 5}, n = 0;
  for (int c = 0; c < NC; c++) {
    ptr[c] = n;
    for (int k = 0; k < len[c]; k++)
      idx[n++] = cell[c][k];
  }
  ptr[NC] = n;
  return n;
}

typedef struct {
  lr_run run;
  double time[3], center[3 * NC * 2], velocity[3 * NC * 2], vertex[3 * NV * 2];
  int ptr[3 * (NC + 1)], index[3 * 24];
  long long start[3];
  double ev_time[2], ev_centers[16];
  int ev_cells[8];
} toy_run;

/* Frames at 0, 1 (after the T1 at 0.5) and, with three frames, 2 (the T1 undone at 1.5, the
   left and right cells a third further apart). */
static void build(toy_run *t, int nf)
{
  memset(t, 0, sizeof *t);
  double c0[NC][2] = {{-1.5, 0}, {1.5, 0}, {0, 2.5}, {0, -2.5}};
  long long used = 0;
  for (int f = 0; f < nf; f++) {
    t->time[f] = f;
    memcpy(t->center + f * NC * 2, c0, sizeof c0);
    if (f == 2)
      t->center[f * NC * 2 + 2 * L] = -2, t->center[f * NC * 2 + 2 * R] = 2;
    place(t->vertex + f * NV * 2, f == 1);
    t->start[f] = used;
    used += outlines(t->ptr + f * (NC + 1), t->index + used, f == 1);
  }
  int cells[8] = {L, R, T, B, T, B, L, R};
  memcpy(t->ev_cells, cells, sizeof cells);
  for (int e = 0; e < nf - 1; e++) {
    t->ev_time[e] = e + 0.5;
    const double *c = t->center + (e + 1) * NC * 2;
    for (int k = 0; k < 4; k++) {
      const double *ck = c + 2 * cells[4 * e + k];
      t->ev_centers[8 * e + 2 * k] = ck[0], t->ev_centers[8 * e + 2 * k + 1] = ck[1];
    }
  }
  t->run = (lr_run){.geometry = "disk", .complete = 1, .nv = NV, .nc = NC, .nr = 0, .nf = nf, .ne = nf - 1,
                    .cell_area = 12, .time = t->time, .center = t->center, .velocity = t->velocity,
                    .vertex = t->vertex, .ptr = t->ptr, .start = t->start, .index = t->index,
                    .ev_time = t->ev_time, .ev_cells = t->ev_cells, .ev_centers = t->ev_centers};
}

static int analyse(const toy_run *t, int frame_links, double *rate, lr_error *err)
{
  double origin[2] = {0, 0};
  lr_analysis_options o = {.from_h = 0, .to_h = t->run.nf - 1, .sigma_cells = 0.75, .cutoff_sigmas = 3,
                           .npts = 1, .pts = origin, .frame_links = frame_links};
  lr_analysis a;
  int st = lr_analysis_run(&t->run, &o, &a, err);
  if (!st)
    memcpy(rate, a.rate_dev, 3 * sizeof *rate);
  lr_analysis_free(&a);
  return st;
}

static void check(int cond, const char *fmt, double x, const char *msg)
{
  char name[512];
  if (msg)
    snprintf(name, sizeof name, fmt, msg);
  else
    snprintf(name, sizeof name, fmt, x);
  tap_ok(cond, name);
}

int main(void)
{
  static toy_run t;
  lr_error err = {""};
  double ev[3], fr[3], fr2[3];
  build(&t, 2);
  int st = analyse(&t, 0, ev, &err) || analyse(&t, 1, fr, &err);
  check(!st, "a T1 between two frames: both counts run%s", 0, err.msg[0] ? err.msg : "");
  check(ev[0] > 0 && ev[1] < 0, "the logged T1 (lost link along x, new along y): epsdot_r,xx %.4g > 0", ev[0], NULL);
  check(fabs(fr[0] - ev[0]) <= 1e-12 * fabs(ev[0]) && fabs(fr[2] - ev[2]) <= 1e-12 * fabs(ev[0]),
        "counted between the frames: the same rate (xx %.15g)", fr[0], NULL);
  build(&t, 3);
  st = analyse(&t, 2, fr2, &err) || analyse(&t, 1, fr, &err);
  check(!st, "the T1 undone by a third frame: both counts run%s", 0, err.msg[0] ? err.msg : "");
  tap_ok(fr2[0] == 0 && fr2[1] == 0 && fr2[2] == 0, "frames two apart have the same neighbours: no rearrangement");
  check(fr[0] < 0, "consecutive frames: the left-right link is back and longer, epsdot_r,xx %.4g < 0", fr[0], NULL);
  st = analyse(&t, 3, fr, &err);
  check(st == LR_EINVAL && strstr(err.msg, "every 3 frames"), "more frames apart than the window holds: %s", 0,
        err.msg);
  return tap_done();
}
