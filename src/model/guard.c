/* The fold guard: moves that would make a cell non-simple or pass the tissue edge through
   itself are halved, then undone. */
#include "model/guard.h"

#include <string.h>

/* Fast test: positive area and only left turns (convex) implies simple, for a cell that was
   simple a step ago; anything else gets the full test. */
static int cell_ok(const lr_mesh *m, int c)
{
  const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
  int n = m->cn[c], convex = 1;
  double X[LR_MESH_MAXV + 2], Y[LR_MESH_MAXV + 2], a = 0;
  for (int j = 0; j < n; j++)
    X[j + 1] = m->x[2 * l[j]], Y[j + 1] = m->x[2 * l[j] + 1];
  X[0] = X[n], Y[0] = Y[n], X[n + 1] = X[1], Y[n + 1] = Y[1];
  for (int j = 1; j <= n; j++) {
    double turn = (X[j] - X[j - 1]) * (Y[j + 1] - Y[j]) - (Y[j] - Y[j - 1]) * (X[j + 1] - X[j]);
    convex &= turn > 0;
    a += X[j] * Y[j + 1] - X[j + 1] * Y[j];
  }
  if (!(a > 0))
    return 0;
  return convex || lr_mesh_cell_valid(m, c);
}

/* Queues the cells of vertex v for the next pass of the fold guard. */
static void requeue(lr_sim *s, int v, int *next, int *nnext)
{
  for (int k = 0; k < 3; k++) {
    int c = s->mesh->vf[3 * v + k];
    if (c >= 0 && !s->queued[c])
      s->queued[c] = 1, next[(*nnext)++] = c;
  }
}

int lr_guard_folds(lr_sim *s, double moved, lr_error *err)
{
  lr_mesh *m = s->mesh;
  memset(s->held, 0, (size_t)m->nv);
  memset(s->queued, 0, (size_t)m->nc);
  /* the first pass checks every cell but those convex enough, where lr_forces last took the
     margins, to stay convex after every vertex moved at most d since; later passes the cells
     whose vertices the last pass moved */
  int *list = s->guard_list, *next = s->guard_list + m->nc, nlist = 0, nnext = 0;
  double d = s->margin_moved + moved;
  for (int c = 0; c < m->nc; c++)
    if (!(s->margin[2 * c] > 4 * d * s->margin[2 * c + 1] + 4 * d * d))
      list[nlist++] = c;
  for (int pass = 0; nlist > 0 || pass == 0; pass++) { /* restores only move towards the valid old state */
    if (pass == 1000)
      return lr_error_set(err, LR_ENUM, "step %ld (t = %.4f h): the mesh could not be kept planar",
                          s->step, s->t);
    int cv, ce;
    while (lr_contact_crossing(&s->contact, m, s->x_old, &cv, &ce)) {
      /* an edge vertex went through an edge-edge: hold all three where they were */
      int vs[3] = {cv, m->e[ce].a, m->e[ce].b};
      for (int j = 0; j < 3; j++) {
        m->x[2 * vs[j]] = s->x_old[2 * vs[j]];
        m->x[2 * vs[j] + 1] = s->x_old[2 * vs[j] + 1];
        s->held[vs[j]] = 1;
        requeue(s, vs[j], next, &nnext);
      }
      if (s->active)
        s->held_moves += 3;
    }
    for (int i = 0; i < nlist; i++) {
      int c = list[i];
      if (cell_ok(m, c))
        continue;
      /* the first passes halve the move of the cell's vertices (a short step may be valid and
         lets a squeezed cell go on deforming); then they are held */
      double keep = pass < 4 ? 0.5 : 0;
      const int *l = m->cv + (size_t)c * LR_MESH_MAXV;
      for (int j = 0; j < m->cn[c]; j++) {
        int v = l[j];
        double *x = m->x + 2 * v, *x0 = s->x_old + 2 * v;
        if (x[0] != x0[0] || x[1] != x0[1]) {
          x[0] = x0[0] + keep * (x[0] - x0[0]);
          x[1] = x0[1] + keep * (x[1] - x0[1]);
          if (keep == 0)
            s->held[v] = 1, s->held_moves += s->active;
          requeue(s, v, next, &nnext);
        }
      }
    }
    int *t = list;
    list = next, next = t, nlist = nnext, nnext = 0;
    for (int i = 0; i < nlist; i++)
      s->queued[list[i]] = 0;
  }
  s->margin_moved += moved; /* held and halved moves are shorter */
  return LR_OK;
}

