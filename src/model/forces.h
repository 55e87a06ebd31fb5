/* Mechanical energy of the vertex model and its forces (minus the gradient), plus the active
   polar traction. E = sum_J K_A/2 (A_J - A0_J)^2 + K_P/2 (P_J - P0)^2 (paper, "Model
   definition") + sum over tissue-edge edges Lambda l + confinement, d the signed distance to the
   pattern's edge: K_c/2 max(0, d)^2, + the short-edge term k/2 max(0, l_short - l)^2 over all
   edges (off by default, k = 0; l_short is half the T1 length: edges flip before they reach
   it, but one whose T1 is refused could otherwise shrink to a point). */
#ifndef LR_FORCES_H
#define LR_FORCES_H

#include "mesh/mesh.h"
#include "mesh/pattern.h"

typedef struct {
  const lr_pattern *pattern;
  const double *a0; /* preferred area of each cell */
  double p0;        /* preferred perimeter */
  double k_area, k_perimeter, edge_tension, k_confine;
  double k_spread; /* E = k_spread/2 d^2 for a tissue-edge vertex at depth d inside the pattern */
  double k_short, l_short; /* E = k_short/2 (l_short - l)^2 for an edge shorter than l_short */
} lr_mechanics;

/* Total energy. */
double lr_forces_energy(const lr_mesh *m, const lr_mechanics *k);

/* Per-cell and per-edge results of the last force evaluation, kept for the wet solve (edge
   units), the T1 pass (edge lengths) and the blow-up check (areas); grown as the mesh needs. */
typedef struct {
  int cap_c, cap_e;
  double *shape;    /* 2 (nc + 1): area and perimeter of each cell (+ 1: the exterior's slot,
                       scratch) */
  double *coef;     /* 4 (nc + 1): K_A (A - A0) / 2, K_P (P - P0), and the traction F_a p_J / n_J;
                       the exterior's: 0, the tissue edge's line tension, 0, 0 */
  double *edge_u;   /* 2 ne unit vectors of the edges, a -> b */
  double *edge_len; /* ne edge lengths */
  double *edge_pull; /* ne tensions along the edges: the two cells' K_P (P - P0) (the tissue
                        edge's line tension for the exterior), less the short-edge push */
  /* the confinement's vertices as (vertex, ring) pairs: the n_edge tissue-edge ones, then the
     bulk ones up to n_listed; rebuilt when stale (set by whoever changes which vertices are on
     the tissue edge or free) or when another mesh is passed. A bulk T1 may change a vertex's
     first cell and so its ring, but only on the double ring, whose distance does not depend
     on the ring it tries first. */
  int *confined, n_edge, n_listed, cap_v, stale;
  double *confine_term; /* 3 per listed vertex: the confinement's stiffness k (0: no force) and
                           the distance's gradient g at the vertex (its Hessian k g g^T) */
  const lr_mesh *listed;
  double shares[LR_MESH_MAXV + 1], shares_of; /* F_a / n for the vertex counts n, of the
                                                  F_a in shares_of */
} lr_force_work;

void lr_force_work_free(lr_force_work *w);

/* Writes -grad E to f (2 nv), the areas and perimeters, the edge units to w, plus, unless pol is
   NULL, the active forces: cell J pulls with F_a p_J, p_J = (cos th_J, sin th_J) given in pol
   (2 nc), shared equally among its n_J vertices (F_a / n_J each). The edges of m->e must be
   current, and w->stale set since the tissue edge or the unused slots last changed (a work
   first used, or used with another mesh, is built afresh). Returns 0 or LR_ENOMEM. */
int lr_forces_compute(const lr_mesh *m, const lr_mechanics *k, lr_force_work *w, double *f,
              const double *pol, double f_a);

/* Friction weight of each vertex, w_i = sum_{J ni i} 1 / n_J: a cell's friction xi is shared
   among its vertices like its traction, so a uniformly polarised free tissue moves at exactly
   v_a = F_a / xi. */
void lr_forces_friction_weights(const lr_mesh *m, double *w);

/* The same for the vertices of the cells marked in changed (nc flags) after a topological
   change: a vertex that left or joined a cell is a vertex of a changed cell; a freed slot keeps
   a positive weight and feels no force. */
void lr_forces_friction_weights_update(const lr_mesh *m, const char *changed, double *w);

#endif
