/* The in-memory run record against the run file: the same frames and events, bit for bit, as
   lr_run_read gives back from the file written alongside it. */
#include "runio/runfile.h"
#include "runio/runrecord.h"
#include "model/runloop.h"
#include "tap.h"

#include <stdlib.h>
#include <string.h>
#include <unistd.h>

typedef struct {
  lr_runfile *f;
  lr_run_record *rec;
} sinks;

static int both(lr_sim *s, void *user, lr_error *err)
{
  sinks *k = user;
  int st = lr_run_record_frame(k->rec, s, err);
  return st ? st : lr_runfile_frame(k->f, s, err);
}

static int same(const void *a, const void *b, size_t n) { return n == 0 || memcmp(a, b, n) == 0; }

/* NaN slots compare equal bit for bit: both copy the same doubles */
static void compare(const lr_run *a, const lr_run *b, const char *what)
{
  char name[128];
  snprintf(name, sizeof name, "%s: sizes", what);
  tap_ok(a->nv == b->nv && a->nc == b->nc && a->nr == b->nr && a->nf == b->nf && a->ne == b->ne, name);
  if (!(a->nv == b->nv && a->nc == b->nc && a->nr == b->nr && a->nf == b->nf && a->ne == b->ne)) {
    printf("#   nf %d/%d ne %d/%d\n", a->nf, b->nf, a->ne, b->ne);
    return;
  }
  size_t nf = (size_t)a->nf, nc = (size_t)a->nc, nv = (size_t)a->nv, nr = (size_t)a->nr, ne = (size_t)a->ne;
  size_t nidx = (size_t)(a->start[nf - 1] + a->ptr[nf * (nc + 1) - 1]);
  snprintf(name, sizeof name, "%s: geometry and cell area", what);
  tap_ok(!strcmp(a->geometry, b->geometry) && a->cell_area == b->cell_area, name);
  struct {
    const char *name;
    const void *x, *y;
    size_t bytes;
  } arrays[] = {
      {"ring centres", a->ring_center, b->ring_center, 2 * nr * sizeof(double)},
      {"ring radii", a->ring_rin, b->ring_rin, nr * sizeof(double)},
      {"outer radii", a->ring_rout, b->ring_rout, nr * sizeof(double)},
      {"cell rings", a->cell_ring, b->cell_ring, nc * sizeof(int)},
      {"times", a->time, b->time, nf * sizeof(double)},
      {"cell centres", a->center, b->center, 2 * nf * nc * sizeof(double)},
      {"cell velocities", a->velocity, b->velocity, 2 * nf * nc * sizeof(double)},
      {"vertices", a->vertex, b->vertex, 2 * nf * nv * sizeof(double)},
      {"vertex velocities", a->vertex_velocity, b->vertex_velocity, 2 * nf * nv * sizeof(double)},
      {"ring omegas", a->omega, b->omega, nf * nr * sizeof(double)},
      {"vertex-list rows", a->ptr, b->ptr, nf * (nc + 1) * sizeof(int)},
      {"vertex-list starts", a->start, b->start, nf * sizeof(long long)},
      {"vertex lists", a->index, b->index, nidx * sizeof(int)},
      {"event times", a->ev_time, b->ev_time, ne * sizeof(double)},
      {"event cells", a->ev_cells, b->ev_cells, 4 * ne * sizeof(int)},
      {"event centres", a->ev_centers, b->ev_centers, 8 * ne * sizeof(double)},
  };
  for (size_t k = 0; k < sizeof arrays / sizeof arrays[0]; k++) {
    snprintf(name, sizeof name, "%s: %s as in the file", what, arrays[k].name);
    tap_ok(same(arrays[k].x, arrays[k].y, arrays[k].bytes), name);
  }
}

static void check(const char *what, const char *geometry, double t_end)
{
  lr_params p;
  lr_params_default(&p);
  p.t_end_h = t_end;
  p.geometry = !strcmp(geometry, "single") ? LR_GEOM_SINGLE : LR_GEOM_DOUBLE;
  lr_error err = {""};
  char path[] = "/tmp/test-runrecord-XXXXXX";
  int fd = mkstemp(path);
  close(fd);
  lr_sim *s = lr_sim_alloc(&p, 3, &err);
  lr_run_record rec;
  lr_runfile *f = s ? lr_runfile_create(path, s, "test", &err) : NULL;
  int st = !f || lr_run_record_init(&rec, s, &err);
  if (!st) {
    sinks k = {f, &rec};
    lr_run_hooks h = {both, &k, NULL};
    st = lr_sim_run(s, &h, &err);
  }
  if (f)
    st |= lr_runfile_close(f, s, !st, &err);
  if (!tap_ok(st == LR_OK, what))
    printf("#   %s\n", err.msg);
  lr_run back;
  if (!st && !tap_ok(lr_run_read(path, &back, &err) == LR_OK, "the file reads back"))
    printf("#   %s\n", err.msg);
  else if (!st) {
    if (p.geometry == LR_GEOM_DOUBLE)
      tap_ok(back.ne > 0, "the double ring has topological events to compare");
    compare(&rec.run, &back, what);
    lr_run_free(&back);
  }
  if (f)
    lr_run_record_free(&rec);
  lr_sim_free(s);
  remove(path);
}

int main(void)
{
  check("double ring, 3 h", "double", 3);
  check("single ring, 2 h", "single", 2);
  return tap_done();
}
