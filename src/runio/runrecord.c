/* In-memory run records: the frames and events that lr_runfile writes, as the reader lays them out. */
#include "runio/runrecord.h"

#include <stdlib.h>
#include <string.h>

/* Resizes *p to n elements of size elem; keeps it on failure. */
static int resize(void *p, size_t n, size_t elem)
{
  void *q = realloc(*(void **)p, (n ? n : 1) * elem);
  if (!q)
    return LR_ENOMEM;
  *(void **)p = q;
  return LR_OK;
}

int lr_run_record_init(lr_run_record *r, const lr_sim *s, lr_error *err)
{
  memset(r, 0, sizeof *r);
  lr_run *run = &r->run;
  const lr_mesh *m = s->mesh;
  snprintf(run->geometry, sizeof run->geometry, "%s", lr_pattern_geometry_name(s->p.geometry));
  run->nv = m->nv, run->nc = m->nc, run->nr = s->pattern.nrings;
  run->cell_area = s->p.cell_area_um2;
  int nr = run->nr;
  run->ring_center = malloc(2 * (size_t)(nr ? nr : 1) * sizeof(double));
  run->ring_rin = malloc((size_t)(nr ? nr : 1) * sizeof(double));
  run->ring_rout = malloc((size_t)(nr ? nr : 1) * sizeof(double));
  run->cell_ring = malloc((size_t)m->nc * sizeof(int));
  if (!run->ring_center || !run->ring_rin || !run->ring_rout || !run->cell_ring) {
    lr_run_free(run);
    return lr_error_set(err, LR_ENOMEM, "out of memory for the run's record");
  }
  for (int k = 0; k < nr; k++) {
    run->ring_center[2 * k] = s->pattern.ring[k].cx, run->ring_center[2 * k + 1] = s->pattern.ring[k].cy;
    run->ring_rin[k] = s->pattern.ring[k].r_in, run->ring_rout[k] = s->pattern.ring[k].r_out;
  }
  memcpy(run->cell_ring, m->ring, (size_t)m->nc * sizeof(int));
  return LR_OK;
}

/* Room for one more frame, n more vertex-list entries and ne more events. */
static int reserve(lr_run_record *r, size_t n, size_t ne)
{
  lr_run *run = &r->run;
  size_t nf = (size_t)run->nf, nv = (size_t)run->nv, nc = (size_t)run->nc, nr = (size_t)run->nr;
  if (nf == r->cap_frames) {
    size_t c = 2 * r->cap_frames + 64;
    if (resize(&run->time, c, sizeof(double)) || resize(&run->center, c * 2 * nc, sizeof(double)) ||
        resize(&run->velocity, c * 2 * nc, sizeof(double)) || resize(&run->vertex, c * 2 * nv, sizeof(double)) ||
        resize(&run->vertex_velocity, c * 2 * nv, sizeof(double)) ||
        resize(&run->omega, c * nr, sizeof(double)) || resize(&run->ptr, c * (nc + 1), sizeof(int)) ||
        resize(&run->start, c, sizeof(long long)))
      return LR_ENOMEM;
    r->cap_frames = c;
  }
  size_t used = nf ? (size_t)(run->start[nf - 1] + run->ptr[nf * (nc + 1) - 1]) : 0;
  if (used + n > r->cap_index) {
    size_t c = 2 * (used + n);
    if (resize(&run->index, c, sizeof(int)))
      return LR_ENOMEM;
    r->cap_index = c;
  }
  if ((size_t)run->ne + ne > r->cap_events) {
    size_t c = 2 * ((size_t)run->ne + ne);
    if (resize(&run->ev_time, c, sizeof(double)) || resize(&run->ev_cells, 4 * c, sizeof(int)) ||
        resize(&run->ev_centers, 8 * c, sizeof(double)))
      return LR_ENOMEM;
    r->cap_events = c;
  }
  return LR_OK;
}

int lr_run_record_frame(lr_run_record *r, lr_sim *s, lr_error *err)
{
  int st = s->evaluated ? LR_OK : lr_sim_velocities(s, err);
  if (st)
    return st;
  lr_run *run = &r->run;
  const lr_mesh *m = s->mesh;
  size_t nf = (size_t)run->nf, nv = (size_t)run->nv, nc = (size_t)run->nc, nr = (size_t)run->nr, n = 0;
  for (int c = 0; c < m->nc; c++)
    n += (size_t)m->cn[c];
  int nev;
  const lr_event *events = lr_sim_events(s, &nev);
  if (reserve(r, n, (size_t)nev))
    return lr_error_set(err, LR_ENOMEM, "out of memory for the run's record (frame %zu)", nf);
  run->time[nf] = s->t;
  memcpy(run->vertex + nf * 2 * nv, m->x, 2 * nv * sizeof(double));
  lr_sim_vertex_velocities(s, run->vertex_velocity + nf * 2 * nv);
  double *center = run->center + nf * 2 * nc;
  for (int c = 0; c < m->nc; c++)
    lr_mesh_center(m, c, &center[2 * c], &center[2 * c + 1]);
  memcpy(run->velocity + nf * 2 * nc, s->cmove, 2 * nc * sizeof(double));
  for (size_t k = 0; k < nr; k++)
    run->omega[nf * nr + k] =
        lr_pattern_ring_omega(&s->pattern, (int)k, m->ring, center, run->velocity + nf * 2 * nc, m->nc);
  long long start = nf ? run->start[nf - 1] + run->ptr[nf * (nc + 1) - 1] : 0;
  int *ptr = run->ptr + nf * (nc + 1), *idx = run->index + start;
  ptr[0] = 0;
  for (int c = 0; c < m->nc; c++) {
    memcpy(idx + ptr[c], m->cv + (size_t)c * LR_MESH_MAXV, (size_t)m->cn[c] * sizeof *idx);
    ptr[c + 1] = ptr[c] + m->cn[c];
  }
  run->start[nf] = start;
  for (int k = 0; k < nev; k++) {
    const lr_event *e = &events[k];
    int *cells = run->ev_cells + 4 * (size_t)run->ne;
    run->ev_time[run->ne] = e->t;
    cells[0] = e->lost_a, cells[1] = e->lost_b, cells[2] = e->gained_a, cells[3] = e->gained_b;
    memcpy(run->ev_centers + 8 * (size_t)run->ne, e->center, 8 * sizeof(double));
    run->ne++;
  }
  run->nf++;
  return LR_OK;
}

void lr_run_record_free(lr_run_record *r)
{
  lr_run_free(&r->run);
  r->cap_frames = r->cap_index = r->cap_events = 0;
}
