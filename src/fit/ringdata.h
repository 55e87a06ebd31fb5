/* Ring velocity tables for the fits: points read from named columns (a radius, or R_in and R_out
   whose rms radius is used; a velocity; optional sigma and flow mode), and the fit's parameter
   table and band written as rheo-fit writes them. */
#ifndef LR_RINGDATA_H
#define LR_RINGDATA_H

#include "base/error.h"
#include "fit/ringfit.h"
#include "io/table.h"

#include <stdio.h>

typedef struct {
  const char *r;           /* radius column, or NULL with r_in and r_out */
  const char *r_in, *r_out;
  const char *v;
  const char *sigma;       /* NULL: unweighted */
  const char *mode;        /* NULL: no modes */
} lr_ring_columns;

typedef struct {
  lr_table *t;
  size_t n;
  double *r, *v, *s; /* s is NULL without a sigma column */
  int *mode;         /* index into modes */
  char **modes;
  int nmodes;
} lr_ring_points;

/* Reads file's columns; errors name the file, line and column (a radius that is not a number,
   R_in >= R_out, a radius or sigma not > 0, an empty mode). p is always safe to free. */
int lr_ring_points_read(const char *file, const lr_ring_columns *c, lr_ring_points *p, lr_error *err);

void lr_ring_points_free(lr_ring_points *p);

/* The parameter table: param estimate se ci_low ci_high level method. */
void lr_ringfit_print(FILE *fp, const lr_ringfit *f, const lr_ringfit_options *o);

/* Writes path whole: [mode] r fit low high pred_low pred_high at npoints radii from r0 to r1
   (r0 NaN: the points' smallest to largest radius); with_mode writes one block per mode. */
int lr_ringfit_write_band(const char *path, const lr_ringfit *f, const lr_ring_points *p, int with_mode,
                          double r0, double r1, int npoints, double level, lr_error *err);

#endif
