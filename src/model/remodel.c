/* Topological changes of the simulated tissue: T1s in the bulk and on the tissue edge, splits,
   zips and closing holes, without flip-flops, logged as events. */
#include "model/remodel.h"

#include "mesh/meshcheck.h"
#include "model/contact.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* 1 when edge (a, b) was born in a T1 or a zip less than the cooldown ago: flipping it back
   now would be a flip-flop. A T1 records its new edge at both ends, a zip its two junctions at
   their outer ends (their inner end is shared). */
static int young(const lr_sim *s, int a, int b)
{
  double cool = s->p.t1_cooldown_h;
  return (s->remodel.partner[a] == b && s->t - s->remodel.born[a] < cool) ||
         (s->remodel.partner[b] == a && s->t - s->remodel.born[b] < cool);
}

/* A detachment opens the exterior between two cells; inside the pattern, away from its edge,
   that would be a wound in a tissue that adheres everywhere on the pattern, so it is refused
   when the edge's midpoint lies deeper than a quarter of a cell length inside the pattern
   (unless the edge has collapsed: where the tissue edge has receded from the pattern's, such
   an edge's corner would stall the steps, the fold guard holding it at every step). */
static int wound(const lr_sim *s, int left, int a, int b)
{
  const lr_mesh *m = s->mesh;
  int right, pa, pb;
  lr_topo_faces(m, left, a, b, &right, &pa, &pb);
  if (pa != LR_OUT && pb != LR_OUT)
    return 0;
  double mx = 0.5 * (m->x[2 * a] + m->x[2 * b]), my = 0.5 * (m->x[2 * a + 1] + m->x[2 * b + 1]), gx, gy;
  if (lr_pattern_shared(&s->pattern, m->ring[left], mx, my))
    return 0; /* the other tissue's side of the contact */
  double d = lr_pattern_distance(&s->pattern, m->ring[left], mx, my, &gx, &gy);
  return d < -0.25 * sqrt(s->p.cell_area_um2);
}

/* Records the edge a T1 made. */
static void birth(lr_sim *s, const lr_t1 *t1)
{
  if (t1->va < 0)
    return; /* a split makes no edge */
  s->remodel.partner[t1->va] = t1->vb, s->remodel.partner[t1->vb] = t1->va;
  s->remodel.born[t1->va] = s->remodel.born[t1->vb] = s->t;
}

static int log_event(lr_sim *s, const lr_t1 *t1)
{
  if (s->remodel.nevents == s->remodel.cap_events) {
    int cap = s->remodel.cap_events ? 2 * s->remodel.cap_events : 256;
    lr_event *e = realloc(s->remodel.events, (size_t)cap * sizeof *e);
    if (!e)
      return LR_ENOMEM;
    s->remodel.events = e;
    s->remodel.cap_events = cap;
  }
  lr_event *e = &s->remodel.events[s->remodel.nevents++];
  e->t = s->t;
  e->kind = t1->kind;
  int cells[4] = {t1->lost_a, t1->lost_b, t1->gained_a, t1->gained_b};
  e->lost_a = cells[0], e->lost_b = cells[1], e->gained_a = cells[2], e->gained_b = cells[3];
  for (int k = 0; k < 4; k++) {
    if (cells[k] == LR_OUT)
      e->center[2 * k] = e->center[2 * k + 1] = NAN;
    else
      lr_mesh_center(s->mesh, cells[k], &e->center[2 * k], &e->center[2 * k + 1]);
  }
  return LR_OK;
}

static int touched_any(const lr_sim *s, const int *cells, int n)
{
  for (int k = 0; k < n; k++)
    if (cells[k] != LR_OUT && s->remodel.touched[cells[k]])
      return 1;
  return 0;
}

/* Marks the cells (LR_OUT skipped) changed this step. */
static void touch(lr_sim *s, const int *cells, int n)
{
  for (int k = 0; k < n; k++)
    if (cells[k] != LR_OUT)
      s->remodel.touched[cells[k]] = 1;
}

/* Records a change made this step: its cells changed, the edge it made (for the cooldown), and
   after t = 0 its count and its event. */
static int record(lr_sim *s, const int faces[4], const lr_t1 *t1)
{
  touch(s, faces, 4);
  birth(s, t1);
  if (!s->active)
    return LR_OK;
  s->count.n_t1[t1->kind]++;
  return log_event(s, t1);
}

/* 1 when v, touching the tissue-edge edge a -> b, is a's or b's neighbour along the tissue
   edge (it runs v -> a -> b or a -> b -> v) more than `side` away from it: a narrow notch of
   exterior between two cells whose sides touch at its mouth. (A short edge v -> a, which also
   brings v near a -> b, is the T1 pass's.) */
static int notch(const lr_mesh *m, int v, int a, int b, double side)
{
  const double *xv = m->x + 2 * v, *xa = m->x + 2 * a, *xb = m->x + 2 * b;
  if (lr_mesh_edge_face(m, a, v) == LR_OUT && lr_mesh_edge_face(m, v, a) != LR_OUT)
    return hypot(xa[0] - xv[0], xa[1] - xv[1]) > side;
  if (lr_mesh_edge_face(m, v, b) == LR_OUT && lr_mesh_edge_face(m, b, v) != LR_OUT)
    return hypot(xb[0] - xv[0], xb[1] - xv[1]) > side;
  return 0;
}

/* A notch whose sides touch closes: its side a -> b flips (a join: its cell leaves the tissue
   edge, the cells at its ends meet), where a zip cannot (the cell at the notch's tip already
   touches the far side's cell) and contact alone would leave the two sides pressed together,
   the fold guard holding them in place at every step. */
static int close_notch(lr_sim *s, int left, int a, int b, int *changed)
{
  lr_mesh *m = s->mesh;
  int right, pa, pb;
  lr_topo_faces(m, left, a, b, &right, &pa, &pb);
  int faces[4] = {left, right, pa, pb};
  lr_t1 t1;
  if (touched_any(s, faces, 4))
    return LR_OK;
  lr_t1_refusal why = lr_topo_t1(m, a, b, s->p.t1_length_um * s->p.t1_new_factor, &t1);
  if (why != LR_T1_OK) {
    s->count.refused_t1++, s->count.refused_by[why]++;
    return LR_OK;
  }
  *changed = 1;
  return record(s, faces, &t1);
}

/* Two parts of the tissue edge that meet (an edge vertex within the contact range of an
   edge-edge, on its exterior side) zip together: the tissue adheres wherever it touches. The
   candidates are the contact pairs found before the move; skipped after a T1 changed the edge
   list this step. */
static int do_zips(lr_sim *s, int *changed)
{
  lr_mesh *m = s->mesh;
  const lr_contact *c = &s->contact;
  double reach = s->p.contact_range_um, h = s->p.t1_length_um * s->p.t1_new_factor;
  for (int i = 0; i < c->npairs; i++) {
    const int *pair = c->pairs + 3 * i;
    int v = pair[0], a = pair[1], b = pair[2];
    if (!lr_mesh_vertex_on_edge(m, v))
      continue;
    double t, dx, dy;
    if (lr_contact_point_segment(m->x + 2 * v, m->x + 2 * a, m->x + 2 * b, &t, &dx, &dy) >= reach)
      continue;
    int left = lr_mesh_edge_face(m, a, b); /* a -> b is still an edge-edge: no zip changed it */
    if (left < 0 || lr_mesh_edge_face(m, b, a) != LR_OUT)
      continue;
    if (m->rings_apart && m->ring[left] != lr_mesh_vertex_ring(m, v))
      continue; /* separate tissues (concentric rings, the double ring's two) touch without adhering */
    int cells[4] = {m->vf[3 * v], m->vf[3 * v + 1], m->vf[3 * v + 2], left};
    if (touched_any(s, cells, 4))
      continue;
    lr_t1 z[2];
    lr_t1_refusal why = lr_topo_zip(m, v, a, b, h, z);
    if (why == LR_T1_ADJACENT && notch(m, v, a, b, 2 * h)) {
      if (close_notch(s, left, a, b, changed))
        return LR_ENOMEM;
      continue;
    }
    if (why == LR_T1_FULL && s->active) /* no spare vertex slot, or a cell would be too long */
      s->count.refused_t1++, s->count.refused_by[LR_T1_FULL]++;
    if (why != LR_T1_OK)
      continue;
    touch(s, cells, 4);
    for (int k = 0; k < 2; k++) /* the junctions (v, n1) and (v, n2) */
      s->remodel.partner[z[k].vb] = v, s->remodel.born[z[k].vb] = s->t;
    if (s->active) {
      s->count.n_t1[LR_T1_ZIP]++;
      if (log_event(s, &z[0]) || log_event(s, &z[1]))
        return LR_ENOMEM;
    }
    *changed = 1;
  }
  return LR_OK;
}

/* A hole of three edges (exterior enclosed by three cells, left by a zip or at the double
   ring's notch) closes into one vertex when its perimeter is below six new-edge lengths, or
   when one of its edges has collapsed below a quarter of the T1 length: that edge's T1 is
   refused (its end cells already touch, at the hole's third corner), so without the closing
   it shrinks to a point and its corner stalls the steps (a v_a = 41 um/h double ring: 1.3e6
   held moves in 48 h, none with it). A longer one whose sides touch, a crack along which the
   two sides slide (at the double ring's contact), is sewn shut instead: contact would hold it
   open, and the fold guard its corners, until the tissue around it jams. Counts the three-edge
   holes it saw. */
static void close_holes(lr_sim *s, int *changed)
{
  lr_mesh *m = s->mesh;
  s->remodel.holes_seen = 0;
  /* the tissue edge only: edge_next[a] = b for every edge a -> b with the exterior on its right
     (-1 elsewhere, restored at the end); `start` lists the a's */
  int *start = s->remodel.edge_start, nstart = 0;
  for (int k = 0; k < m->ne; k++)
    if (m->e[k].right == LR_OUT)
      s->remodel.edge_next[m->e[k].a] = m->e[k].b, start[nstart++] = m->e[k].a;
  double most = 6 * s->p.t1_length_um * s->p.t1_new_factor, collapsed = 0.25 * s->p.t1_length_um;
  for (int i = 0; i < nstart; i++) {
    int a = start[i], b = s->remodel.edge_next[a], c = b >= 0 ? s->remodel.edge_next[b] : -1;
    if (c < 0 || s->remodel.edge_next[c] != a || a > b || a > c)
      continue; /* not a three-edge loop, or not its smallest vertex */
    s->remodel.holes_seen++;
    const double *xa = m->x + 2 * a, *xb = m->x + 2 * b, *xc = m->x + 2 * c;
    double ab = hypot(xb[0] - xa[0], xb[1] - xa[1]), bc = hypot(xc[0] - xb[0], xc[1] - xb[1]);
    double ca = hypot(xa[0] - xc[0], xa[1] - xc[1]);
    int cells[3] = {lr_mesh_edge_face(m, a, b), lr_mesh_edge_face(m, b, c), lr_mesh_edge_face(m, c, a)};
    if (touched_any(s, cells, 3))
      continue;
    if (ab + bc + ca >= most && fmin(ab, fmin(bc, ca)) >= collapsed) {
      /* a long hole whose sides touch (narrower than the contact range across its longest
         side): a crack that contact holds open, its sides sliding along each other */
      double area = 0.5 * fabs(lr_mesh_orient(xa, xb, xc)), longest = fmax(ab, fmax(bc, ca));
      if (!(2 * area / longest < s->p.contact_range_um))
        continue;
      int apex = bc <= ab && bc <= ca ? a : ca <= ab ? b : c; /* opposite the shortest edge */
      int next = s->remodel.edge_next[apex], last = s->remodel.edge_next[next];
      if (lr_topo_sew_hole(m, apex, next, last) != LR_T1_OK)
        continue;
    } else if (lr_topo_close_hole(m, a, b, c) != LR_T1_OK)
      continue;
    touch(s, cells, 3);
    s->remodel.edge_next[a] = s->remodel.edge_next[b] = s->remodel.edge_next[c] = -1;
    s->count.holes_closed++;
    *changed = 1;
  }
  for (int i = 0; i < nstart; i++)
    s->remodel.edge_next[start[i]] = -1;
}

int lr_remodel(lr_sim *s, double moved)
{
  lr_mesh *m = s->mesh;
  double l1 = s->p.t1_length_um, l2 = l1 * l1, ln2 = l2 * s->p.t1_new_factor * s->p.t1_new_factor;
  /* an edge this long before the move (the force pass's lengths) cannot have come below the
     T1 length (three new-edge lengths next to a held vertex) in a move of `moved` per vertex */
  double long_held = 3 * l1 * s->p.t1_new_factor + 2 * moved, long_free = l1 + 2 * moved;
  int changed = 0, edge_changed = 0;
  memset(s->remodel.touched, 0, (size_t)m->nc);
  for (int k = 0; k < m->ne; k++) {
    double before = s->fw.edge_len[k];
    if (before > long_held)
      continue;
    const lr_edge e = m->e[k];
    /* an edge the fold guard holds cannot shrink further (a needle-shaped corner that would
       fold): it flips from three new-edge lengths; a young edge flips back only when it has
       collapsed (below a quarter of the T1 length): that flip did not take */
    int held = s->guard.held[e.a] || s->guard.held[e.b];
    if (!held && before > long_free)
      continue;
    if (lr_mesh_vertex_free(m, e.a) || lr_mesh_vertex_free(m, e.b))
      continue; /* removed by a split earlier in this pass */
    const double *a = m->x + 2 * e.a, *b = m->x + 2 * e.b;
    double dx = b[0] - a[0], dy = b[1] - a[1];
    double len2 = dx * dx + dy * dy;
    if (len2 >= (held ? 9 * ln2 : l2) || (young(s, e.a, e.b) && len2 >= l2 / 16))
      continue;
    int right, pa, pb;
    lr_topo_faces(m, e.left, e.a, e.b, &right, &pa, &pb);
    int faces[4] = {e.left, right, pa, pb};
    if (touched_any(s, faces, 4))
      continue;
    if (len2 >= l2 / 16 && wound(s, e.left, e.a, e.b)) { /* a collapsed edge detaches: held, it stalls */
      s->count.refused_t1++;
      s->count.refused_by[0]++;
      continue;
    }
    lr_t1 t1;
    lr_t1_refusal why = lr_topo_t1(m, e.a, e.b, l1 * s->p.t1_new_factor, &t1);
    if (why == LR_T1_SPLITS_TISSUE) /* a junction between two parts of the edge: cut it */
      why = lr_topo_split(m, e.a, e.b, &t1);
    if (why != LR_T1_OK) {
      s->count.refused_t1++;
      s->count.refused_by[why]++;
      continue;
    }
    changed = 1;
    edge_changed |= t1.kind != LR_T1_BULK;
    if (record(s, faces, &t1))
      return LR_ENOMEM;
  }
  if (!changed) {
    if (do_zips(s, &changed))
      return LR_ENOMEM;
    edge_changed |= changed; /* a zip */
  }
  if (changed && lr_mesh_update_cells(m, s->remodel.touched))
    return LR_ENOMEM;
  int closed = 0;
  if (edge_changed || s->remodel.holes_seen) /* only a change of the tissue edge makes a new hole */
    close_holes(s, &closed);
  s->contact.stale |= edge_changed | closed; /* the tissue edge changed (a bulk T1 keeps it) */
  s->wet.stale |= changed | closed;     /* and the wet solve's preconditioner blocks */
  s->fw.stale |= edge_changed | closed; /* and the confinement's list of edge vertices */
  if (closed && lr_mesh_update_cells(m, s->remodel.touched))
    return LR_ENOMEM;
  if (changed | closed) {
    lr_forces_friction_weights_update(m, s->remodel.touched, s->w);
    for (int c = 0; c < m->nc; c++) /* a changed cell's margin no longer holds */
      if (s->remodel.touched[c])
        s->guard.margin[c] = -INFINITY, lr_outline_changed(&s->outline, c);
  }
  return LR_OK;
}

