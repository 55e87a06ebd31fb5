/* Run files: HDF5 output of the simulator, chunked and compressed, flushed at most twice a second.
   The simulation's thread packs each frame and a writer thread compresses and appends it, so
   the run does not wait for zlib and HDF5 (the other core does it); only the writer calls
   HDF5 between lr_runfile_create and lr_runfile_close. */
#include "runio/runfile.h"

#include "base/clock.h"
#include "base/grow.h"
#include "runio/h5setup.h"
#include "runio/paramfile.h"

#include <errno.h>
#include <hdf5.h>
#include <math.h>
#include <pthread.h>
#include <stdlib.h>
#include <string.h>

#define SCHEMA_VERSION 1
#define LR_FRAME_SLOTS 8

/* The growing datasets, in the order of `growing` below. */
enum { F_TIME, F_VERTEX_POSITION, F_VERTEX_VELOCITY, F_CELL_CENTER, F_CELL_VELOCITY, F_POLARITY,
       F_CELL_VERTEX_PTR, F_CELL_VERTEX_START, F_CELL_VERTEX_INDEX, F_RING_OMEGA, E_TIME, E_KIND, E_CELLS,
       E_CENTERS, LR_NDATASETS };

/* One frame as the writer appends it. */
typedef struct {
  double t;
  long long start; /* this frame's first row of cell_vertex_index */
  int nidx;        /* and its number of rows */
  hsize_t nev;     /* events logged since the last frame */
  double *d;       /* vertex positions and velocities (2 nv each), cell centres (2 nc),
                      velocities (2 nc), polarities (nc), ring angular velocities (nr) */
  int *i;          /* cell_vertex_ptr (nc + 1), cell_vertex_index (nidx) */
  double *ev_d;    /* event times (nev), centres (8 nev) */
  int *ev_i;       /* event kinds (nev), cells (4 nev) */
  size_t ev_cap;
} frame;

struct lr_runfile {
  hid_t file;
  double last_flush; /* wall clock of the last flush, s */
  char path[4096];
  int nv, nc, nr;
  long frames, index_total;
  hid_t ds[LR_NDATASETS]; /* kept open: a closed dataset would recompress its chunk every frame */
  /* a ring of frames: the simulation packs slot (head + queued) % LR_FRAME_SLOTS while the
     writer appends slot head; several, as a flush (it compresses every open chunk) takes as
     long as a few frames of a small run (17 ms, a frame every 3 ms on the default ring) */
  frame slot[LR_FRAME_SLOTS];
  int head;
  pthread_t writer;
  pthread_mutex_t lock;   /* guards head, queued, stop and the failed_ fields */
  pthread_cond_t changed;
  int threaded, queued, stop, failed, failed_errno;
  long failed_frame;
};

static void *writer_main(void *arg);

static void free_frames(lr_runfile *f)
{
  for (int k = 0; k < LR_FRAME_SLOTS; k++)
    free(f->slot[k].d), free(f->slot[k].i), free(f->slot[k].ev_d), free(f->slot[k].ev_i);
}

/* An extendible dataset of rank r whose first dimension grows; dims[1..] fixed. */
static hid_t create_ext(hid_t loc, const char *name, hid_t type, int rank, const hsize_t *dims)
{
  hsize_t cur[3] = {0, 0, 0}, max[3], chunk[3];
  for (int k = 0; k < rank; k++) {
    cur[k] = k ? dims[k] : 0;
    max[k] = k ? dims[k] : H5S_UNLIMITED;
    chunk[k] = k ? dims[k] : 1;
  }
  /* chunks of about 64 KiB: small enough to append to, large enough that deflate (which sets up
     a 256 KiB state per chunk) is not called for every few rows */
  hsize_t row = (rank > 1 ? dims[1] : 1) * (rank > 2 ? dims[2] : 1) * H5Tget_size(type);
  chunk[0] = row >= 65536 ? 1 : 65536 / row;
  hid_t space = H5Screate_simple(rank, cur, max), plist = H5Pcreate(H5P_DATASET_CREATE);
  H5Pset_chunk(plist, rank, chunk);
  H5Pset_shuffle(plist);
  H5Pset_deflate(plist, 1); /* fast: frames are written while the run goes on */
  H5Pset_fill_time(plist, H5D_FILL_TIME_NEVER); /* every row is written: no fill values */
  hid_t d = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, plist, H5P_DEFAULT);
  H5Pclose(plist);
  H5Sclose(space);
  return d;
}

/* Appends k rows to an extendible dataset. */
static int append(hid_t d, hid_t memtype, hsize_t k, const void *data)
{
  hid_t space = H5Dget_space(d);
  hsize_t dims[3] = {0, 0, 0}, start[3] = {0, 0, 0};
  int rank = H5Sget_simple_extent_dims(space, dims, NULL);
  H5Sclose(space);
  start[0] = dims[0];
  dims[0] += k;
  int st = H5Dset_extent(d, dims);
  space = H5Dget_space(d);
  hsize_t count[3] = {k, dims[1], dims[2]};
  st |= H5Sselect_hyperslab(space, H5S_SELECT_SET, start, NULL, count, NULL);
  hid_t mem = H5Screate_simple(rank, count, NULL);
  st |= H5Dwrite(d, memtype, mem, space, H5P_DEFAULT, data);
  H5Sclose(mem);
  H5Sclose(space);
  return st < 0 ? -1 : 0;
}

/* The attribute writers and group_create keep in *bad the name of the first object that could
   not be written. */
static void attr_string(hid_t loc, const char *name, const char *value, const char **bad)
{
  hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, strlen(value) + 1);
  hid_t space = H5Screate(H5S_SCALAR), a = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  if ((a < 0 || H5Awrite(a, type, value) < 0) && !*bad)
    *bad = name;
  H5Aclose(a), H5Sclose(space), H5Tclose(type);
}

static void attr_num(hid_t loc, const char *name, hid_t type, const void *value, const char **bad)
{
  hid_t space = H5Screate(H5S_SCALAR), a = H5Acreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  if ((a < 0 || H5Awrite(a, type, value) < 0) && !*bad)
    *bad = name;
  H5Aclose(a), H5Sclose(space);
}

static hid_t group_create(hid_t loc, const char *name, const char **bad)
{
  hid_t g = H5Gcreate2(loc, name, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if (g < 0 && !*bad)
    *bad = name;
  return g;
}

static void write_fixed(hid_t loc, const char *name, hid_t type, int rank, const hsize_t *dims,
                        const void *data, const char **bad)
{
  hid_t space = H5Screate_simple(rank, dims, NULL);
  hid_t d = H5Dcreate2(loc, name, type, space, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  if ((d < 0 || H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0) && !*bad)
    *bad = name;
  if (d >= 0)
    H5Dclose(d);
  H5Sclose(space);
}

/* The root's attributes and the parameters group. */
static void write_header(hid_t root, const lr_sim *s, const lr_runfile *f, const char *version, const char **bad)
{
  const lr_mesh *m = s->mesh;
  int zero = 0, schema = SCHEMA_VERSION;
  unsigned long long seed = s->seed;
  attr_string(root, "program", "rheo-sim", bad);
  attr_string(root, "version", version, bad);
  attr_string(root, "geometry", lr_pattern_geometry_name(s->p.geometry), bad);
  attr_num(root, "seed", H5T_NATIVE_ULLONG, &seed, bad);
  attr_num(root, "complete", H5T_NATIVE_INT, &zero, bad);
  attr_num(root, "schema_version", H5T_NATIVE_INT, &schema, bad);
  attr_num(root, "n_cells", H5T_NATIVE_INT, &m->nc, bad);
  attr_num(root, "n_vertices", H5T_NATIVE_INT, &m->nv, bad);
  attr_num(root, "n_rings", H5T_NATIVE_INT, &f->nr, bad);
  hid_t g = group_create(root, "parameters", bad);
  for (int k = 0; k < lr_param_nkeys; k++) {
    const lr_param_key *key = &lr_param_keys[k];
    const char *base = (const char *)&s->p + key->offset;
    if (key->type == LR_KEY_REAL)
      attr_num(g, key->name, H5T_NATIVE_DOUBLE, base, bad);
    else if (key->type == LR_KEY_INT)
      attr_num(g, key->name, H5T_NATIVE_INT, base, bad);
    else
      attr_string(g, key->name, lr_pattern_geometry_name(*(const lr_geometry *)base), bad);
  }
  H5Gclose(g);
}

/* What does not change over a run: the rings and the cells' rings and preferred areas. */
static void write_fixed_data(hid_t root, const lr_sim *s, const lr_runfile *f, const char **bad)
{
  const lr_mesh *m = s->mesh;
  double rc[2 * LR_MAXRINGS], rin[LR_MAXRINGS], rout[LR_MAXRINGS];
  for (int k = 0; k < f->nr; k++) {
    rc[2 * k] = s->pattern.ring[k].cx, rc[2 * k + 1] = s->pattern.ring[k].cy;
    rin[k] = s->pattern.ring[k].r_in, rout[k] = s->pattern.ring[k].r_out;
  }
  hsize_t d2[2] = {(hsize_t)f->nr, 2}, d1 = (hsize_t)f->nr, dc = (hsize_t)m->nc;
  H5Gclose(group_create(root, "rings", bad));
  write_fixed(root, "rings/center", H5T_NATIVE_DOUBLE, 2, d2, rc, bad);
  write_fixed(root, "rings/r_in", H5T_NATIVE_DOUBLE, 1, &d1, rin, bad);
  write_fixed(root, "rings/r_out", H5T_NATIVE_DOUBLE, 1, &d1, rout, bad);
  H5Gclose(group_create(root, "cells", bad));
  write_fixed(root, "cells/ring", H5T_NATIVE_INT, 1, &dc, m->ring, bad);
  write_fixed(root, "cells/a0", H5T_NATIVE_DOUBLE, 1, &dc, s->a0, bad);
}

/* The datasets that grow by a frame or an event at a time. */
static void create_growing(hid_t root, lr_runfile *f, const char **bad)
{
  hsize_t nv = (hsize_t)f->nv, nc = (hsize_t)f->nc, nr = (hsize_t)f->nr;
  const struct {
    const char *name;
    hid_t type;
    int rank;
    hsize_t dims[3];
  } growing[LR_NDATASETS] = {
      {"frames/time", H5T_NATIVE_DOUBLE, 1, {0}},
      {"frames/vertex_position", H5T_NATIVE_DOUBLE, 3, {0, nv, 2}},
      {"frames/vertex_velocity", H5T_NATIVE_DOUBLE, 3, {0, nv, 2}},
      {"frames/cell_center", H5T_NATIVE_DOUBLE, 3, {0, nc, 2}},
      {"frames/cell_velocity", H5T_NATIVE_DOUBLE, 3, {0, nc, 2}},
      {"frames/polarity", H5T_NATIVE_DOUBLE, 2, {0, nc}},
      {"frames/cell_vertex_ptr", H5T_NATIVE_INT, 2, {0, nc + 1}},
      {"frames/cell_vertex_start", H5T_NATIVE_LLONG, 1, {0}},
      {"frames/cell_vertex_index", H5T_NATIVE_INT, 1, {0}},
      {"frames/ring_omega", H5T_NATIVE_DOUBLE, 2, {0, nr}},
      {"events/time", H5T_NATIVE_DOUBLE, 1, {0}},
      {"events/kind", H5T_NATIVE_INT, 1, {0}},
      {"events/cells", H5T_NATIVE_INT, 2, {0, 4}},
      {"events/centers", H5T_NATIVE_DOUBLE, 3, {0, 4, 2}},
  };
  H5Gclose(group_create(root, "frames", bad));
  H5Gclose(group_create(root, "events", bad));
  for (int k = 0; k < LR_NDATASETS; k++)
    if ((f->ds[k] = create_ext(root, growing[k].name, growing[k].type, growing[k].rank, growing[k].dims)) < 0 &&
        !*bad)
      *bad = growing[k].name;
}

/* Frames are written by a thread of their own; without one (none could be started), in line. */
static void start_writer(lr_runfile *f)
{
  if (pthread_mutex_init(&f->lock, NULL) != 0)
    return;
  if (pthread_cond_init(&f->changed, NULL) == 0) {
    f->threaded = pthread_create(&f->writer, NULL, writer_main, f) == 0;
    if (!f->threaded)
      pthread_cond_destroy(&f->changed);
  }
  if (!f->threaded)
    pthread_mutex_destroy(&f->lock);
}

lr_runfile *lr_runfile_create(const char *path, const lr_sim *s, const char *version, lr_error *err)
{
  lr_h5_setup();
  lr_runfile *f = calloc(1, sizeof *f);
  if (!f) {
    lr_error_set(err, LR_ENOMEM, "out of memory");
    return NULL;
  }
  for (int k = 0; k < LR_NDATASETS; k++)
    f->ds[k] = -1;
  f->nv = s->mesh->nv, f->nc = s->mesh->nc, f->nr = s->pattern.nrings;
  snprintf(f->path, sizeof f->path, "%s", path);
  errno = 0;
  f->file = H5Fcreate(path, H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (f->file < 0) {
    lr_error_set(err, LR_EIO, "%s: cannot create the HDF5 file%s%s", path, errno ? ": " : "",
                 errno ? strerror(errno) : "");
    free(f);
    return NULL;
  }
  const char *bad = NULL;
  write_header(f->file, s, f, version, &bad);
  write_fixed_data(f->file, s, f, &bad);
  create_growing(f->file, f, &bad);
  if (bad || H5Fflush(f->file, H5F_SCOPE_GLOBAL) < 0) {
    lr_error_set(err, LR_EIO, "%s: cannot write the HDF5 layout%s%s", path, bad ? " at " : "", bad ? bad : "");
    lr_runfile_close(f, NULL, 0, NULL);
    return NULL;
  }
  start_writer(f);
  return f;
}

/* The error of a frame that could not be written, with the system's reason when there is one
   (a full disk). */
static int frame_error(const lr_runfile *f, long index, int why, lr_error *err)
{
  return lr_error_set(err, LR_EIO, "%s: cannot write frame %ld%s%s", f->path, index, why ? ": " : "",
                      why ? strerror(why) : "");
}

/* Appends one frame's rows and flushes now and then: the writer's work. */
static int write_frame(lr_runfile *f, const frame *fr)
{
  const double *x = fr->d, *xv = x + 2 * f->nv, *center = xv + 2 * f->nv, *vel = center + 2 * f->nc,
               *pol = vel + 2 * f->nc, *om = pol + f->nc;
  int st = append(f->ds[F_TIME], H5T_NATIVE_DOUBLE, 1, &fr->t);
  st |= append(f->ds[F_VERTEX_POSITION], H5T_NATIVE_DOUBLE, 1, x);
  st |= append(f->ds[F_VERTEX_VELOCITY], H5T_NATIVE_DOUBLE, 1, xv);
  st |= append(f->ds[F_CELL_CENTER], H5T_NATIVE_DOUBLE, 1, center);
  st |= append(f->ds[F_CELL_VELOCITY], H5T_NATIVE_DOUBLE, 1, vel);
  st |= append(f->ds[F_POLARITY], H5T_NATIVE_DOUBLE, 1, pol);
  st |= append(f->ds[F_CELL_VERTEX_PTR], H5T_NATIVE_INT, 1, fr->i);
  st |= append(f->ds[F_CELL_VERTEX_START], H5T_NATIVE_LLONG, 1, &fr->start);
  st |= append(f->ds[F_CELL_VERTEX_INDEX], H5T_NATIVE_INT, (hsize_t)fr->nidx, fr->i + f->nc + 1);
  st |= append(f->ds[F_RING_OMEGA], H5T_NATIVE_DOUBLE, 1, om);
  if (fr->nev > 0) {
    st |= append(f->ds[E_TIME], H5T_NATIVE_DOUBLE, fr->nev, fr->ev_d);
    st |= append(f->ds[E_KIND], H5T_NATIVE_INT, fr->nev, fr->ev_i);
    st |= append(f->ds[E_CELLS], H5T_NATIVE_INT, fr->nev, fr->ev_i + fr->nev);
    st |= append(f->ds[E_CENTERS], H5T_NATIVE_DOUBLE, fr->nev, fr->ev_d + fr->nev);
  }
  /* flushing makes the file readable if the run dies; at most twice a second keeps it cheap */
  double now = lr_clock_now();
  if (!st && (f->frames == 0 || now - f->last_flush >= 0.5)) {
    st = H5Fflush(f->file, H5F_SCOPE_GLOBAL) < 0;
    f->last_flush = now;
  }
  f->frames++;
  return st;
}

static void *writer_main(void *arg)
{
  lr_runfile *f = arg;
  lr_h5_setup();
  pthread_mutex_lock(&f->lock);
  for (;;) {
    while (!f->queued && !f->stop)
      pthread_cond_wait(&f->changed, &f->lock);
    if (!f->queued)
      break;
    const frame *fr = &f->slot[f->head];
    pthread_mutex_unlock(&f->lock);
    errno = 0;
    int st = f->failed ? 0 : write_frame(f, fr); /* after a failure only the first is reported */
    int why = errno;
    if (st)
      H5Eclear2(H5E_DEFAULT); /* the library's record of the failure, freed */
    pthread_mutex_lock(&f->lock);
    if (st && !f->failed)
      f->failed = 1, f->failed_frame = f->frames, f->failed_errno = why;
    f->head = (f->head + 1) % LR_FRAME_SLOTS, f->queued--;
    pthread_cond_broadcast(&f->changed);
  }
  pthread_mutex_unlock(&f->lock);
  return NULL;
}

/* Packs the current frame and the events since the last into fr. */
static int pack(lr_runfile *f, lr_sim *s, frame *fr)
{
  const lr_mesh *m = s->mesh;
  if (!fr->d) { /* first use */
    fr->d = malloc((4 * (size_t)f->nv + 5 * (size_t)f->nc + LR_MAXRINGS) * sizeof *fr->d);
    fr->i = malloc(((size_t)f->nc * (LR_MESH_MAXV + 1) + 1) * sizeof *fr->i);
    if (!fr->d || !fr->i) {
      free(fr->d), free(fr->i);
      fr->d = NULL, fr->i = NULL;
      return LR_ENOMEM;
    }
  }
  double *x = fr->d, *xv = x + 2 * f->nv, *center = xv + 2 * f->nv, *vel = center + 2 * f->nc,
         *pol = vel + 2 * f->nc, *om = pol + f->nc;
  fr->t = s->t;
  memcpy(x, m->x, 2 * (size_t)f->nv * sizeof *x);
  lr_sim_vertex_velocities(s, xv);
  for (int c = 0; c < m->nc; c++)
    lr_mesh_center(m, c, &center[2 * c], &center[2 * c + 1]);
  memcpy(vel, s->cmove, 2 * (size_t)m->nc * sizeof *vel);
  memcpy(pol, s->theta, (size_t)m->nc * sizeof *pol);
  for (int k = 0; k < f->nr; k++)
    om[k] = lr_pattern_ring_omega(&s->pattern, k, m->ring, center, vel, m->nc);
  /* compressed rows: ptr[c] .. ptr[c+1] index this frame's block of cell_vertex_index */
  int *ptr = fr->i, *idx = fr->i + m->nc + 1;
  ptr[0] = 0;
  for (int c = 0; c < m->nc; c++) {
    memcpy(idx + ptr[c], m->cv + (size_t)c * LR_MESH_MAXV, (size_t)m->cn[c] * sizeof *idx);
    ptr[c + 1] = ptr[c] + m->cn[c];
  }
  fr->start = f->index_total, fr->nidx = ptr[m->nc];
  f->index_total += ptr[m->nc];
  int nev;
  const lr_event *events = lr_sim_events(s, &nev);
  size_t ne = (size_t)nev;
  if (ne > fr->ev_cap) {
    if (lr_grow_double(&fr->ev_d, 9 * ne) || lr_grow_int(&fr->ev_i, 5 * ne))
      return LR_ENOMEM;
    fr->ev_cap = ne;
  }
  for (size_t k = 0; k < ne; k++) {
    const lr_event *e = &events[k];
    fr->ev_d[k] = e->t;
    memcpy(fr->ev_d + ne + 8 * k, e->center, 8 * sizeof *fr->ev_d);
    fr->ev_i[k] = e->kind;
    int cells[4] = {e->lost_a, e->lost_b, e->gained_a, e->gained_b};
    memcpy(fr->ev_i + ne + 4 * k, cells, sizeof cells);
  }
  fr->nev = ne;
  lr_sim_clear_events(s);
  return LR_OK;
}

int lr_runfile_frame(lr_runfile *f, lr_sim *s, lr_error *err)
{
  /* the frame's velocities are those of its positions; the next step reuses them */
  int st = s->evaluated ? LR_OK : lr_sim_velocities(s, err);
  if (st)
    return st;
  if (!f->threaded) {
    if (pack(f, s, &f->slot[0]))
      return lr_error_set(err, LR_ENOMEM, "out of memory");
    errno = 0;
    return write_frame(f, &f->slot[0]) ? frame_error(f, f->frames, errno, err) : LR_OK;
  }
  pthread_mutex_lock(&f->lock);
  while (f->queued == LR_FRAME_SLOTS && !f->failed) /* the writer is behind by a whole ring */
    pthread_cond_wait(&f->changed, &f->lock);
  int failed = f->failed, why = f->failed_errno, tail = (f->head + f->queued) % LR_FRAME_SLOTS;
  long which = f->failed_frame;
  pthread_mutex_unlock(&f->lock);
  if (failed)
    return frame_error(f, which, why, err);
  if (pack(f, s, &f->slot[tail])) /* a free slot: the writer does not touch it */
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  pthread_mutex_lock(&f->lock);
  f->queued++;
  pthread_cond_broadcast(&f->changed);
  pthread_mutex_unlock(&f->lock);
  return LR_OK;
}

/* Lets the writer write every queued frame and stop; LR_EIO (with the frame in err) when one
   of its frames failed. */
static int stop_writer(lr_runfile *f, lr_error *err)
{
  if (!f->threaded)
    return LR_OK;
  pthread_mutex_lock(&f->lock);
  f->stop = 1;
  pthread_cond_broadcast(&f->changed);
  pthread_mutex_unlock(&f->lock);
  pthread_join(f->writer, NULL);
  pthread_mutex_destroy(&f->lock);
  pthread_cond_destroy(&f->changed);
  f->threaded = 0;
  return f->failed ? frame_error(f, f->failed_frame, f->failed_errno, err) : LR_OK;
}

int lr_runfile_close(lr_runfile *f, const lr_sim *s, int complete, lr_error *err)
{
  int st = stop_writer(f, err);
  if (st)
    complete = 0;
  if (s && !st) {
    const char *bad = NULL;
    hid_t g = group_create(f->file, "numerics", &bad);
    const lr_sim_counts *n = lr_sim_counts_of(s);
    long long counts[7] = {s->step, n->substeps, n->capped_moves, n->held_moves, n->refused_t1, n->cg_iterations,
                           n->relaxations};
    const char *names[7] = {"steps", "substeps", "capped_moves", "held_moves", "refused_t1",
                            "cg_iterations", "relaxations"};
    for (int k = 0; k < 7 && g >= 0; k++)
      attr_num(g, names[k], H5T_NATIVE_LLONG, &counts[k], &bad);
    /* refused_t1 by reason (lr_t1_refusal; its OK slot counts the detachments that would wound) */
    const char *why[6] = {"refused_wound", "refused_splits_tissue", "refused_triangle", "refused_full",
                          "refused_adjacent", "refused_invalid"};
    for (int k = 0; k < 6 && g >= 0; k++) {
      long long c = n->refused_by[k];
      attr_num(g, why[k], H5T_NATIVE_LLONG, &c, &bad);
    }
    if (g >= 0 && isfinite(s->stiffest_rate)) {
      double dt_rate = s->p.dt_h * s->stiffest_rate;
      attr_num(g, "stiffest_rate_per_h", H5T_NATIVE_DOUBLE, &s->stiffest_rate, &bad);
      attr_num(g, "dt_times_stiffest_rate", H5T_NATIVE_DOUBLE, &dt_rate, &bad);
    }
    if (g < 0 || H5Gclose(g) < 0 || bad)
      st = lr_error_set(err, LR_EIO, "%s: cannot write /numerics%s%s", f->path, bad ? "/" : "", bad ? bad : "");
  }
  if (complete) {
    int one = 1;
    hid_t a = H5Aopen(f->file, "complete", H5P_DEFAULT);
    if (a < 0 || H5Awrite(a, H5T_NATIVE_INT, &one) < 0)
      st = lr_error_set(err, LR_EIO, "%s: cannot mark the run complete", f->path);
    if (a >= 0)
      H5Aclose(a);
  }
  for (int k = 0; k < LR_NDATASETS; k++)
    if (f->ds[k] >= 0)
      H5Dclose(f->ds[k]);
  errno = 0;
  if (H5Fclose(f->file) < 0 && !st)
    st = lr_error_set(err, LR_EIO, "%s: cannot close the HDF5 file%s%s", f->path, errno ? ": " : "",
                      errno ? strerror(errno) : "");
  H5Eclear2(H5E_DEFAULT);
  free_frames(f);
  free(f);
  return st;
}
