/* Mesh construction and topological changes, checked by the invariants (each cell a simple
   counter-clockwise polygon, three faces a vertex, consistent incidence, degree 3, planarity)
   on constructed cases: bulk T1, edge detachment, edge joining, zips across the exterior, splits,
   a hole closing, and the refusals; on random T1s in a shaken tissue (with the fallback
   placements of the new edge and the rollback of refused ones); on random zips and one whose
   geometry fails after the change (its rollback); and the polygon check. */
#include "mesh/mesh.h"
#include "mesh/meshcheck.h"
#include "mesh/voronoi.h"
#include "mesh/pattern.h"
#include "mesh/topo.h"
#include "model/params.h"
#include "meshes.h"
#include "simtest.h"
#include "tap.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Cells of 100 um^2, so a 10 um band holds a train one cell wide. */
static lr_mesh *build(lr_geometry g, double r_in, double r_out)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  p.geometry = g, p.r_in_um = r_in, p.r_out_um = r_out, p.cell_area_um2 = 100;
  lr_pattern pat;
  lr_params_pattern(&p, &pat);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  double *pts;
  int *real, *ring, n;
  lr_error err;
  lr_pattern_seeds(&pat, -1, p.cell_area_um2, 0.02, rng, &pts, &real, &ring, &n, &err);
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

static int next_of(const lr_mesh *m, int c, int v)
{
  return m->cv[(size_t)c * LR_MESH_MAXV + (lr_mesh_index(m, c, v) + 1) % m->cn[c]];
}

static void insert_after(lr_mesh *m, int c, int after, int v)
{
  int *l = m->cv + (size_t)c * LR_MESH_MAXV, k = lr_mesh_index(m, c, after) + 1;
  memmove(l + k + 1, l + k, (size_t)(m->cn[c] - k) * sizeof *l);
  l[k] = v;
  m->cn[c]++;
}

static int neighbours(const lr_mesh *m, int p, int q)
{
  for (int k = 0; k < m->nn[p]; k++)
    if (m->nb[(size_t)p * LR_MESH_MAXV + k] == q)
      return 1;
  return 0;
}

/* A three-edge hole a -> b -> c opened by hand at the first interior vertex a, its cells X, Y,
   Z around it, b and c taken from spare slots; a, b, c move from the vertex P towards a_int,
   b_int, c_int (the far ends of a's edges) by d[0..2] um, at most 70% of the way. Fails
   unless X, Y and Z touch pairwise before. */
typedef struct {
  int a, b, c, X, Y, Z, a_int, b_int, c_int, live;
  double P[2];
} hole;

static int open_hole(lr_mesh *m, const double d[3], hole *h)
{
  int a = -1, s[2];
  for (int v = 0; v < m->nv && a < 0; v++)
    if (!lr_mesh_vertex_free(m, v) && m->vf[3 * v] != LR_OUT && m->vf[3 * v + 1] != LR_OUT && m->vf[3 * v + 2] != LR_OUT)
      a = v;
  if (a < 0 || lr_mesh_take_slots(m, 2, s))
    return -1;
  int X = m->vf[3 * a], b_int = next_of(m, X, a), Y = lr_mesh_edge_face(m, b_int, a);
  int c_int = next_of(m, Y, a), Z = lr_mesh_edge_face(m, c_int, a), a_int = next_of(m, Z, a), b = s[0], c = s[1];
  if (!neighbours(m, X, Y) || !neighbours(m, Y, Z) || !neighbours(m, Z, X))
    return -1;
  *h = (hole){a, b, c, X, Y, Z, a_int, b_int, c_int, live_vertices(m), {m->x[2 * a], m->x[2 * a + 1]}};
  int targets[3] = {a_int, b_int, c_int}, vs[3] = {a, b, c};
  for (int k = 0; k < 3; k++) {
    const double *t = m->x + 2 * targets[k];
    double len = hypot(t[0] - h->P[0], t[1] - h->P[1]), f = fmin(d[k], 0.7 * len) / len;
    m->x[2 * vs[k]] = h->P[0] + f * (t[0] - h->P[0]), m->x[2 * vs[k] + 1] = h->P[1] + f * (t[1] - h->P[1]);
  }
  insert_after(m, X, a, b);                                     /* a_int, a, b, b_int */
  m->cv[(size_t)Y * LR_MESH_MAXV + lr_mesh_index(m, Y, a)] = b; /* b_int, b, c, c_int */
  insert_after(m, Y, b, c);
  insert_after(m, Z, c_int, c); /* c_int, c, a, a_int */
  int fa[3] = {X, Z, LR_OUT}, fb[3] = {X, Y, LR_OUT}, fc[3] = {Y, Z, LR_OUT};
  memcpy(m->vf + 3 * a, fa, sizeof fa), memcpy(m->vf + 3 * b, fb, sizeof fb), memcpy(m->vf + 3 * c, fc, sizeof fc);
  return lr_mesh_update_topology(m);
}

/* One cell with the given outline (n points), to test the polygon check on. */
static int polygon_valid(const double *xy, int n)
{
  lr_mesh *m = lr_mesh_alloc(n, 1);
  for (int j = 0; j < n; j++) {
    m->x[2 * j] = xy[2 * j], m->x[2 * j + 1] = xy[2 * j + 1];
    m->cv[j] = j;
  }
  m->cn[0] = n;
  int ok = lr_mesh_cell_valid(m, 0);
  lr_mesh_free(m);
  return ok;
}

/* Simple and counter-clockwise, by construction: a concave arrow, a polygon that is not
   star-shaped from its vertex mean (a C), a bow-tie, a pentagram (winding number 2: every edge
   turns counter-clockwise about the centre), a clockwise square. */
static void test_polygons(void)
{
  double arrow[] = {0, 0, 4, 2, 0, 4, 1, 2};
  double c_shape[] = {0, 0, 6, 0, 6, 1, 1, 1, 1, 5, 6, 5, 6, 6, 0, 6};
  double bowtie[] = {0, 0, 2, 2, 2, 0, 0, 2};
  double star[10], square_cw[] = {0, 0, 0, 1, 1, 1, 1, 0};
  for (int j = 0; j < 5; j++)
    star[2 * j] = cos(M_PI / 2 + 4 * M_PI * j / 5), star[2 * j + 1] = sin(M_PI / 2 + 4 * M_PI * j / 5);
  tap_ok(polygon_valid(arrow, 4), "a concave arrow is a valid cell");
  tap_ok(polygon_valid(c_shape, 8), "a C-shaped cell (not star-shaped from its vertex mean) is valid");
  tap_ok(!polygon_valid(bowtie, 4), "a bow-tie is not");
  tap_ok(!polygon_valid(star, 5), "a pentagram (winding twice) is not");
  tap_ok(!polygon_valid(square_cw, 4), "a clockwise square is not");
}

/* T1s on random short edges of a shaken disk, reborn 0.75 or 3 um long: an accepted one leaves a
   mesh that passes every invariant, a refused one leaves the mesh exactly as it was. Counts the
   T1s whose new edge is not the perpendicular of full length (the fallback placements). */
static void test_random_t1s(void)
{
  lr_mesh *m = build(LR_GEOM_DISK, 0, 60);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 17);
  jitter(m, r, 1.5, 20); /* shaken hard: squeezed, concave cells */
  lr_error err;
  int accepted = 0, refused = 0, broken = 0, changed = 0, fallback = 0, tried = 0;
  mesh_copy start = {0}, shrunk = {0};
  copy_take(&start, m);
  for (int trial = 0; trial < 6000 && lr_mesh_check(m, &err) == 0; trial++) {
    const lr_edge e = m->e[gsl_rng_uniform_int(r, (unsigned long)m->ne)];
    double ex = m->x[2 * e.b] - m->x[2 * e.a], ey = m->x[2 * e.b + 1] - m->x[2 * e.a + 1];
    shrink(m, e.a, e.b);
    if (lr_mesh_check(m, &err) == 0) { /* the shrunk mesh is valid: try the T1 */
      tried++;
      copy_take(&shrunk, m);
      lr_t1 t1;
      double len = trial % 2 ? 0.75 : 3; /* the long new edges are the ones often refused */
      if (lr_topo_t1(m, e.a, e.b, len, &t1) == LR_T1_OK) {
        accepted++;
        broken += lr_mesh_update_topology(m) || lr_mesh_check(m, &err);
        double nx = m->x[2 * t1.vb] - m->x[2 * t1.va], ny = m->x[2 * t1.vb + 1] - m->x[2 * t1.va + 1];
        fallback += fabs(nx * ex + ny * ey) > 1e-9 * hypot(ex, ey) || fabs(hypot(nx, ny) - len) > 1e-9;
      } else {
        refused++;
        changed += copy_differs(&shrunk, m);
      }
    }
    copy_restore(&start, m);
  }
  printf("# %d T1s tried: %d accepted (%d placed by the fallback), %d refused\n", tried, accepted, fallback, refused);
  tap_ok(accepted > 100 && broken == 0, "random T1s on a shaken disk leave a valid mesh");
  tap_ok(refused > 0 && changed == 0, "a refused T1 leaves the mesh exactly as it was");
  tap_ok(fallback > 0, "the fallback placements are among them");
  copy_free(&start), copy_free(&shrunk);
  gsl_rng_free(r);
  lr_mesh_free(m);
}

/* Zips between two patches brought 1 um apart and jittered (ten times), for every pair of an edge vertex
   of one and an edge-edge of the other within 6 um: an accepted zip leaves a valid mesh with
   two more vertices, a refused one leaves every array (free slots included) as it was. */
static void test_random_zips(void)
{
  int accepted = 0, refused = 0, broken = 0, changed = 0, valid = 1;
  double shortest = INFINITY; /* of the new junctions */
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  for (int seed = 0; seed < 10; seed++) {
    gsl_rng_set(r, 23 + (unsigned long)seed);
    lr_mesh *m = two_patches_apart(1);
    lr_error err;
    jitter(m, r, 0.6, 1);
    lr_mesh_reserve(m, 2);
    valid &= lr_mesh_check(m, &err) == 0;
    int live0 = live_vertices(m);
    mesh_copy start = {0};
    copy_take(&start, m);
    for (int i = 0; i < m->ne && valid; i++) /* every (edge vertex, other part's edge-edge) pair within 6 um */
      for (int j = 0; j < m->ne; j++) {
        const lr_edge a = m->e[i], b = m->e[j];
        if (a.right != LR_OUT || b.right != LR_OUT || m->ring[a.left] == m->ring[b.left])
          continue;
        const double *p = m->x + 2 * a.a, *q0 = m->x + 2 * b.a, *q1 = m->x + 2 * b.b;
        double ex = q1[0] - q0[0], ey = q1[1] - q0[1], l2 = ex * ex + ey * ey;
        double t = ((p[0] - q0[0]) * ex + (p[1] - q0[1]) * ey) / l2;
        t = t < 0 ? 0 : t > 1 ? 1 : t;
        if (hypot(p[0] - q0[0] - t * ex, p[1] - q0[1] - t * ey) > 6)
          continue;
        lr_t1 z[2];
        if (lr_topo_zip(m, a.a, b.a, b.b, 0.75, z) == LR_T1_OK) {
          accepted++;
          broken += lr_mesh_update_topology(m) || lr_mesh_check(m, &err) || live_vertices(m) != live0 + 2;
          for (int k = 0; k < 2; k++) {
            const double *u = m->x + 2 * z[k].va, *w = m->x + 2 * z[k].vb;
            shortest = fmin(shortest, hypot(w[0] - u[0], w[1] - u[1]));
          }
        } else {
          refused++;
          changed += copy_differs(&start, m);
        }
        copy_restore(&start, m);
      }
    copy_free(&start);
    lr_mesh_free(m);
  }
  gsl_rng_free(r);
  printf("# zips: %d accepted (%d broken), %d refused (%d changed); shortest new junction %.3g um\n",
         accepted, broken, refused, changed, shortest);
  tap_ok(valid && accepted > 20 && broken == 0, "zips between two jittered patches leave a valid mesh, two vertices more");
  /* a junction below a quarter of the T1 length (0.125 um at the default 0.5) flips at once,
     cooldown or not, so a zip and a split would alternate step after step: the zip keeps a
     quarter of the new length */
  tap_ok(shortest >= 0.25 * 0.75 * (1 - 1e-12), "no zip's junction is born shorter than a quarter of the new length");
  tap_ok(refused > 20 && changed == 0, "a refused zip leaves the mesh exactly as it was");
}

/* A zip whose geometry fails after the change (the strip C gains would cover a vertex of the
   other patch) is rolled back: every array, free slots included, as it was. */
static void test_zip_rollback(void)
{
  lr_mesh *m = two_patches();
  lr_error err;
  lr_mesh_reserve(m, 2);
  int k, j;
  facing_edges(m, 1, &k, &j); /* v ends an edge-edge u -> v of its cell */
  int u = m->e[k].a, v = m->e[k].b, p = m->e[j].a, q = m->e[j].b;
  const double *xp = m->x + 2 * p, *xq = m->x + 2 * q;
  double tx = xq[0] - xp[0], ty = xq[1] - xp[1], len = hypot(tx, ty), mx = 0.5 * (xp[0] + xq[0]), my = 0.5 * (xp[1] + xq[1]);
  tx /= len, ty /= len; /* (ty, -tx) points into the exterior */
  m->x[2 * v] = mx + 0.2 * ty, m->x[2 * v + 1] = my - 0.2 * tx;
  /* u in the strip the zip gives C: 0.05 um off its edge, 0.4 um from the foot along it */
  m->x[2 * u] = mx + 0.4 * tx + 0.05 * ty, m->x[2 * u + 1] = my + 0.4 * ty - 0.05 * tx;
  int valid = lr_mesh_update_topology(m) == 0 && lr_mesh_check(m, &err) == 0;
  if (!valid)
    printf("# %s\n", err.msg);
  mesh_copy before = {0};
  copy_take(&before, m);
  lr_t1_refusal why = lr_topo_zip(m, v, p, q, 0.75, NULL);
  tap_ok(valid && why == LR_T1_INVALID, "a zip that would make its edge's cell cover a vertex is refused");
  tap_ok(!copy_differs(&before, m), "and rolled back: every array (free slots included) as it was");
  copy_free(&before);
  lr_mesh_free(m);
}

/* A zip needs two spare vertex slots: with none it is refused (LR_T1_FULL) and changes nothing;
   given two, the same zip goes through. */
static void test_zip_without_slots(void)
{
  lr_mesh *m = two_patches();
  int k, j;
  facing_edges(m, 1, &k, &j);
  int v = m->e[k].b, p = m->e[j].a, q = m->e[j].b;
  const double *xp = m->x + 2 * p, *xq = m->x + 2 * q;
  double tx = xq[0] - xp[0], ty = xq[1] - xp[1], len = hypot(tx, ty);
  tx /= len, ty /= len; /* v 0.2 um off the middle of p -> q, on the exterior side, as in a zip */
  m->x[2 * v] = 0.5 * (xp[0] + xq[0]) + 0.2 * ty, m->x[2 * v + 1] = 0.5 * (xp[1] + xq[1]) - 0.2 * tx;
  mesh_copy before = {0};
  copy_take(&before, m);
  lr_t1_refusal why = lr_topo_zip(m, v, p, q, 0.75, NULL);
  tap_ok(why == LR_T1_FULL && !copy_differs(&before, m), "a zip with no spare vertex slot is refused and changes nothing");
  lr_mesh_reserve(m, 2);
  lr_error err;
  tap_ok(lr_topo_zip(m, v, p, q, 0.75, NULL) == LR_T1_OK && lr_mesh_update_topology(m) == 0 &&
             lr_mesh_check(m, &err) == 0,
         "with two spare slots the same zip goes through");
  copy_free(&before);
  lr_mesh_free(m);
}

int main(void)
{
  lr_error err;
  test_polygons();
  test_zip_rollback();
  test_zip_without_slots();
  test_random_t1s();
  test_random_zips();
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
  int a, b, found = find_edge(m, 0, 2, &a, &b);
  TAP_OK(found);
  lr_t1 t1;
  TAP_OK(found && lr_topo_t1(m, a, b, 0.75, &t1) == LR_T1_SPLITS_TISSUE);
  TAP_OK(lr_mesh_check(m, &err) == 0); /* unchanged */
  /* nor can it be cut (a split): its cells would keep two vertices each */
  TAP_OK(found && lr_topo_split(m, a, b, &t1) == LR_T1_TRIANGLE);
  TAP_OK(lr_mesh_check(m, &err) == 0);
  lr_mesh_free(m);

  /* zip: two patches facing each other; a vertex of the left one's edge is brought to 0.2 um
     of the nearest edge of the right one's, from the exterior side */
  m = two_patches();
  TAP_OK(m && lr_mesh_check(m, &err) == 0 && lr_mesh_reserve(m, 4) == 0);
  {
    int ek, ej;
    facing_edges(m, 0, &ek, &ej);
    int v = m->e[ek].a, p = m->e[ej].a, q = m->e[ej].b;
    const double *xp = m->x + 2 * p, *xq = m->x + 2 * q;
    double tx = xq[0] - xp[0], ty = xq[1] - xp[1], len = hypot(tx, ty);
    tx /= len, ty /= len;
    /* the foot at the middle of the edge, 0.2 um to its right (the exterior) */
    m->x[2 * v] = 0.5 * (xp[0] + xq[0]) + 0.2 * ty, m->x[2 * v + 1] = 0.5 * (xp[1] + xq[1]) - 0.2 * tx;
    int live = live_vertices(m), C = lr_mesh_edge_face(m, p, q);
    lr_t1 z[2];
    lr_t1_refusal why = lr_topo_zip(m, v, p, q, 0.75, z);
    tap_ok(why == LR_T1_OK, "a zip across the gap between the patches");
    TAP_OK(lr_mesh_update_topology(m) == 0);
    tap_ok(lr_mesh_check(m, &err) == 0, "invariants hold after a zip");
    if (err.msg[0] && lr_mesh_check(m, &err))
      printf("# %s\n", err.msg);
    tap_ok(live_vertices(m) == live + 2, "a zip adds two vertices");
    tap_ok(z[0].kind == LR_T1_ZIP && z[0].gained_b == C && z[1].gained_b == C &&
               neighbours(m, z[0].gained_a, C) && neighbours(m, z[1].gained_a, C) && z[0].gained_a != z[1].gained_a,
           "both cells at the vertex now touch the edge's cell");
    tap_ok(m->vf[3 * v] != LR_OUT && m->vf[3 * v + 1] != LR_OUT && m->vf[3 * v + 2] != LR_OUT,
           "the zipped vertex is inside the tissue");
    /* the same vertex cannot zip again: it is no longer on the edge */
    tap_ok(lr_topo_zip(m, v, p, z[0].vb, 0.75, NULL) != LR_T1_OK, "a zip needs a vertex on the tissue edge");
    TAP_OK(lr_mesh_check(m, &err) == 0); /* unchanged */
    /* a vertex on the tissue side of an edge is refused */
    int w = -1;
    for (int k = 0; k < m->ne && w < 0; k++)
      if (m->e[k].right == LR_OUT && m->ring[m->e[k].left] == 0 && m->x[2 * m->e[k].a] < -30)
        w = m->e[k].a; /* on the left patch's far edge: the right patch faces it from behind */
    int pp = -1, qq = -1;
    for (int k = 0; k < m->ne && pp < 0; k++)
      if (m->e[k].right == LR_OUT && m->ring[m->e[k].left] == 1 && m->x[2 * m->e[k].a] > 30)
        pp = m->e[k].a, qq = m->e[k].b; /* the right patch's far edge */
    tap_ok(lr_topo_zip(m, w, pp, qq, 0.75, NULL) != LR_T1_OK, "a zip from the tissue side is refused");
    TAP_OK(lr_mesh_check(m, &err) == 0);
    /* undo it: B and C detach (the exterior reaches A), then A and C's junction, now with both
       ends on the edge, is cut: two separate patches again */
    int A = z[0].gained_a, n2 = z[1].vb;
    shrink(m, v, n2);
    lr_t1 d;
    TAP_OK(lr_topo_t1(m, v, n2, 0.75, &d) == LR_T1_OK && d.kind == LR_T1_DETACH);
    TAP_OK(lr_mesh_update_topology(m) == 0 && lr_mesh_check(m, &err) == 0);
    lr_t1 sp;
    int ja = -1, jb = -1, ends;
    for (int k = 0; k < m->ne; k++) /* the junction of A and C */
      if ((m->e[k].left == A && m->e[k].right == C) || (m->e[k].left == C && m->e[k].right == A))
        ja = m->e[k].a, jb = m->e[k].b;
    int r_, e1, e2;
    lr_topo_faces(m, lr_mesh_edge_face(m, ja, jb), ja, jb, &r_, &e1, &e2);
    ends = (e1 == LR_OUT) + (e2 == LR_OUT);
    tap_ok(ends == 2, "after the detachment both ends of A and C's junction are on the edge");
    why = lr_topo_split(m, ja, jb, &sp);
    tap_ok(why == LR_T1_OK, "the junction left between the patches is cut (a split)");
    TAP_OK(lr_mesh_update_topology(m) == 0);
    tap_ok(lr_mesh_check(m, &err) == 0, "invariants hold after a split");
    tap_ok(live_vertices(m) == live && !neighbours(m, A, C) && sp.kind == LR_T1_SPLIT,
           "zip, detach and split give two patches with the vertex count they had");
  }
  lr_mesh_free(m);

  /* a three-edge hole around an interior vertex, opened by hand, closes into one vertex */
  m = build(LR_GEOM_DISK, 0, 40);
  TAP_OK(m && lr_mesh_reserve(m, 2) == 0);
  {
    hole h;
    TAP_OK(open_hole(m, (double[3]){0.3, 0.3, 0.3}, &h) == 0);
    tap_ok(lr_mesh_check(m, &err) == 0, "a mesh with a hole passes the invariants");
    tap_ok(lr_topo_close_hole(m, h.a, h.b, h.c) == LR_T1_OK, "the hole closes");
    TAP_OK(lr_mesh_update_topology(m) == 0);
    tap_ok(lr_mesh_check(m, &err) == 0, "invariants hold after closing it");
    tap_ok(live_vertices(m) == h.live - 2 && lr_mesh_vertex_free(m, h.b) && lr_mesh_vertex_free(m, h.c),
           "closing a hole removes two vertices");
    tap_ok(neighbours(m, h.X, h.Y) && neighbours(m, h.Y, h.Z) && neighbours(m, h.Z, h.X),
           "no pair of cells changes contact");
    tap_ok(hypot(m->x[2 * h.a] - h.P[0], m->x[2 * h.a + 1] - h.P[1]) < 0.3, "the vertex is back near where it was");
  }
  lr_mesh_free(m);

  /* the same hole opened as a crack along the edge to a_int (a 70% of the way there, b and c
     0.05 um from the old vertex) is sewn shut: a and c go, b sits between b and c */
  m = build(LR_GEOM_DISK, 0, 40);
  TAP_OK(m && lr_mesh_reserve(m, 2) == 0);
  {
    hole h;
    TAP_OK(open_hole(m, (double[3]){1e9, 0.05, 0.05}, &h) == 0);
    double mid[2] = {0.5 * (m->x[2 * h.b] + m->x[2 * h.c]), 0.5 * (m->x[2 * h.b + 1] + m->x[2 * h.c + 1])};
    tap_ok(lr_mesh_check(m, &err) == 0, "a mesh with a crack passes the invariants");
    tap_ok(lr_topo_sew_hole(m, h.a, h.b, h.c) == LR_T1_OK, "the crack is sewn shut");
    TAP_OK(lr_mesh_update_topology(m) == 0);
    tap_ok(lr_mesh_check(m, &err) == 0, "invariants hold after sewing it");
    tap_ok(live_vertices(m) == h.live - 2 && lr_mesh_vertex_free(m, h.a) && lr_mesh_vertex_free(m, h.c),
           "sewing a crack removes its far corner and one near one");
    tap_ok(neighbours(m, h.X, h.Y) && neighbours(m, h.Y, h.Z) && neighbours(m, h.Z, h.X),
           "no pair of cells changes contact");
    tap_ok(next_of(m, h.X, h.a_int) == h.b && next_of(m, h.Z, h.b) == h.a_int,
           "the edge from a_int now ends at b, between X and Z");
    tap_close(m->x[2 * h.b], mid[0], 1e-12, "b lies midway between b and c (x)");
    tap_close(m->x[2 * h.b + 1], mid[1], 1e-12, "b lies midway between b and c (y)");
  }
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
