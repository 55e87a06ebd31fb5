/* Reading run files back. */
#include "runio/runread.h"

#include "mesh/pattern.h"
#include "runio/h5setup.h"

#include <errno.h>
#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Reads a whole dataset of the given memory type into a new buffer; *count gets its size. */
static void *read_all(hid_t f, const char *name, hid_t type, size_t elem, size_t *count, const char *path,
                      lr_error *err)
{
  hid_t d = H5Dopen2(f, name, H5P_DEFAULT);
  if (d < 0) {
    lr_error_set(err, LR_EINVAL, "%s: missing dataset '%s'", path, name);
    return NULL;
  }
  hid_t s = H5Dget_space(d);
  hssize_t n = H5Sget_simple_extent_npoints(s);
  H5Sclose(s);
  void *buf = malloc((size_t)(n > 0 ? n : 1) * elem);
  if (!buf || (n > 0 && H5Dread(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf) < 0)) {
    free(buf);
    H5Dclose(d);
    lr_error_set(err, LR_EIO, "%s: cannot read dataset '%s'", path, name);
    return NULL;
  }
  H5Dclose(d);
  *count = (size_t)(n > 0 ? n : 0);
  return buf;
}

static int read_attr(hid_t loc, const char *obj, const char *name, hid_t type, void *out,
                     const char *path, lr_error *err)
{
  return lr_h5_attr(loc, obj, name, type, out)
             ? lr_error_set(err, LR_EINVAL, "%s: missing attribute '%s' of '%s'", path, name, obj)
             : LR_OK;
}

void lr_run_free(lr_run *r)
{
  free(r->ring_center), free(r->ring_rin), free(r->ring_rout), free(r->cell_ring), free(r->time);
  free(r->center), free(r->velocity), free(r->vertex), free(r->vertex_velocity), free(r->omega), free(r->ptr);
  free(r->start), free(r->index), free(r->ev_time), free(r->ev_cells), free(r->ev_centers);
  memset(r, 0, sizeof *r);
}

/* A fixed-length string attribute of the root into out (size bytes, NUL-terminated). */
static int read_string_attr(hid_t f, const char *name, char *out, size_t size, const char *path,
                            lr_error *err)
{
  return lr_h5_attr_string(f, "/", name, out, size)
             ? lr_error_set(err, LR_EINVAL, "%s: missing or too long string attribute '%s' of '/'", path, name)
             : LR_OK;
}

/* The double ring's ring velocities from the frames' cell centres and velocities, each cell
   counted for the band it is in (lr_pattern_ring_omega), whatever /frames/ring_omega holds:
   files whose writer counted each cell for the ring it started in read as new ones. */
static void ring_omega_by_band(lr_run *r, int apart)
{
  lr_pattern p = {.kind = LR_GEOM_DOUBLE, .nrings = r->nr < LR_MAXRINGS ? r->nr : LR_MAXRINGS, .apart = apart};
  for (int k = 0; k < p.nrings; k++)
    p.ring[k] = (lr_ring){r->ring_center[2 * k], r->ring_center[2 * k + 1], r->ring_rin[k], r->ring_rout[k]};
  for (int f = 0; f < r->nf && p.nrings == 2; f++)
    for (int k = 0; k < 2; k++)
      r->omega[(size_t)f * r->nr + k] = lr_pattern_ring_omega(&p, k, r->cell_ring, r->center + (size_t)f * 2 * r->nc,
                                                              r->velocity + (size_t)f * 2 * r->nc, r->nc);
}

int lr_run_read(const char *path, lr_run *r, lr_error *err)
{
  memset(r, 0, sizeof *r);
  lr_h5_setup();
  FILE *probe = fopen(path, "rb");
  if (!probe)
    return lr_error_set(err, LR_EIO, "%s: %s", path, strerror(errno));
  fclose(probe);
  if (H5Fis_hdf5(path) <= 0)
    return lr_error_set(err, LR_EINVAL, "%s: not an HDF5 file (a rheo-sim run file is)", path);
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0)
    return lr_error_set(err, LR_EIO, "%s: a damaged or truncated HDF5 file (cannot be opened)", path);
  char program[32] = "";
  if (read_string_attr(f, "program", program, sizeof program, path, err) || strcmp(program, "rheo-sim")) {
    H5Fclose(f);
    return lr_error_set(err, LR_EINVAL, "%s: an HDF5 file, but not a rheo-sim run file (no root attribute "
                        "program = rheo-sim)", path);
  }
  int st = read_string_attr(f, "geometry", r->geometry, sizeof r->geometry, path, err);
  if (!st)
    st = read_attr(f, "/", "complete", H5T_NATIVE_INT, &r->complete, path, err);
  if (!st)
    st = read_attr(f, "/", "n_cells", H5T_NATIVE_INT, &r->nc, path, err);
  if (!st)
    st = read_attr(f, "/", "n_vertices", H5T_NATIVE_INT, &r->nv, path, err);
  if (!st)
    st = read_attr(f, "/", "n_rings", H5T_NATIVE_INT, &r->nr, path, err);
  if (!st)
    st = read_attr(f, "/parameters", "cell_area_um2", H5T_NATIVE_DOUBLE, &r->cell_area, path, err);
  int tissues = 1;
  if (!st && lr_h5_attr(f, "/parameters", "double_tissues", H5T_NATIVE_INT, &tissues))
    tissues = 1; /* the key came after the one-tissue double ring */
  size_t n, nc = (size_t)r->nc, nr = (size_t)r->nr, nv = (size_t)r->nv;
  struct {
    const char *name;
    void **dst;
    hid_t type;
    size_t elem, want; /* values the readers index by, per frame for /frames/ (0: not checked) */
    int optional;      /* absent from older files: left NULL */
  } sets[] = {
      {"/rings/center", (void **)&r->ring_center, H5T_NATIVE_DOUBLE, sizeof(double), 2 * nr, 0},
      {"/rings/r_in", (void **)&r->ring_rin, H5T_NATIVE_DOUBLE, sizeof(double), nr, 0},
      {"/rings/r_out", (void **)&r->ring_rout, H5T_NATIVE_DOUBLE, sizeof(double), nr, 0},
      {"/cells/ring", (void **)&r->cell_ring, H5T_NATIVE_INT, sizeof(int), nc, 0},
      {"/frames/time", (void **)&r->time, H5T_NATIVE_DOUBLE, sizeof(double), 1, 0},
      {"/frames/cell_center", (void **)&r->center, H5T_NATIVE_DOUBLE, sizeof(double), 2 * nc, 0},
      {"/frames/cell_velocity", (void **)&r->velocity, H5T_NATIVE_DOUBLE, sizeof(double), 2 * nc, 0},
      {"/frames/vertex_position", (void **)&r->vertex, H5T_NATIVE_DOUBLE, sizeof(double), 2 * nv, 0},
      {"/frames/vertex_velocity", (void **)&r->vertex_velocity, H5T_NATIVE_DOUBLE, sizeof(double), 2 * nv, 1},
      {"/frames/ring_omega", (void **)&r->omega, H5T_NATIVE_DOUBLE, sizeof(double), nr, 0},
      {"/frames/cell_vertex_ptr", (void **)&r->ptr, H5T_NATIVE_INT, sizeof(int), 0, 0},
      {"/frames/cell_vertex_start", (void **)&r->start, H5T_NATIVE_LLONG, sizeof(long long), 0, 0},
      {"/frames/cell_vertex_index", (void **)&r->index, H5T_NATIVE_INT, sizeof(int), 0, 0},
      {"/events/time", (void **)&r->ev_time, H5T_NATIVE_DOUBLE, sizeof(double), 0, 0},
      {"/events/cells", (void **)&r->ev_cells, H5T_NATIVE_INT, sizeof(int), 0, 0},
      {"/events/centers", (void **)&r->ev_centers, H5T_NATIVE_DOUBLE, sizeof(double), 0, 0},
  };
  enum { NSETS = sizeof sets / sizeof sets[0] };
  size_t got[NSETS] = {0};
  for (size_t k = 0; !st && k < NSETS; k++) {
    if (sets[k].optional && H5Lexists(f, sets[k].name, H5P_DEFAULT) <= 0) {
      H5Eclear2(H5E_DEFAULT);
      continue;
    }
    *sets[k].dst = read_all(f, sets[k].name, sets[k].type, sets[k].elem, &n, path, err);
    got[k] = n;
    if (!*sets[k].dst)
      st = LR_EINVAL;
    else if (!strcmp(sets[k].name, "/frames/time"))
      r->nf = (int)n;
    else if (!strcmp(sets[k].name, "/events/time"))
      r->ne = (int)n;
  }
  H5Fclose(f);
  if (!st && r->nf == 0)
    st = lr_error_set(err, LR_EINVAL, "%s: the run has no frames", path);
  for (size_t k = 0; !st && k < NSETS; k++) {
    size_t want = sets[k].want * (strncmp(sets[k].name, "/frames/", 8) ? 1 : (size_t)r->nf);
    if (sets[k].want && *sets[k].dst && got[k] != want)
      st = lr_error_set(err, LR_EINVAL, "%s: dataset '%s' holds %zu values, not the %zu its %d frames, %d cells "
                        "and %d rings make", path, sets[k].name, got[k], want, r->nf, r->nc, r->nr);
  }
  for (int i = 1; !st && i < r->nf; i++)
    if (!(r->time[i] > r->time[i - 1]))
      st = lr_error_set(err, LR_EINVAL, "%s: frames out of order at frame %d (t = %g after %g)", path,
                        i, r->time[i], r->time[i - 1]);
  if (!st && !strcmp(r->geometry, "double"))
    ring_omega_by_band(r, tissues == 2);
  if (st)
    lr_run_free(r);
  return st;
}

int lr_run_write_analysis(const char *path, const char *const *names, const double *values, int n,
                          const double *fields, int rows, int cols, lr_error *err)
{
  lr_h5_setup();
  hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0)
    return lr_error_set(err, LR_EIO, "%s: cannot open for writing", path);
  if (H5Lexists(f, "/analysis", H5P_DEFAULT) > 0)
    H5Ldelete(f, "/analysis", H5P_DEFAULT); /* a new analysis replaces the old one */
  hid_t g = H5Gcreate2(f, "/analysis", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int st = g < 0;
  for (int k = 0; k < n && !st; k++) {
    hid_t s = H5Screate(H5S_SCALAR), a = H5Acreate2(g, names[k], H5T_NATIVE_DOUBLE, s, H5P_DEFAULT, H5P_DEFAULT);
    st |= a < 0 || H5Awrite(a, H5T_NATIVE_DOUBLE, &values[k]) < 0;
    if (a >= 0)
      H5Aclose(a);
    H5Sclose(s);
  }
  if (!st) { /* with no rows too: lr_run_read_fields then reads none */
    hsize_t dims[2] = {(hsize_t)rows, (hsize_t)cols};
    hid_t s = H5Screate_simple(2, dims, NULL);
    hid_t d = H5Dcreate2(g, "fields", H5T_NATIVE_DOUBLE, s, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    st |= d < 0 || (rows > 0 && H5Dwrite(d, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, fields) < 0);
    if (d >= 0)
      H5Dclose(d);
    H5Sclose(s);
  }
  if (g >= 0)
    H5Gclose(g);
  st |= H5Fclose(f) < 0;
  H5Eclear2(H5E_DEFAULT); /* the library's record of a failure, freed */
  return st ? lr_error_set(err, LR_EIO, "%s: cannot write the analysis group", path) : LR_OK;
}

/* A whole dataset of doubles of run file path into a new array of *n. */
static int read_doubles(const char *path, const char *name, double **out, size_t *n, lr_error *err)
{
  *out = NULL, *n = 0;
  lr_h5_setup();
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0)
    return lr_error_set(err, LR_EIO, "%s: cannot open the run file", path);
  *out = read_all(f, name, H5T_NATIVE_DOUBLE, sizeof(double), n, path, err);
  H5Fclose(f);
  return *out ? LR_OK : LR_EINVAL;
}

int lr_run_read_fields(const char *path, double **rows, int *nrows, lr_error *err)
{
  size_t n;
  int st = read_doubles(path, "/analysis/fields", rows, &n, err);
  *nrows = st ? 0 : (int)(n / 7);
  return st;
}

int lr_run_read_times(const char *path, double **time, int *nf, lr_error *err)
{
  size_t n;
  int st = read_doubles(path, "/frames/time", time, &n, err);
  *nf = st ? 0 : (int)n;
  return st;
}
