/* Ring velocity tables: columns to points, fits to tables. */
#include "fit/ringdata.h"

#include "fit/ringlaw.h"
#include "io/atomic.h"
#include "io/format.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

void lr_ring_points_free(lr_ring_points *p)
{
  lr_table_free(p->t);
  free(p->r), free(p->v), free(p->s), free(p->mode);
  for (int i = 0; i < p->nmodes; i++)
    free(p->modes[i]);
  free(p->modes);
  memset(p, 0, sizeof *p);
}

/* The index of mode m among p's modes (*index), added when new; LR_ENOMEM when out of memory. */
static int mode_index(lr_ring_points *p, const char *m, int *index)
{
  int k = 0;
  while (k < p->nmodes && strcmp(p->modes[k], m) != 0)
    k++;
  if (k == p->nmodes && !(p->modes[p->nmodes++] = strdup(m)))
    return LR_ENOMEM;
  *index = k;
  return LR_OK;
}

/* Row i's radius: the column's, or the rms of R_in and R_out. */
static int row_radius(const char *file, const lr_ring_columns *c, lr_ring_points *p, size_t i, const size_t *col,
                      lr_error *err)
{
  if (c->r) {
    if (lr_table_number(p->t, i, col[0], &p->r[i], err))
      return LR_EINVAL;
  } else {
    double a, b;
    if (lr_table_number(p->t, i, col[1], &a, err) || lr_table_number(p->t, i, col[2], &b, err))
      return LR_EINVAL;
    if (!(a >= 0 && b > a))
      return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': need 0 <= R_in < R_out (got %g, %g)", file,
                          lr_table_line(p->t, i), c->r_in, a, b);
    p->r[i] = lr_ringlaw_rms_radius(a, b);
  }
  if (!(p->r[i] > 0))
    return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': radius %g is not > 0", file,
                        lr_table_line(p->t, i), c->r ? c->r : c->r_out, p->r[i]);
  return LR_OK;
}

int lr_ring_points_read(const char *file, const lr_ring_columns *c, lr_ring_points *p, lr_error *err)
{
  memset(p, 0, sizeof *p);
  int rst = lr_table_read(file, &p->t, err);
  if (rst)
    return rst;
  size_t n = lr_table_nrows(p->t), col[6] = {0}; /* r, r_in, r_out, v, sigma, mode */
  if ((c->r ? lr_table_column(p->t, c->r, &col[0], err)
            : lr_table_column(p->t, c->r_in, &col[1], err) || lr_table_column(p->t, c->r_out, &col[2], err)) ||
      lr_table_column(p->t, c->v, &col[3], err) || (c->sigma && lr_table_column(p->t, c->sigma, &col[4], err)) ||
      (c->mode && lr_table_column(p->t, c->mode, &col[5], err)))
    return LR_EINVAL;
  p->n = n;
  p->r = malloc((n + 1) * sizeof *p->r);
  p->v = malloc((n + 1) * sizeof *p->v);
  p->s = c->sigma ? malloc((n + 1) * sizeof *p->s) : NULL;
  p->mode = malloc((n + 1) * sizeof *p->mode);
  p->modes = calloc(n + 1, sizeof *p->modes);
  if (!p->r || !p->v || (c->sigma && !p->s) || !p->mode || !p->modes)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t i = 0; i < n; i++) {
    if (row_radius(file, c, p, i, col, err) || lr_table_number(p->t, i, col[3], &p->v[i], err))
      return LR_EINVAL;
    if (c->sigma) {
      if (lr_table_number(p->t, i, col[4], &p->s[i], err))
        return LR_EINVAL;
      if (!(p->s[i] > 0))
        return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': sigma %g is not > 0", file,
                            lr_table_line(p->t, i), c->sigma, p->s[i]);
    }
    p->mode[i] = 0;
    if (c->mode) {
      const char *m = lr_table_cell(p->t, i, col[5]);
      if (m[0] == '\0')
        return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': empty mode", file, lr_table_line(p->t, i),
                            c->mode);
      if (mode_index(p, m, &p->mode[i]))
        return lr_error_set(err, LR_ENOMEM, "out of memory");
    }
  }
  return LR_OK;
}

void lr_ringfit_print(FILE *fp, const lr_ringfit *f, const lr_ringfit_options *o)
{
  fputs("param\testimate\tse\tci_low\tci_high\tlevel\tmethod\n", fp);
  for (size_t j = 0; j < f->np; j++) {
    const lr_ringfit_param *p = &f->p[j];
    fputs(p->name, fp);
    lr_fprint_fields(fp, (double[5]){p->estimate, p->se, p->ci_low, p->ci_high, o->level}, 5);
    fprintf(fp, "\t%s\n", lr_ringfit_ci_method_name(o->method));
  }
}

int lr_ringfit_write_band(const char *path, const lr_ringfit *f, const lr_ring_points *p, int with_mode,
                          double r0, double r1, int npoints, double level, lr_error *err)
{
  lr_atomic a;
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  if (isnan(r0)) { /* the data's radii */
    r0 = INFINITY, r1 = -INFINITY;
    for (size_t i = 0; i < p->n; i++)
      r0 = p->r[i] < r0 ? p->r[i] : r0, r1 = p->r[i] > r1 ? p->r[i] : r1;
  }
  fputs(with_mode ? "mode\tr\tfit\tlow\thigh\tpred_low\tpred_high\n" : "r\tfit\tlow\thigh\tpred_low\tpred_high\n",
        a.fp);
  for (int g = 0; g < (with_mode ? p->nmodes : 1); g++)
    for (int k = 0; k < npoints; k++) {
      double r = npoints > 1 ? r0 + (r1 - r0) * k / (npoints - 1) : r0, y[5];
      lr_ringfit_band(f, r, with_mode ? g : 0, level, &y[0], &y[1], &y[2], &y[3], &y[4]);
      if (with_mode)
        fprintf(a.fp, "%s\t", p->modes[g]);
      lr_fprint_num(a.fp, r);
      lr_fprint_fields(a.fp, y, 5);
      fputc('\n', a.fp);
    }
  return lr_atomic_commit(&a, err);
}
