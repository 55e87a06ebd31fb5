/* T1 transitions on the vertex mesh, bulk and tissue edge, with validity checks and rollback. */
#include "mesh/topo.h"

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

  /* save what changes, for a rollback */
  int faces[4] = {left, right, pa, pb}, saved_n[4], saved[4][LR_MESH_MAXV];
  for (int f = 0; f < 4; f++)
    if (faces[f] != LR_OUT) {
      saved_n[f] = m->cn[faces[f]];
      memcpy(saved[f], list(m, faces[f]), sizeof saved[f]);
    }
  int saved_vf[6];
  memcpy(saved_vf, m->vf + 3 * va, 3 * sizeof(int));
  memcpy(saved_vf + 3, m->vf + 3 * vb, 3 * sizeof(int));
  double *xa = m->x + 2 * va, *xb = m->x + 2 * vb, saved_x[4] = {xa[0], xa[1], xb[0], xb[1]};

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

  /* new edge: perpendicular about the midpoint, va on the left cell's side */
  double mx = 0.5 * (xa[0] + xb[0]), my = 0.5 * (xa[1] + xb[1]);
  double ex = xb[0] - xa[0], ey = xb[1] - xa[1], len = hypot(ex, ey);
  if (len == 0)
    ex = 1, ey = 0, len = 1;
  double nx = -ey / len, ny = ex / len, h = 0.5 * new_length;
  xa[0] = mx + h * nx, xa[1] = my + h * ny;
  xb[0] = mx - h * nx, xb[1] = my - h * ny;

  int ok = 1;
  for (int f = 0; f < 4; f++)
    if (faces[f] != LR_OUT && !lr_mesh_cell_valid(m, faces[f]))
      ok = 0;
  /* on the tissue edge the moved vertices face the exterior, where another part of the tissue
     may lie close (the notches of a double ring): they must not land inside a cell */
  if (ok && (right == LR_OUT || pa == LR_OUT || pb == LR_OUT)) {
    ok = lr_mesh_point_owner(m, xa, va) < 0 && lr_mesh_point_owner(m, xb, vb) < 0;
    for (int f = 0; f < 4 && ok; f++)
      if (faces[f] != LR_OUT && lr_mesh_cell_covers(m, faces[f]) >= 0)
        ok = 0;
  }
  if (!ok) {
    for (int f = 0; f < 4; f++)
      if (faces[f] != LR_OUT) {
        m->cn[faces[f]] = saved_n[f];
        memcpy(list(m, faces[f]), saved[f], sizeof saved[f]);
      }
    memcpy(m->vf + 3 * va, saved_vf, 3 * sizeof(int));
    memcpy(m->vf + 3 * vb, saved_vf + 3, 3 * sizeof(int));
    xa[0] = saved_x[0], xa[1] = saved_x[1], xb[0] = saved_x[2], xb[1] = saved_x[3];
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
