/* The linearly implicit step (backward Euler linearised about the positions): (A + dt H) v = F(x),
   x += dt v, with H the stiff parts of the energy's Hessian, positive semi-definite: the
   Gauss-Newton parts K_A grad A_J grad A_J^T and K_P grad P_J grad P_J^T of each cell J, and
   k grad d grad d^T of each vertex-edge pair within reach, of a cell's outline (model/outline)
   and of the tissue edge's contact (model/contact); and the tension's curvature across each
   edge, T/l n n^T on x_a - x_b (the Hessian of the length l is (I - t t^T) / l; T the edge's
   pull, lr_force_work's edge_pull, where positive): a short edge under tension is the stiffest
   mode the other terms leave; and the confinement's and spreading's k grad d grad d^T at each
   vertex they act on (rate k / (xi w) on the tissue edge, the stiffest mode the others leave).
   A mode of H alone is multiplied by 1 / (1 + dt lambda) a step, stable at any dt, where
   explicit Euler's 1 - dt lambda needs dt lambda < 2; the rest of the Hessian (the curvatures
   K_A (A - A0) grad grad A, the pairs', the pattern edge's and a compressed edge's) stays
   explicit. */
#ifndef LR_IMPLICIT_H
#define LR_IMPLICIT_H

#include "mesh/mesh.h"
#include "model/contact.h"
#include "model/dissipation.h"
#include "model/forces.h"
#include "model/outline.h"

/* Fills h with dt H at the mesh's positions; fw holds the forces at them (the edges' lengths and
   pulls, the confinement's terms; NULL: neither), o is the outline and contact the tissue edge's
   contact after their forces at them (the clearances say which cells have pairs, the list which
   pairs to look at), or NULL. Returns 0 or LR_ENOMEM. */
int lr_implicit_terms(lr_rank1 *h, const lr_mesh *m, const lr_force_work *fw, const lr_outline *o,
                      const lr_contact *contact, double k_area, double k_perimeter, double dt);

#endif
