/* Kinematic fields by closed forms: a lattice that is not deformed uniformly, translated rigidly
   at speed V, has no strain rate, no rearrangement and no change of strain along the cells'
   paths, so the indirect rearrangement rate (total - D eps/Dt) must vanish, although the strain
   at a fixed point changes at V d eps/dx; a lattice at rest with a fixed strain has zero rates;
   a lattice stretched uniformly has the total strain rate of the stretch, and no indirect
   rearrangement rate even when stretched to twice its length; a texture that changes with no
   flow is all rearrangement, at -1/2 (M^-1 dM/dt); the velocity fit's intercept is the flow's
   velocity at the point in each. Two halves of the lattice that part rigidly have no strain rate
   by the cells' own gradients, where the plane through the cells' velocities sees a stretch;
   given the stretch's exact gradients, the cells' give its closed form. The share of the flow's
   strain rate that rearrangements carry is 0 for the stretch and undefined at rest. */
#include "kin/fields.h"
#include "kin/kinematics.h"
#include "tap.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>

enum { N = 30, NF = 11 };
static const double A = 10; /* lattice spacing, um */

/* A square lattice of N x N cells with 4 neighbours each (CSR); cut: no links between the
   halves i < N/2 and i >= N/2. */
static void lattice_links(int *ptr, int *nb, int cut)
{
  int k = 0;
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) {
      ptr[i * N + j] = k;
      int di[4] = {1, -1, 0, 0}, dj[4] = {0, 0, 1, -1};
      for (int d = 0; d < 4; d++) {
        int a = i + di[d], b = j + dj[d];
        if (a >= 0 && a < N && b >= 0 && b < N && !(cut && (a < N / 2) != (i < N / 2)))
          nb[k++] = a * N + b;
      }
    }
  ptr[N * N] = k;
}

static int no_flow; /* 1: the frames report the cells at rest, whatever their motion */

/* Frame f: x = X + ux(X, t), y = Y (1 + c X) scaled by (1 + rate t) along x; velocities exact. */
static void place(double *xy, double *v, double t, double V, double c, double rate)
{
  for (int i = 0; i < N; i++)
    for (int j = 0; j < N; j++) {
      double X = i * A, Y = j * A, s = 1 + rate * t;
      xy[2 * (i * N + j)] = X * s + V * t;
      xy[2 * (i * N + j) + 1] = Y * (1 + c * X);
      v[2 * (i * N + j)] = no_flow ? 0 : V + rate * X, v[2 * (i * N + j) + 1] = 0;
    }
}

/* The fields at (px, py) over the NF frames fr of one hour, the kernel and M0 the lattice's. */
static lr_kin_fields compute_at(const lr_kin_frame *fr, double px, double py)
{
  double pt[2] = {px, py};
  lr_kin_field_options o = {A, 3 * A, A * A, 0};
  lr_kin_fields out;
  lr_error err;
  if (lr_kin_fields_compute(fr, NF, 1, NULL, 0, pt, 1, &o, &out, &err))
    printf("# lr_kin_fields_compute: %s\n", err.msg), exit(1);
  return out;
}

/* The fields at the lattice's centre (shifted by dx along x) over NF frames in one hour. */
static lr_kin_fields fields_at(double V, double c, double rate, double *xy, double *v, int *ptr, int *nb, double dx)
{
  lr_kin_frame fr[NF];
  for (int f = 0; f < NF; f++) {
    double t = f / (NF - 1.0);
    place(xy + 2 * N * N * f, v + 2 * N * N * f, t, V, c, rate);
    fr[f] = (lr_kin_frame){N * N, xy + 2 * N * N * f, ptr, nb, NULL, NULL, v + 2 * N * N * f, t, NULL};
  }
  return compute_at(fr, N * A / 2 + dx, N * A / 2 * (1 + c * N * A / 2));
}

static lr_kin_fields fields(double V, double c, double rate, double *xy, double *v, int *ptr, int *nb)
{
  return fields_at(V, c, rate, xy, v, ptr, nb, 0);
}

/* The halves i < N/2 and i >= N/2 of the lattice at rest (not linked to each other) parting at
   -U and +U along x, the cells' own gradients in grad (each rigid: 0) unless it is NULL; the
   fields at the point between the halves. */
static lr_kin_fields parting(double U, double *grad, double *xy, double *v, int *ptr, int *nb)
{
  lr_kin_frame fr[NF];
  for (int f = 0; f < NF; f++) {
    double t = f / (NF - 1.0), *x = xy + 2 * N * N * f, *u = v + 2 * N * N * f;
    for (int c = 0; c < N * N; c++) {
      double side = c / N < N / 2 ? -1 : 1;
      x[2 * c] = (c / N) * A + side * U * t, x[2 * c + 1] = (c % N) * A;
      u[2 * c] = side * U, u[2 * c + 1] = 0;
    }
    for (int k = 0; grad && k < 4 * N * N; k++)
      grad[4 * N * N * f + k] = 0;
    fr[f] = (lr_kin_frame){N * N, x, ptr, nb, NULL, NULL, u, t, grad ? grad + 4 * N * N * f : NULL};
  }
  return compute_at(fr, (N / 2 - 0.5) * A, N * A / 2);
}

/* The uniform stretch of fields() with each cell's exact gradient dv_x/dx = r / (1 + r t) given. */
static lr_kin_fields stretch_by_cells(double r, double *grad, double *xy, double *v, int *ptr, int *nb)
{
  lr_kin_frame fr[NF];
  for (int f = 0; f < NF; f++) {
    double t = f / (NF - 1.0);
    place(xy + 2 * N * N * f, v + 2 * N * N * f, t, 0, 0, r);
    for (int c = 0; c < N * N; c++) {
      double *g = grad + 4 * (N * N * f + c);
      g[0] = r / (1 + r * t), g[1] = g[2] = g[3] = 0;
    }
    fr[f] = (lr_kin_frame){N * N, xy + 2 * N * N * f, ptr, nb, NULL, NULL, v + 2 * N * N * f, t, grad + 4 * N * N * f};
  }
  return compute_at(fr, N * A / 2, N * A / 2);
}

int main(void)
{
  double *xy = malloc(sizeof(double) * 2 * N * N * NF), *v = malloc(sizeof(double) * 2 * N * N * NF);
  int *ptr = malloc(sizeof(int) * (N * N + 1)), *nb = malloc(sizeof(int) * 4 * N * N);
  lattice_links(ptr, nb, 0);
  double V = 20, c = 0.004;

  /* the strain of the lattice at rest, and its x-gradient by finite differences of the field */
  lr_kin_fields rest = fields(0, c, 0, xy, v, ptr, nb);
  static const char *const at_rest[3][2] = {{"at rest: total xx = 0", "at rest: indirect xx = 0"},
                                             {"at rest: total yy = 0", "at rest: indirect yy = 0"},
                                             {"at rest: total xy = 0", "at rest: indirect xy = 0"}};
  for (int k = 0; k < 3; k++) {
    tap_close(rest.total_dev[k], 0, 1e-12, at_rest[k][0]);
    tap_close(rest.indirect_dev[k], 0, 1e-12, at_rest[k][1]);
  }
  tap_ok(fabs(rest.eps_dev[0]) > 1e-2, "the lattice is strained (|eps_dev xx| > 0.01)");
  tap_ok(isnan(rest.rearrangement_share), "at rest: no strain rate, so the rearrangements' share is NaN");
  tap_close(rest.velocity[0], 0, 1e-12, "at rest: vx = 0");
  tap_close(rest.velocity[1], 0, 1e-12, "at rest: vy = 0");
  /* d eps_dev,xx / dx at the point, by central differences of the field at rest */
  double h = 0.5 * A;
  lr_kin_fields left = fields_at(0, c, 0, xy, v, ptr, nb, -h), right = fields_at(0, c, 0, xy, v, ptr, nb, h);
  double dedx = (right.eps_dev[0] - left.eps_dev[0]) / (2 * h);
  lr_kin_fields_free(&left), lr_kin_fields_free(&right);

  /* translated rigidly: the strain at the fixed point changes at about V d eps/dx, yet the
     cells' strain does not change along their paths */
  lr_kin_fields moving = fields(V, c, 0, xy, v, ptr, nb);
  tap_close(moving.total_dev[0], 0, 1e-9, "rigid translation: total xx = 0");
  tap_close(moving.total_dev[2], 0, 1e-9, "rigid translation: total xy = 0");
  tap_close(moving.velocity[0], V, 1e-9, "rigid translation: vx = V");
  tap_close(moving.velocity[1], 0, 1e-9, "rigid translation: vy = 0");
  tap_ok(fabs(V * dedx) > 1e-3, "the strain at the fixed point changes (|V d eps_xx/dx| > 1e-3 1/h)");
  tap_close(moving.indirect_dev[0], 0, 0.1 * fabs(V * dedx), "rigid translation: indirect xx = 0 to 10% of V d eps/dx");
  tap_close(moving.indirect_dev[2], 0, 0.1 * fabs(V * dedx), "rigid translation: indirect xy = 0 to 10% of V d eps/dx");
  lr_kin_fields_free(&rest), lr_kin_fields_free(&moving);

  /* uniform stretch x = X (1 + r t) of a lattice without gradient (c = 0): dv_x/dx = r / (1 + r t),
     so the frames' mean deviatoric xx is the mean of r / (2 (1 + r t)) */
  double r = 0.1, want = 0;
  for (int f = 0; f < NF; f++)
    want += r / (2 * (1 + r * f / (NF - 1.0))) / NF;
  lr_kin_fields stretch = fields(0, 0, r, xy, v, ptr, nb);
  tap_close(stretch.total_dev[0], want, 1e-9, "uniform stretch: total_dev xx = mean r / (2 (1 + r t))");
  tap_close(stretch.total_dev[1], -want, 1e-9, "uniform stretch: total_dev yy = -total_dev xx");
  /* the point x = N A / 2 moves with the stretch at r x / (1 + r t) */
  double vwant = 0;
  for (int f = 0; f < NF; f++)
    vwant += r * (N * A / 2) / (1 + r * f / (NF - 1.0)) / NF;
  tap_close(stretch.velocity[0], vwant, 1e-9, "uniform stretch: vx = mean r x / (1 + r t)");
  tap_close(stretch.velocity[1], 0, 1e-9, "uniform stretch: vy = 0");
  tap_close(stretch.rearrangement_share, 0, 1e-12, "uniform stretch, no link changes: rearrangements' share 0");
  lr_kin_fields_free(&stretch);
  /* a stretch to twice the length in the hour, without rearrangement: the texture's strain
     eps_xx = ((1 + r t)^2 / 2 - 1) / 2 changes at r (1 + r t) / 2, not at the flow's sym G =
     r / (1 + r t) (which the first-order rate would take for all of it), so the indirect
     rearrangement rate must vanish at every order */
  stretch = fields(0, 0, 1, xy, v, ptr, nb);
  tap_close(stretch.indirect_dev[0], 0, 1e-9, "stretch to twice the length: indirect xx = 0");
  tap_close(stretch.indirect_dev[2], 0, 1e-9, "stretch to twice the length: indirect xy = 0");
  tap_ok(fabs(stretch.total_dev[0]) > 0.1, "and the flow's strain rate is not (|total_dev xx| > 0.1 1/h)");
  lr_kin_fields_free(&stretch);
  /* the same texture change without a flow: all of it is the rearrangements', and -1/2
     (M^-1 .)_sym makes it a rate as for T: with M_xx = A^2 (1 + r t)^2 / 2 and M_yy fixed, the
     deviatoric xx is -1/4 of the slope of M_xx over its mean, -(2 r + r^2) / (4 mean (1 + r t)^2)
     (the slope of (1 + r t)^2 over frames symmetric about t = 1/2 is 2 r + r^2) */
  no_flow = 1;
  stretch = fields(0, 0, 1, xy, v, ptr, nb);
  no_flow = 0;
  double s2 = 0;
  for (int f = 0; f < NF; f++)
    s2 += pow(1 + f / (NF - 1.0), 2) / NF;
  tap_close(stretch.indirect_dev[0], -3 / (4 * s2), 1e-9,
            "texture stretched without a flow: indirect xx = -1/2 (M^-1 dM/dt) dev");
  lr_kin_fields_free(&stretch);

  /* two halves parting rigidly at -U and +U: the cells' own gradients see no strain rate, the
     plane fitted through the cells' velocities across the gap does */
  double U = 5, *grad = malloc(sizeof(double) * 4 * N * N * NF);
  lattice_links(ptr, nb, 1);
  lr_kin_fields apart = parting(U, grad, xy, v, ptr, nb);
  tap_close(apart.total_dev[0], 0, 1e-12, "halves parting, the cells' gradients: total xx = 0");
  tap_close(apart.velocity[0], 0, 1e-9, "halves parting: vx = 0 between them (the plane's intercept)");
  lr_kin_fields_free(&apart);
  apart = parting(U, NULL, xy, v, ptr, nb);
  tap_ok(apart.total_dev[0] > 0.25 * U / A, "halves parting, the plane: total xx > U / (4 A) (it sees a stretch)");
  lr_kin_fields_free(&apart);
  lattice_links(ptr, nb, 0);
  stretch = stretch_by_cells(r, grad, xy, v, ptr, nb);
  tap_close(stretch.total_dev[0], want, 1e-12,
            "uniform stretch by the cells' gradients: total_dev xx = mean r / (2 (1 + r t))");
  tap_close(stretch.indirect_dev[0], 0, 1e-9, "uniform stretch by the cells' gradients: indirect xx = 0");
  lr_kin_fields_free(&stretch);
  free(grad), free(xy), free(v), free(ptr), free(nb);

  /* sqrt((3^2 + 4^2) / (6^2 + 8^2)) = 1/2, the entry without a rate left out */
  double rate[4] = {3, NAN, 0, 4}, total[4] = {6, 1, 0, 8};
  tap_close(lr_kin_rate_share(rate, total, 4), 0.5, 1e-15, "rate share of (3, -, 0, 4) in (6, 1, 0, 8): 1/2");
  tap_ok(isnan(lr_kin_rate_share(rate, (double[4]){0, 0, 0, 0}, 4)), "rate share of a zero strain rate: NaN");
  return tap_done();
}
