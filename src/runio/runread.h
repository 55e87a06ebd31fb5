/* Reading run files (HDF5, schema in src/runio/runfile-schema.md) back for the kinematics. */
#ifndef LR_RUNREAD_H
#define LR_RUNREAD_H

#include "base/error.h"

#include <stddef.h>

typedef struct {
  char geometry[16]; /* root attribute: single, concentric, double or disk ("" for tracked cells) */
  int complete;      /* root attribute: 1 when the run reached t_end_h */
  int nv, nc, nr, nf, ne;
  double cell_area;  /* parameters/cell_area_um2 */
  double *ring_center, *ring_rin, *ring_rout; /* nr x 2, nr, nr */
  int *cell_ring;    /* nc */
  double *time;      /* nf */
  double *center, *velocity; /* nf x nc x 2 */
  double *vertex;    /* nf x nv x 2 */
  double *vertex_velocity; /* nf x nv x 2; NULL in files written before it was recorded */
  double *omega;     /* nf x nr */
  int *ptr;          /* nf x (nc + 1) */
  long long *start;  /* nf */
  int *index;        /* all frames' cell-vertex lists */
  double *ev_time;   /* ne */
  int *ev_cells;     /* ne x 4 */
  double *ev_centers; /* ne x 8 */
} lr_run;

/* Reads the whole run. Errors name the file and say which: no such file, not an HDF5 file,
   a damaged or truncated one, not a run file (a missing dataset or attribute, naming it),
   frames out of time order. */
int lr_run_read(const char *path, lr_run *run, lr_error *err);
void lr_run_free(lr_run *run);

/* Writes (replacing) the group /analysis of run file path: one double attribute per name, and
   a rows x cols dataset `fields` (rows may be 0). */
int lr_run_write_analysis(const char *path, const char *const *names, const double *values, int n,
                          const double *fields, int rows, int cols, lr_error *err);

/* Reads /frames/time into a new array of *nf times. */
int lr_run_read_times(const char *path, double **time, int *nf, lr_error *err);

/* Reads /analysis/fields (rows x 7, as lr_run_write_analysis wrote them) into a new array. */
int lr_run_read_fields(const char *path, double **rows, int *nrows, lr_error *err);

#endif
