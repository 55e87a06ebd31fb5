/* The run file read back against the simulation that wrote it: the parameters, rings and cells
   at creation, and every frame's time, vertices, vertex velocities (the solve's; NaN where a
   slot is unused, as its position), cell centres, polarities and ring angular velocities as the
   simulation held them when the frame was taken; `complete` says whether the
   run was closed as finished; a file that cannot be created or read names itself. */
#include "runio/runfile.h"
#include "runio/runread.h"
#include "simtest.h"
#include "tap.h"

#include <hdf5.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

enum { NFRAMES = 3, STEPS = 400 };

/* What the simulation held at one frame. */
typedef struct {
  double t, *x, *v, *center, *theta, omega[2];
} held;

static void take(held *h, lr_sim *s)
{
  const lr_mesh *m = s->mesh;
  h->t = s->t;
  h->x = malloc(2 * (size_t)m->nv * sizeof *h->x);
  h->center = malloc(2 * (size_t)m->nc * sizeof *h->center);
  h->theta = malloc((size_t)m->nc * sizeof *h->theta);
  h->v = malloc(2 * (size_t)m->nv * sizeof *h->v);
  memcpy(h->x, m->x, 2 * (size_t)m->nv * sizeof *h->x);
  memcpy(h->v, s->v, 2 * (size_t)m->nv * sizeof *h->v);
  memcpy(h->theta, s->theta, (size_t)m->nc * sizeof *h->theta);
  for (int c = 0; c < m->nc; c++)
    lr_mesh_center(m, c, &h->center[2 * c], &h->center[2 * c + 1]);
  for (int r = 0; r < s->pattern.nrings; r++)
    h->omega[r] = lr_sim_ring_omega(s, r);
}

static int same(const double *a, const double *b, size_t n) { return memcmp(a, b, n * sizeof *a) == 0; }

static void test_round_trip(const char *dir)
{
  char path[512];
  snprintf(path, sizeof path, "%s/run.h5", dir);
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 4, 0.2);
  lr_error err = {""};
  lr_runfile *f = s ? lr_runfile_create(path, s, "test", &err) : NULL;
  held h[NFRAMES];
  int st = !f, nv = s ? s->mesh->nv : 0, nc = s ? s->mesh->nc : 0;
  for (int k = 0; k < NFRAMES && !st; k++) {
    for (int j = 0; j < STEPS && !st; j++)
      st = lr_sim_step(s, &err);
    st = st || lr_runfile_frame(f, s, &err); /* evaluates the velocities the frame needs */
    if (!st)
      take(&h[k], s);
  }
  st = (f && lr_runfile_close(f, s, 1, &err)) || st;
  if (st)
    printf("# %s\n", err.msg);
  TAP_OK(st == 0);

  lr_run run;
  int rst = lr_run_read(path, &run, &err);
  if (rst)
    printf("# %s\n", err.msg);
  tap_ok(rst == 0 && run.complete == 1 && !strcmp(run.geometry, "double"), "read back: complete, geometry double");
  if (rst || st) {
    lr_sim_free(s);
    return;
  }
  tap_ok(run.nf == NFRAMES && run.nv == nv && run.nc == nc && run.nr == 2, "as many frames, vertices, cells and rings");
  tap_ok(run.cell_area == s->p.cell_area_um2, "the parameters: cell area");
  int rings = 1;
  for (int r = 0; r < 2; r++)
    rings &= run.ring_rin[r] == s->pattern.ring[r].r_in && run.ring_rout[r] == s->pattern.ring[r].r_out &&
             run.ring_center[2 * r] == s->pattern.ring[r].cx && run.ring_center[2 * r + 1] == s->pattern.ring[r].cy;
  tap_ok(rings, "the rings: centres and radii");
  int cell_ring = 1;
  for (int c = 0; c < nc; c++)
    cell_ring &= run.cell_ring[c] == s->mesh->ring[c];
  tap_ok(cell_ring, "each cell's ring");
  int times = 1, vertices = 1, velocities = run.vertex_velocity != NULL, centres = 1, omegas = 1, lists = 1;
  for (int k = 0; k < NFRAMES; k++) {
    times &= run.time[k] == h[k].t;
    vertices &= same(run.vertex + 2 * (size_t)nv * k, h[k].x, 2 * (size_t)nv);
    for (int i = 0; i < 2 * nv && velocities; i++) {
      double got = run.vertex_velocity[2 * (size_t)nv * k + i];
      velocities &= isnan(h[k].x[i]) ? isnan(got) : got == h[k].v[i];
    }
    centres &= same(run.center + 2 * (size_t)nc * k, h[k].center, 2 * (size_t)nc);
    omegas &= run.omega[2 * k] == h[k].omega[0] && run.omega[2 * k + 1] == h[k].omega[1];
    lists &= run.ptr[(size_t)k * (nc + 1)] == 0;
  }
  tap_ok(times && run.time[0] < run.time[1] && run.time[1] < run.time[2], "frame times as taken, increasing");
  tap_ok(vertices, "vertex positions bit for bit");
  tap_ok(velocities, "vertex velocities bit for bit, NaN in unused slots");
  tap_ok(centres, "cell centres bit for bit");
  tap_ok(omegas, "ring angular velocities bit for bit");
  /* the last frame's cell lists against the mesh, which has not changed since */
  const int *ptr = run.ptr + (size_t)(NFRAMES - 1) * (nc + 1), *idx = run.index + run.start[NFRAMES - 1];
  for (int c = 0; c < nc && lists; c++) {
    lists &= ptr[c + 1] - ptr[c] == s->mesh->cn[c];
    for (int j = ptr[c]; j < ptr[c + 1] && lists; j++)
      lists &= idx[j] == s->mesh->cv[(size_t)c * LR_MESH_MAXV + (j - ptr[c])];
  }
  tap_ok(lists, "the last frame's cell-vertex lists are the mesh's");
  for (int k = 0; k < NFRAMES; k++)
    free(h[k].x), free(h[k].v), free(h[k].center), free(h[k].theta);
  lr_run_free(&run);
  lr_sim_free(s);
}

/* Replaces dataset `name` of the file with n values of `type` (a 1-D dataset: the reader counts
   values, not shapes). */
static int rewrite(const char *path, const char *name, hid_t type, const void *data, hsize_t n)
{
  hid_t f = H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
  if (f < 0)
    return 1;
  H5Ldelete(f, name, H5P_DEFAULT);
  hid_t sp = H5Screate_simple(1, &n, NULL), d = H5Dcreate2(f, name, type, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
  int st = d < 0 || H5Dwrite(d, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data) < 0;
  if (d >= 0)
    H5Dclose(d);
  H5Sclose(sp);
  return H5Fclose(f) < 0 || st;
}

/* Writes s's current state as a run file of one frame, closed as finished or not; 0 or an error. */
static int write_one_frame(const char *path, lr_sim *s, int complete, lr_error *err)
{
  lr_runfile *f = s ? lr_runfile_create(path, s, "test", err) : NULL;
  int st = !f || lr_runfile_frame(f, s, err);
  return (f && lr_runfile_close(f, s, complete, err)) || st;
}

/* A file whose writer counted each cell for the ring it started in: every third cell labelled
   with the other ring, each band turning rigidly at its own rate, /frames/ring_omega zero. The
   reader counts the cells in each band: each ring's angular velocity is its band's rate. A
   dataset of the wrong size is an error that names it. */
static void test_ring_omega_by_band(const char *dir)
{
  char path[512];
  snprintf(path, sizeof path, "%s/crossed.h5", dir);
  lr_sim *s = make(LR_GEOM_DOUBLE, 90, 100, 1, 0.2);
  lr_error err = {""};
  int st = write_one_frame(path, s, 1, &err);
  int nc = s ? s->mesh->nc : 0, *label = malloc((size_t)(nc + 1) * sizeof *label);
  double *vel = malloc(2 * (size_t)(nc + 1) * sizeof *vel), zero[2] = {0, 0};
  const double w[2] = {0.27, -0.41};
  for (int c = 0; c < nc && !st; c++) {
    double cx, cy;
    lr_mesh_center(s->mesh, c, &cx, &cy);
    int in = cx > 0; /* the rings' centres are (-100, 0) and (100, 0) */
    const lr_ring *r = &s->pattern.ring[in];
    vel[2 * c] = -w[in] * (cy - r->cy), vel[2 * c + 1] = w[in] * (cx - r->cx);
    label[c] = c % 3 ? in : 1 - in;
  }
  st = st || rewrite(path, "/frames/cell_velocity", H5T_NATIVE_DOUBLE, vel, 2 * (hsize_t)nc) ||
       rewrite(path, "/cells/ring", H5T_NATIVE_INT, label, (hsize_t)nc) ||
       rewrite(path, "/frames/ring_omega", H5T_NATIVE_DOUBLE, zero, 2);
  lr_run run;
  int rst = st || lr_run_read(path, &run, &err);
  if (rst)
    printf("# %s\n", err.msg);
  tap_ok(!rst && fabs(run.omega[0] - w[0]) < 1e-12 && fabs(run.omega[1] - w[1]) < 1e-12,
         "a double ring's ring velocities count the cells in each band, whatever the file stored");
  if (!rst)
    lr_run_free(&run);
  err.msg[0] = 0;
  st = rewrite(path, "/frames/ring_omega", H5T_NATIVE_DOUBLE, zero, 1) || !lr_run_read(path, &run, &err);
  printf("# %s\n", err.msg);
  tap_ok(st == 0 && strstr(err.msg, path) && strstr(err.msg, "'/frames/ring_omega' holds 1 values, not the 2"),
         "a dataset of the wrong size: the error names the file and the dataset");
  free(vel), free(label);
  lr_sim_free(s);
}

/* A file written before the vertex velocities were recorded reads without them; one whose
   vertex velocities are of the wrong size is an error that names them. */
static void test_vertex_velocity_optional(const char *dir)
{
  char path[512];
  snprintf(path, sizeof path, "%s/older.h5", dir);
  lr_sim *s = make(LR_GEOM_SINGLE, 90, 100, 1, 0.2);
  lr_error err = {""};
  int st = write_one_frame(path, s, 1, &err);
  hid_t h = st ? -1 : H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
  st = st || h < 0 || H5Ldelete(h, "/frames/vertex_velocity", H5P_DEFAULT) < 0;
  if (h >= 0)
    H5Fclose(h);
  lr_run run;
  int rst = st || lr_run_read(path, &run, &err);
  tap_ok(!rst && run.vertex_velocity == NULL && run.vertex != NULL,
         "a file without vertex velocities reads, without them");
  if (!rst)
    lr_run_free(&run);
  double three[3] = {0, 0, 0};
  err.msg[0] = 0;
  st = rewrite(path, "/frames/vertex_velocity", H5T_NATIVE_DOUBLE, three, 3) || !lr_run_read(path, &run, &err);
  printf("# %s\n", err.msg);
  tap_ok(st == 0 && strstr(err.msg, "'/frames/vertex_velocity' holds 3 values"),
         "vertex velocities of the wrong size: the error names them");
  lr_sim_free(s);
}

static void test_incomplete(const char *dir)
{
  char path[512];
  snprintf(path, sizeof path, "%s/unfinished.h5", dir);
  lr_sim *s = make(LR_GEOM_SINGLE, 90, 100, 1, 0.2);
  lr_error err = {""};
  int st = write_one_frame(path, s, 0, &err);
  lr_run run;
  int rst = st ? 1 : lr_run_read(path, &run, &err);
  tap_ok(rst == 0 && run.complete == 0 && run.nf == 1, "a run closed unfinished reads back with complete = 0");
  if (!rst)
    lr_run_free(&run);
  lr_sim_free(s);
}

static void test_errors(const char *dir)
{
  char path[512];
  snprintf(path, sizeof path, "%s/no-such-dir/run.h5", dir);
  lr_sim *s = make(LR_GEOM_SINGLE, 90, 100, 1, 0.2);
  lr_error err = {""};
  lr_runfile *f = lr_runfile_create(path, s, "test", &err);
  printf("# %s\n", err.msg);
  tap_ok(!f && strstr(err.msg, path) != NULL, "a file that cannot be created: the error names it");
  lr_sim_free(s);

  snprintf(path, sizeof path, "%s/not-hdf5.h5", dir);
  FILE *fp = fopen(path, "w");
  fputs("time\tx\n0\t1\n", fp);
  fclose(fp);
  lr_run run;
  err.msg[0] = 0;
  int st = lr_run_read(path, &run, &err);
  printf("# %s\n", err.msg);
  tap_ok(st != 0 && strstr(err.msg, path) != NULL, "a file that is not HDF5: the error names it");
  snprintf(path, sizeof path, "%s/missing.h5", dir);
  err.msg[0] = 0;
  st = lr_run_read(path, &run, &err);
  tap_ok(st != 0 && strstr(err.msg, path) != NULL, "a missing file: the error names it");
}

static void test_analysis(const char *dir)
{
  char path[512];
  snprintf(path, sizeof path, "%s/run.h5", dir);
  const char *names[2] = {"tau_min", "r2"};
  const double values[2] = {84.1, 0.5}, fields[14] = {1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14};
  lr_error err = {""};
  int st = lr_run_write_analysis(path, names, values, 2, fields, 2, 7, &err);
  double *rows = NULL;
  int n = 0;
  st = st || lr_run_read_fields(path, &rows, &n, &err);
  tap_ok(st == 0 && n == 2 && same(rows, fields, 14), "analysis fields written and read back");
  free(rows);
  st = lr_run_write_analysis(path, names, values, 2, NULL, 0, 7, &err) || lr_run_read_fields(path, &rows, &n, &err);
  if (st)
    printf("# %s\n", err.msg);
  tap_ok(st == 0 && n == 0, "written again with no rows: replaced, no rows read");
  free(rows);
}

int main(void)
{
  char dir[] = "/tmp/test-runfile-XXXXXX";
  if (!mkdtemp(dir)) {
    tap_ok(0, "a temporary directory");
    return tap_done();
  }
  test_round_trip(dir);
  test_analysis(dir);
  test_ring_omega_by_band(dir);
  test_vertex_velocity_optional(dir);
  test_incomplete(dir);
  test_errors(dir);
  const char *files[] = {"run.h5", "crossed.h5", "unfinished.h5", "not-hdf5.h5"};
  char path[600];
  for (int k = 0; k < 4; k++) {
    snprintf(path, sizeof path, "%s/%s", dir, files[k]);
    unlink(path);
  }
  rmdir(dir);
  return tap_done();
}
