/* T1 transitions on the vertex mesh, bulk and tissue edge, with validity checks and rollback. */
#include "mesh/topo.h"

#include "mesh/meshcheck.h"

#include <math.h>
#include <string.h>

static int *list(lr_mesh *m, int c) { return m->cv + (size_t)c * LR_MESH_MAXV; }

static void remove_at(lr_mesh *m, int c, int k)
{
  int *l = list(m, c);
  memmove(l + k, l + k + 1, (size_t)(m->cn[c] - k - 1) * sizeof *l);
  m->cn[c]--;
}

static void insert_at(lr_mesh *m, int c, int k, int v)
{
  int *l = list(m, c);
  memmove(l + k + 1, l + k, (size_t)(m->cn[c] - k) * sizeof *l);
  l[k] = v;
  m->cn[c]++;
}

/* The third face at vertex v once one `x` and one `y` are taken out of its three. */
static int third_face(const lr_mesh *m, int v, int x, int y)
{
  int f[3] = {m->vf[3 * v], m->vf[3 * v + 1], m->vf[3 * v + 2]};
  for (int k = 0; k < 3; k++)
    if (f[k] == x) {
      f[k] = -2;
      break;
    }
  for (int k = 0; k < 3; k++)
    if (f[k] == y) {
      f[k] = -2;
      break;
    }
  for (int k = 0; k < 3; k++)
    if (f[k] != -2)
      return f[k];
  return -2;
}

void lr_topo_faces(const lr_mesh *m, int left, int va, int vb, int *right, int *end_a, int *end_b)
{
  *right = lr_mesh_edge_face(m, vb, va);
  *end_a = third_face(m, va, left, *right);
  *end_b = third_face(m, vb, left, *right);
}

static int share_edge(const lr_mesh *m, int p, int q)
{
  for (int k = 0; k < m->cn[p]; k++) {
    int a = m->cv[(size_t)p * LR_MESH_MAXV + k], b = m->cv[(size_t)p * LR_MESH_MAXV + (k + 1) % m->cn[p]];
    int i = lr_mesh_index(m, q, b);
    if (i >= 0 && m->cv[(size_t)q * LR_MESH_MAXV + (i + 1) % m->cn[q]] == a)
      return 1;
  }
  return 0;
}

/* Puts va, vb in end cell f in place of v, va next to f's neighbour vertex that lies in the
   left cell (va stays in the left cell, vb in the right one). */
static void split_end(lr_mesh *m, int f, int v, int left, int va, int vb)
{
  int k = lr_mesh_index(m, f, v), n = m->cn[f];
  int prev = list(m, f)[(k + n - 1) % n];
  int first = lr_mesh_index(m, left, prev) >= 0;
  list(m, f)[k] = first ? va : vb;
  insert_at(m, f, k + 1, first ? vb : va);
}

/* What a T1, zip, split or hole closure may change, for a rollback. */
typedef struct {
  int nc, cells[4], n[4], list[4][LR_MESH_MAXV];
  int nv, verts[3], vf[3][3];
  double x[3][2];
} snapshot;

static void snap(snapshot *s, const lr_mesh *m, const int *cells, int nc, const int *verts, int nv)
{
  s->nc = nc, s->nv = nv;
  for (int k = 0; k < nc; k++) {
    s->cells[k] = cells[k], s->n[k] = m->cn[cells[k]];
    memcpy(s->list[k], m->cv + (size_t)cells[k] * LR_MESH_MAXV, sizeof s->list[k]);
  }
  for (int k = 0; k < nv; k++) {
    s->verts[k] = verts[k];
    memcpy(s->vf[k], m->vf + 3 * verts[k], sizeof s->vf[k]);
    memcpy(s->x[k], m->x + 2 * verts[k], sizeof s->x[k]);
  }
}

static void restore(const snapshot *s, lr_mesh *m)
{
  for (int k = 0; k < s->nc; k++) {
    m->cn[s->cells[k]] = s->n[k];
    memcpy(m->cv + (size_t)s->cells[k] * LR_MESH_MAXV, s->list[k], sizeof s->list[k]);
  }
  for (int k = 0; k < s->nv; k++) {
    memcpy(m->vf + 3 * s->verts[k], s->vf[k], sizeof s->vf[k]);
    memcpy(m->x + 2 * s->verts[k], s->x[k], sizeof s->x[k]);
  }
}

/* Why the edge between the left and right cells, with end cells pa and pb, cannot flip. */
static lr_t1_refusal t1_refusal(const lr_mesh *m, int left, int right, int pa, int pb)
{
  if (pa == pb && pa != LR_OUT)
    return LR_T1_ADJACENT;
  if (pa == LR_OUT && pb == LR_OUT)
    return LR_T1_SPLITS_TISSUE;
  if (m->cn[left] <= 3 || (right != LR_OUT && m->cn[right] <= 3))
    return LR_T1_TRIANGLE;
  if ((pa != LR_OUT && m->cn[pa] >= LR_MESH_MAXV) || (pb != LR_OUT && m->cn[pb] >= LR_MESH_MAXV))
    return LR_T1_FULL;
  if (pa != LR_OUT && pb != LR_OUT && share_edge(m, pa, pb))
    return LR_T1_ADJACENT;
  return LR_T1_OK;
}

/* Places the new edge va -> vb about the old one's midpoint, va on the left cell's side:
   perpendicular to the old edge, or else pointing at the left cell's centroid (a squeezed,
   near-degenerate corner), at full length or else 0.7 of it. 1 when the changed cells stay
   valid. */
static int place_new_edge(lr_mesh *m, int left, int va, int vb, const int *cells, int nc, int on_edge,
                          double new_length)
{
  double *xa = m->x + 2 * va, *xb = m->x + 2 * vb;
  double mx = 0.5 * (xa[0] + xb[0]), my = 0.5 * (xa[1] + xb[1]);
  double ex = xb[0] - xa[0], ey = xb[1] - xa[1], len = hypot(ex, ey);
  if (len == 0)
    ex = 1, ey = 0, len = 1;
  double dir[2][2] = {{-ey / len, ex / len}, {0, 0}};
  double cx, cy;
  lr_mesh_center(m, left, &cx, &cy);
  double cl = hypot(cx - mx, cy - my);
  int ndir = cl > 0 ? 2 : 1;
  if (cl > 0)
    dir[1][0] = (cx - mx) / cl, dir[1][1] = (cy - my) / cl;
  int ok = 0;
  for (int k = 0; k < 2 * ndir && !ok; k++) {
    double nx = dir[k % ndir][0], ny = dir[k % ndir][1], h = 0.5 * new_length * (k < ndir ? 1 : 0.7);
    xa[0] = mx + h * nx, xa[1] = my + h * ny;
    xb[0] = mx - h * nx, xb[1] = my - h * ny;
    ok = 1;
    for (int f = 0; f < nc; f++)
      if (!lr_mesh_cell_valid(m, cells[f]))
        ok = 0;
    /* on the tissue edge the moved vertices face the exterior, where another part of the tissue
       may lie close (the notches of a double ring): they must not land inside a cell */
    if (ok && on_edge) {
      ok = lr_mesh_point_owner(m, xa, va) < 0 && lr_mesh_point_owner(m, xb, vb) < 0;
      for (int f = 0; f < nc && ok; f++)
        if (lr_mesh_cell_covers(m, cells[f]) >= 0)
          ok = 0;
    }
  }
  return ok;
}

lr_t1_refusal lr_topo_t1(lr_mesh *m, int va, int vb, double new_length, lr_t1 *out)
{
  int left = lr_mesh_edge_face(m, va, vb), right, pa, pb;
  if (left == LR_OUT) { /* va -> vb runs clockwise on a cell: look from the other side */
    int t = va;
    va = vb;
    vb = t;
    left = lr_mesh_edge_face(m, va, vb);
  }
  if (left == LR_OUT)
    return LR_T1_INVALID; /* not an edge of any cell */
  lr_topo_faces(m, left, va, vb, &right, &pa, &pb);
  lr_t1_refusal why = t1_refusal(m, left, right, pa, pb);
  if (why != LR_T1_OK)
    return why;

  int faces[4] = {left, right, pa, pb}, cells[4], nc = 0;
  for (int f = 0; f < 4; f++)
    if (faces[f] != LR_OUT)
      cells[nc++] = faces[f];
  snapshot saved;
  snap(&saved, m, cells, nc, (int[]){va, vb}, 2);

  /* end cells first (their lists still hold their neighbours), then the sides */
  if (pa != LR_OUT)
    split_end(m, pa, va, left, va, vb);
  if (pb != LR_OUT)
    split_end(m, pb, vb, left, va, vb);
  remove_at(m, left, lr_mesh_index(m, left, vb)); /* left keeps va */
  if (right != LR_OUT)
    remove_at(m, right, lr_mesh_index(m, right, va)); /* right keeps vb */
  m->vf[3 * va] = left, m->vf[3 * va + 1] = pa, m->vf[3 * va + 2] = pb;
  m->vf[3 * vb] = right, m->vf[3 * vb + 1] = pa, m->vf[3 * vb + 2] = pb;

  int on_edge = right == LR_OUT || pa == LR_OUT || pb == LR_OUT;
  if (!place_new_edge(m, left, va, vb, cells, nc, on_edge, new_length)) {
    restore(&saved, m);
    return LR_T1_INVALID;
  }
  if (out) {
    out->kind = right == LR_OUT                     ? LR_T1_JOIN
                : (pa == LR_OUT || pb == LR_OUT)    ? LR_T1_DETACH
                                                    : LR_T1_BULK;
    out->lost_a = left, out->lost_b = right, out->gained_a = pa, out->gained_b = pb;
    out->va = va, out->vb = vb;
  }
  return LR_T1_OK;
}

/* The changed cells are simple and counter-clockwise, the moved vertices lie in no other cell
   and no changed cell covers another vertex. */
static int still_planar(const lr_mesh *m, const int *cells, int nc, const int *verts, int nv)
{
  for (int k = 0; k < nc; k++)
    if (!lr_mesh_cell_valid(m, cells[k]) || lr_mesh_cell_covers(m, cells[k]) >= 0)
      return 0;
  for (int k = 0; k < nv; k++)
    if (lr_mesh_point_owner(m, m->x + 2 * verts[k], verts[k]) >= 0)
      return 0;
  return 1;
}

lr_t1_refusal lr_topo_zip(lr_mesh *m, int v, int p, int q, double new_length, lr_t1 out[2])
{
  int C = lr_mesh_edge_face(m, p, q);
  if (C == LR_OUT || lr_mesh_edge_face(m, q, p) != LR_OUT || lr_mesh_vertex_free(m, v))
    return LR_T1_INVALID; /* p -> q is not on the tissue edge */
  /* A holds the edge-edge u -> v, B the edge-edge v -> w */
  int A = LR_OUT, B = LR_OUT, u = -1, w = -1;
  for (int k = 0; k < 3; k++) {
    int f = m->vf[3 * v + k];
    if (f == LR_OUT)
      continue;
    int i = lr_mesh_index(m, f, v), n = m->cn[f];
    int prev = list(m, f)[(i + n - 1) % n], next = list(m, f)[(i + 1) % n];
    if (lr_mesh_edge_face(m, v, prev) == LR_OUT)
      A = f, u = prev;
    if (lr_mesh_edge_face(m, next, v) == LR_OUT)
      B = f, w = next;
  }
  if (A == LR_OUT || B == LR_OUT || A == B)
    return LR_T1_INVALID; /* v is not on the tissue edge */
  if (C == A || C == B || p == v || q == v || p == u || p == w || q == u || q == w)
    return LR_T1_ADJACENT;
  if (share_edge(m, A, C) || share_edge(m, B, C))
    return LR_T1_ADJACENT;
  if (m->cn[A] >= LR_MESH_MAXV || m->cn[B] >= LR_MESH_MAXV || m->cn[C] + 3 > LR_MESH_MAXV)
    return LR_T1_FULL;
  const double *xp = m->x + 2 * p, *xq = m->x + 2 * q, *xv = m->x + 2 * v;
  if (!(lr_mesh_orient(xp, xq, xv) < 0))
    return LR_T1_INVALID; /* v is not on the exterior side of the edge */
  double ex = xq[0] - xp[0], ey = xq[1] - xp[1], len = hypot(ex, ey);
  double s = ((xv[0] - xp[0]) * ex + (xv[1] - xp[1]) * ey) / (len * len);
  /* the new vertices sit either side of v's foot on the edge, inside the edge's span, at least
     a quarter of the new length from v (shorter ones would have collapsed at once) */
  double h = fmin(new_length, 0.45 * len * fmin(s, 1 - s));
  if (!(len > 0) || !(h >= 0.25 * new_length))
    return LR_T1_INVALID;
  int nn[2];
  if (lr_mesh_take_slots(m, 2, nn))
    return LR_T1_FULL;
  int n1 = nn[0], n2 = nn[1], cells[3] = {A, B, C}, verts[3] = {v, n1, n2};
  snapshot saved;
  snap(&saved, m, cells, 3, verts, 1);
  double tx = ex / len, ty = ey / len, fx = xp[0] + s * ex, fy = xp[1] + s * ey;
  double cx = 0.5 * (xv[0] + fx), cy = 0.5 * (xv[1] + fy);
  m->x[2 * v] = cx, m->x[2 * v + 1] = cy;
  m->x[2 * n1] = cx + h * tx, m->x[2 * n1 + 1] = cy + h * ty; /* towards q (and u) */
  m->x[2 * n2] = cx - h * tx, m->x[2 * n2 + 1] = cy - h * ty; /* towards p (and w) */
  insert_at(m, A, lr_mesh_index(m, A, v), n1);     /* u, n1, v */
  insert_at(m, B, lr_mesh_index(m, B, v) + 1, n2); /* v, n2, w */
  int iq = lr_mesh_index(m, C, q);                 /* p, n2, v, n1, q */
  insert_at(m, C, iq, n1);
  insert_at(m, C, iq, v);
  insert_at(m, C, iq, n2);
  int fv[3] = {A, B, C}, f1[3] = {A, C, LR_OUT}, f2[3] = {B, C, LR_OUT};
  memcpy(m->vf + 3 * v, fv, sizeof fv);
  memcpy(m->vf + 3 * n1, f1, sizeof f1);
  memcpy(m->vf + 3 * n2, f2, sizeof f2);
  if (!still_planar(m, cells, 3, verts, 3)) {
    restore(&saved, m);
    lr_mesh_release_slot(m, n1);
    lr_mesh_release_slot(m, n2);
    return LR_T1_INVALID;
  }
  if (out) {
    out[0] = (lr_t1){LR_T1_ZIP, LR_OUT, LR_OUT, A, C, v, n1};
    out[1] = (lr_t1){LR_T1_ZIP, LR_OUT, LR_OUT, B, C, v, n2};
  }
  return LR_T1_OK;
}

lr_t1_refusal lr_topo_split(lr_mesh *m, int va, int vb, lr_t1 *out)
{
  int B = lr_mesh_edge_face(m, va, vb), C = lr_mesh_edge_face(m, vb, va);
  if (B == LR_OUT || C == LR_OUT)
    return LR_T1_INVALID; /* not a junction */
  if (third_face(m, va, B, C) != LR_OUT || third_face(m, vb, B, C) != LR_OUT)
    return LR_T1_INVALID; /* an end is not on the tissue edge */
  if (m->cn[B] < 5 || m->cn[C] < 5)
    return LR_T1_TRIANGLE;
  int cells[2] = {B, C}, verts[2] = {va, vb};
  snapshot saved;
  snap(&saved, m, cells, 2, verts, 2);
  for (int k = 0; k < 2; k++) {
    remove_at(m, cells[k], lr_mesh_index(m, cells[k], va));
    remove_at(m, cells[k], lr_mesh_index(m, cells[k], vb));
  }
  lr_mesh_release_slot(m, va);
  lr_mesh_release_slot(m, vb);
  if (!still_planar(m, cells, 2, verts, 0)) {
    restore(&saved, m);
    return LR_T1_INVALID;
  }
  if (out)
    *out = (lr_t1){LR_T1_SPLIT, B, C, LR_OUT, LR_OUT, -1, -1};
  return LR_T1_OK;
}

/* Why a -> b -> c -> a cannot close as a hole; its cells (left of each edge) in XYZ. */
static lr_t1_refusal hole_refusal(const lr_mesh *m, int a, int b, int c, int *XYZ)
{
  int X = lr_mesh_edge_face(m, a, b), Y = lr_mesh_edge_face(m, b, c), Z = lr_mesh_edge_face(m, c, a);
  XYZ[0] = X, XYZ[1] = Y, XYZ[2] = Z;
  if (X == LR_OUT || Y == LR_OUT || Z == LR_OUT || lr_mesh_edge_face(m, b, a) != LR_OUT ||
      lr_mesh_edge_face(m, c, b) != LR_OUT || lr_mesh_edge_face(m, a, c) != LR_OUT)
    return LR_T1_INVALID; /* not three tissue-edge edges */
  if (X == Y || Y == Z || Z == X)
    return LR_T1_ADJACENT;
  if (!(lr_mesh_orient(m->x + 2 * a, m->x + 2 * b, m->x + 2 * c) < 0))
    return LR_T1_INVALID; /* counter-clockwise: the outline of a three-cell tissue, not a hole */
  if (m->cn[X] < 4 || m->cn[Y] < 4 || m->cn[Z] < 4)
    return LR_T1_TRIANGLE;
  return LR_T1_OK;
}

lr_t1_refusal lr_topo_close_hole(lr_mesh *m, int a, int b, int c)
{
  int cells[3];
  lr_t1_refusal why = hole_refusal(m, a, b, c, cells);
  if (why != LR_T1_OK)
    return why;
  int X = cells[0], Y = cells[1], Z = cells[2];
  int verts[3] = {a, b, c};
  snapshot saved;
  snap(&saved, m, cells, 3, verts, 3);
  double cx = (m->x[2 * a] + m->x[2 * b] + m->x[2 * c]) / 3;
  double cy = (m->x[2 * a + 1] + m->x[2 * b + 1] + m->x[2 * c + 1]) / 3;
  remove_at(m, X, lr_mesh_index(m, X, b));    /* a_int, a, b_int */
  list(m, Y)[lr_mesh_index(m, Y, b)] = a;     /* b_int, a, c_int */
  remove_at(m, Y, lr_mesh_index(m, Y, c));
  remove_at(m, Z, lr_mesh_index(m, Z, c));    /* c_int, a, a_int */
  lr_mesh_release_slot(m, b);
  lr_mesh_release_slot(m, c);
  memcpy(m->vf + 3 * a, cells, sizeof cells);
  m->x[2 * a] = cx, m->x[2 * a + 1] = cy;
  if (!still_planar(m, cells, 3, verts, 1)) {
    restore(&saved, m);
    return LR_T1_INVALID;
  }
  return LR_T1_OK;
}

lr_t1_refusal lr_topo_sew_hole(lr_mesh *m, int a, int b, int c)
{
  int cells[3];
  lr_t1_refusal why = hole_refusal(m, a, b, c, cells);
  if (why != LR_T1_OK)
    return why;
  int X = cells[0], Y = cells[1], Z = cells[2];
  /* a's third edge, a -> p, runs between Z (before a in Z: c, a, p) and X (p, a, b) */
  int nz = m->cn[Z], p = list(m, Z)[(lr_mesh_index(m, Z, a) + 1) % nz];
  int nx = m->cn[X];
  if (list(m, X)[(lr_mesh_index(m, X, a) + nx - 1) % nx] != p)
    return LR_T1_INVALID;
  int verts[3] = {a, b, c};
  snapshot saved;
  snap(&saved, m, cells, 3, verts, 3);
  double mx = 0.5 * (m->x[2 * b] + m->x[2 * c]), my = 0.5 * (m->x[2 * b + 1] + m->x[2 * c + 1]);
  remove_at(m, X, lr_mesh_index(m, X, a)); /* p, b */
  list(m, Z)[lr_mesh_index(m, Z, c)] = b;  /* b, a, p */
  remove_at(m, Z, lr_mesh_index(m, Z, a)); /* b, p */
  remove_at(m, Y, lr_mesh_index(m, Y, c)); /* b_int, b, c_int */
  lr_mesh_release_slot(m, a);
  lr_mesh_release_slot(m, c);
  memcpy(m->vf + 3 * b, cells, sizeof cells);
  m->x[2 * b] = mx, m->x[2 * b + 1] = my;
  if (!still_planar(m, cells, 3, (int[]){b}, 1)) {
    restore(&saved, m);
    return LR_T1_INVALID;
  }
  return LR_T1_OK;
}
