/* Benchmark of the simulator: cell-steps per second (cells x steps / wall second, one core, the
   best of three rounds, after 1.5 h of settling) for the dry and the wet model on the double
   ring and on disks of about 10^3 and 10^4 cells, and the wall time of a 48-hour double-ring run
   with output every t_out; with each, dt times the stiffest mode's rate (the step is stable
   below 2) and the process's peak memory so far. Prints numbers only. */
#include "base/clock.h"
#include "base/heap.h"
#include "runio/runfile.h"
#include "model/runloop.h"
#include "model/stiffness.h"
#include "simtest.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sys/resource.h>
#include <unistd.h>

/* The process's peak resident memory so far, MB (Linux reports KiB). */
static double peak_mb(void)
{
  struct rusage u;
  return getrusage(RUSAGE_SELF, &u) == 0 ? u.ru_maxrss / 1024.0 : NAN;
}

static void rate(const char *name, lr_geometry g, double r_out, double eta, double p0, int steps)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p); /* cells of 50 um^2: the disks' cell counts */
  p.geometry = g, p.eta = eta, p.t_relax_h = 0.2;
  if (p0 > 0)
    p.shape_index = p0;
  if (g == LR_GEOM_DISK)
    p.r_out_um = r_out;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, 1, &err);
  if (!s) {
    printf("%s: %s\n", name, err.msg);
    return;
  }
  /* 1.5 h first, untimed: random initial polarities make an active tissue fold often at first
     (a 1e4-cell disk: 0.07 held moves per cell-step at 0.3 h, 0.001 at 1.8 h) */
  for (long k = lrint(1.5 / p.dt_h); k > 0; k--)
    if (lr_sim_step(s, &err)) {
      printf("%s: %s\n", name, err.msg);
      lr_sim_free(s);
      return;
    }
  /* three rounds of `steps` steps; the fastest one is reported (the others show the noise of a
     shared machine) */
  double best = INFINITY;
  long it0 = lr_sim_counts_of(s)->cg_iterations, rel0 = lr_sim_counts_of(s)->relaxations, sub0 = lr_sim_counts_of(s)->substeps, held0 = lr_sim_counts_of(s)->held_moves;
  for (int round = 0; round < 3; round++) {
    double t0 = lr_clock_now();
    for (int k = 0; k < steps; k++)
      if (lr_sim_step(s, &err)) {
        printf("%s: %s\n", name, err.msg);
        lr_sim_free(s);
        return;
      }
    double dt = lr_clock_now() - t0;
    best = dt < best ? dt : best;
  }
  /* how close dt is to the step's limit (lambda dt < 2); not for the wet 1e4 disk (~3 s) */
  char stability[32] = "   -"; /* not measured */
  double lambda;
  if (!(eta > 0 && s->mesh->nc > 5000) && lr_stiffness_rate(s, 100, &lambda, NULL) == LR_OK)
    snprintf(stability, sizeof stability, "%4.2f", p.dt_h * lambda);
  printf("%-24s %-3s dt %.4f h %6d cells %6d steps %6.3f s %9.3g cell-steps/s %5.1f CG it/step %6.1f relaxed/step %5.2f substeps/step "
         "%6.3f held/cell-step  dt lambda_max %s  peak RSS %.0f MB\n",
         name, eta > 0 ? "wet" : "dry", p.dt_h, s->mesh->nc, steps, best, (double)s->mesh->nc * steps / best,
         (double)(lr_sim_counts_of(s)->cg_iterations - it0) / (3.0 * steps), (double)(lr_sim_counts_of(s)->relaxations - rel0) / (3.0 * steps),
         (double)(lr_sim_counts_of(s)->substeps - sub0) / (3.0 * steps),
         (double)(lr_sim_counts_of(s)->held_moves - held0) / (3.0 * steps * s->mesh->nc), stability, peak_mb());
  lr_sim_free(s);
}

static int write_frame(lr_sim *s, void *file, lr_error *err) { return lr_runfile_frame(file, s, err); }

int main(void)
{
  lr_heap_keep(); /* as rheo-sim */
  rate("double ring", LR_GEOM_DOUBLE, 0, 0, 0, 10000);
  rate("double ring", LR_GEOM_DOUBLE, 0, 6, 0, 10000);
  rate("disk ~1e3 cells", LR_GEOM_DISK, 170, 0, 0, 1000);
  rate("disk ~1e3 cells", LR_GEOM_DISK, 170, 6, 0, 1000);
  rate("disk ~1e4 cells", LR_GEOM_DISK, 538, 0, 0, 100);
  rate("disk ~1e4 cells", LR_GEOM_DISK, 538, 6, 0, 100);
  /* p0 = 3.7 (solid-like cells): the bulk of an active disk then folds rarely, which separates
     the cost of the machinery from that of the fold guard at the default p0 = 3.9 */
  rate("disk ~1e3 cells, p0 3.7", LR_GEOM_DISK, 170, 0, 3.7, 1000);
  rate("disk ~1e4 cells, p0 3.7", LR_GEOM_DISK, 538, 0, 3.7, 100);

  /* one 48 h WT double-ring run with frames every t_out, as rheo-sim does it */
  lr_params p;
  lr_params_default(&p);
  lr_error err;
  double t0 = lr_clock_now();
  lr_sim *s = lr_sim_alloc(&p, 1, &err);
  char path[] = "/tmp/bench-sim-XXXXXX";
  int fd = mkstemp(path);
  if (fd >= 0)
    close(fd);
  lr_runfile *f = s && fd >= 0 ? lr_runfile_create(path, s, "bench", &err) : NULL;
  long n = lr_sim_run_steps(&p), every = lrint(p.t_out_h / p.dt_h);
  lr_run_hooks hooks = {write_frame, f, NULL};
  int st = !f || lr_sim_run(s, &hooks, &err);
  if (f)
    lr_runfile_close(f, s, !st, NULL);
  remove(path);
  if (st)
    printf("48 h double ring: %s\n", err.msg);
  else
    printf("48 h WT double ring (wet, %d cells, %ld steps, %ld frames): %.2f s wall, %ld substeps, dt lambda_max %.2f at the end\n",
           s->mesh->nc, n, n / every + 1, lr_clock_now() - t0, lr_sim_counts_of(s)->substeps, p.dt_h * s->stiffest_rate);
  lr_sim_free(s);
  return 0;
}
