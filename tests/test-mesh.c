/* Mesh construction and topological changes, checked by the invariants (each cell a simple
   counter-clockwise polygon, three faces a vertex, consistent incidence, degree 3, planarity)
   on constructed cases: bulk T1, edge detachment, edge joining, and the refusals. */
#include "mesh/mesh.h"
#include "mesh/pattern.h"
#include "mesh/topo.h"
#include "model/params.h"
#include "tap.h"

#include <gsl/gsl_rng.h>
#include <stdlib.h>
#include <string.h>

static lr_mesh *build(lr_geometry g, double r_in, double r_out)
{
  lr_params p;
  lr_params_default(&p);
  p.geometry = g, p.r_in_um = r_in, p.r_out_um = r_out;
  lr_pattern pat;
  lr_params_pattern(&p, &pat);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  double *pts;
  int *real, *ring, n;
  lr_error err;
  lr_pattern_seeds(&pat, p.cell_area_um2, 0.02, rng, &pts, &real, &ring, &n, &err);
  lr_mesh *m = lr_mesh_voronoi(pts, real, ring, n, &err);
  free(pts), free(real), free(ring);
  gsl_rng_free(rng);
  return m;
}

/* Finds an edge whose faces match: want_right_out, ends_out = number of exterior end faces. */
static int find_edge(const lr_mesh *m, int right_out, int ends_out, int *a, int *b)
{
  for (int k = 0; k < m->ne; k++) {
    int r, pa, pb;
    lr_topo_faces(m, m->e[k].left, m->e[k].a, m->e[k].b, &r, &pa, &pb);
    int eo = (pa == LR_OUT) + (pb == LR_OUT);
    if ((r == LR_OUT) == right_out && eo == ends_out && m->cn[m->e[k].left] > 3 &&
        (r == LR_OUT || m->cn[r] > 3)) {
      *a = m->e[k].a, *b = m->e[k].b;
      return 1;
    }
  }
  return 0;
}

static void shrink(lr_mesh *m, int a, int b)
{
  /* bring the ends together about the midpoint, as a T1 finds them */
  double mx = 0.5 * (m->x[2 * a] + m->x[2 * b]), my = 0.5 * (m->x[2 * a + 1] + m->x[2 * b + 1]);
  m->x[2 * a] = mx + 0.1 * (m->x[2 * a] - mx), m->x[2 * a + 1] = my + 0.1 * (m->x[2 * a + 1] - my);
  m->x[2 * b] = mx + 0.1 * (m->x[2 * b] - mx), m->x[2 * b + 1] = my + 0.1 * (m->x[2 * b + 1] - my);
}

static int neighbours(const lr_mesh *m, int p, int q)
{
  for (int k = m->nb_ptr[p]; k < m->nb_ptr[p + 1]; k++)
    if (m->nb[k] == q)
      return 1;
  return 0;
}

int main(void)
{
  lr_error err;
  lr_mesh *m = build(LR_GEOM_DISK, 0, 60);
  TAP_OK(m != NULL);
  TAP_OK(lr_mesh_check(m, &err) == 0);
  int nc = m->nc, nv = m->nv;
  /* Euler for a disk-like tissue: V - E + F = 1 (cells only, no exterior face) */
  TAP_OK(m->nv - m->ne + m->nc == 1);

  const char *names[3] = {"bulk T1", "detachment at the edge", "joining at the edge"};
  int right_out[3] = {0, 0, 1}, ends_out[3] = {0, 1, 0};
  lr_t1_kind kinds[3] = {LR_T1_BULK, LR_T1_DETACH, LR_T1_JOIN};
  for (int k = 0; k < 3; k++) {
    int a, b;
    if (!find_edge(m, right_out[k], ends_out[k], &a, &b)) {
      tap_ok(0, names[k]);
      continue;
    }
    shrink(m, a, b);
    lr_t1 t1;
    lr_t1_refusal why = lr_topo_t1(m, a, b, 0.75, &t1);
    tap_ok(why == LR_T1_OK, names[k]);
    lr_mesh_update_topology(m);
    tap_ok(t1.kind == kinds[k], "the change is of the expected kind");
    tap_ok(lr_mesh_check(m, &err) == 0, "invariants hold after it");
    if (err.msg[0] && lr_mesh_check(m, &err))
      printf("#   %s\n", err.msg);
    tap_ok(m->nc == nc && m->nv == nv, "cell and vertex counts conserved");
    if (t1.lost_a >= 0 && t1.lost_b >= 0)
      tap_ok(!neighbours(m, t1.lost_a, t1.lost_b), "the lost pair no longer touches");
    if (t1.gained_a >= 0 && t1.gained_b >= 0)
      tap_ok(neighbours(m, t1.gained_a, t1.gained_b), "the gained pair touches");
    double d = hypot(m->x[2 * t1.va] - m->x[2 * t1.vb], m->x[2 * t1.va + 1] - m->x[2 * t1.vb + 1]);
    tap_close(d, 0.75, 1e-12, "the new edge has the requested length (no flip-flop)");
  }
  lr_mesh_free(m);

  /* a one-cell-wide train: every junction spans the ring, its T1 would split the tissue */
  m = build(LR_GEOM_SINGLE, 90, 100);
  TAP_OK(m && lr_mesh_check(m, &err) == 0);
  int a, b;
  TAP_OK(find_edge(m, 0, 2, &a, &b));
  lr_t1 t1;
  TAP_OK(lr_topo_t1(m, a, b, 0.75, &t1) == LR_T1_SPLITS_TISSUE);
  TAP_OK(lr_mesh_check(m, &err) == 0); /* unchanged */
  /* a triangle cannot lose a side */
  lr_mesh_free(m);

  /* invariant checks catch broken meshes */
  m = build(LR_GEOM_DISK, 0, 40);
  int c = 0, tmp = m->cv[c * LR_MESH_MAXV];
  m->cv[c * LR_MESH_MAXV] = m->cv[c * LR_MESH_MAXV + 1];
  m->cv[c * LR_MESH_MAXV + 1] = tmp;
  TAP_OK(lr_mesh_check(m, &err) != 0); /* a twisted cell */
  m->cv[c * LR_MESH_MAXV + 1] = m->cv[c * LR_MESH_MAXV];
  m->cv[c * LR_MESH_MAXV] = tmp;
  TAP_OK(lr_mesh_check(m, &err) == 0);
  int v = m->cv[0];
  m->x[2 * v] += 1000;
  TAP_OK(lr_mesh_check(m, &err) != 0); /* a vertex thrown across the tissue */
  lr_mesh_free(m);
  return tap_done();
}
