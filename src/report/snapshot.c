/* Snapshot figures: polygons with a value per cell, drawn with gnuplot's filled curves. */
#include "report/snapshot.h"

#include "runio/runread.h"
#include "kin/kinematics.h"
#include "report/plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Cell c's outline in frame f into xy (room for cap vertices); its vertex count. */
static int outline(const lr_run *run, int f, int c, double *xy, int cap)
{
  const int *ptr = run->ptr + (size_t)f * (run->nc + 1);
  const int *idx = run->index + run->start[f];
  int n = 0;
  for (int k = ptr[c]; k < ptr[c + 1] && n < cap; k++, n++) {
    const double *v = run->vertex + ((size_t)f * run->nv + idx[k]) * 2;
    xy[2 * n] = v[0], xy[2 * n + 1] = v[1];
  }
  return n;
}

int lr_snapshot_write(const char *path, const char *out, const char *name, double window_h, lr_error *err)
{
  lr_run run;
  int st = lr_run_read(path, &run, err);
  if (st)
    return st;
  if (run.nf == 0) {
    lr_run_free(&run);
    return lr_error_set(err, LR_EINVAL, "%s: no frame to draw", path);
  }
  int f = run.nf - 1;
  double t1 = run.time[f], *count = calloc((size_t)run.nc + 1, sizeof *count), xy[2 * 256];
  char *data = NULL;
  size_t len = 0;
  FILE *fp = count ? open_memstream(&data, &len) : NULL;
  if (!fp) {
    free(count), lr_run_free(&run);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  for (int e = 0; e < run.ne; e++)
    if (run.ev_time[e] > t1 - window_h)
      for (int k = 0; k < 4; k++) {
        int c = run.ev_cells[4 * e + k];
        if (c >= 0 && c < run.nc)
          count[c] += 1;
      }
  fprintf(fp, "# %s at t = %g h: x_um y_um elongation topological_changes_in_the_last_%g_h (a block per cell)\n",
          path, t1, window_h);
  for (int c = 0; c < run.nc; c++) {
    int n = outline(&run, f, c, xy, 256);
    const double *ctr = run.center + ((size_t)f * run.nc + c) * 2;
    double el = lr_kin_elongation(lr_kin_boundary_moment(xy, n, ctr[0], ctr[1]));
    for (int k = 0; k <= n; k++) /* closed: the first vertex again */
      fprintf(fp, "%.6g %.6g %.6g %g\n", xy[2 * (k % n)], xy[2 * (k % n) + 1], el, count[c]);
    fputs("\n", fp);
  }
  fclose(fp);
  char script[2048];
  snprintf(script, sizeof script,
           "# the tissue of %s at t = %g h: cells coloured by elongation and by recent rearrangements\n"
           "set terminal pngcairo size 1200,560 font ',10'\nset output '%s.png'\nset size ratio -1\n"
           "set xlabel 'x (um)'\nset ylabel 'y (um)'\nset multiplot layout 1,2\nset palette rgb 33,13,10\n"
           "set title 'elongation log sqrt(l1/l2)'\nset cbrange [0:*]\n"
           "plot '%s.dat' using 1:2:3 with filledcurves closed fillcolor palette notitle, "
           "'' using 1:2 with lines lc rgb '#404040' lw 0.5 notitle\n"
           "set title 'topological changes per cell, last %g h'\n"
           "set palette defined (0 'white', 1 'orange', 4 'red', 8 'black')\n"
           "plot '%s.dat' using 1:2:4 with filledcurves closed fillcolor palette notitle, "
           "'' using 1:2 with lines lc rgb '#404040' lw 0.5 notitle\nunset multiplot\n",
           path, t1, name, name, window_h, name);
  st = lr_plot_write(out, name, data, script, err);
  free(data), free(count), lr_run_free(&run);
  return st;
}
