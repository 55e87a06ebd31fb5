/* The relaxation rate of the stiffest elastic mode, which bounds explicit Euler's time step:
   a mode of rate lambda is multiplied by 1 - lambda dt per step, stable for dt lambda < 2. */
#ifndef LR_STIFFNESS_H
#define LR_STIFFNESS_H

#include "model/sim.h"

#define LR_EULER_LIMIT 2.0 /* explicit Euler is stable while dt lambda stays below this */

/* The largest lambda of H u = lambda A u at the current positions: H the Hessian of the passive
   energy (area, perimeter, line tension, confinement, contact), A the dissipation matrix (xi W
   dry; xi W + eta sum_edges t t^T over the edge differences, wet). Power iteration on A^-1 H,
   H u from central differences of the forces, lambda the Rayleigh quotient u.Hu / u.Au (a lower
   bound that converges from below); with semi_implicit, A also holds the step's dt H
   (model/implicit), and lambda of A^-1 H bounds the linearly implicit step the same way (a mode
   that H holds gives dt lambda < 1 at any dt); when a negative rate dominates (a fluid tissue, P < P0),
   again on A^-1 H shifted by it. The positions are put back bit for bit and the
   simulation's own work (contact list, force and wet-solve state) is not touched, so a run
   that calls it keeps its bits. Puts lambda (1/h) in *rate; LR_ENOMEM when out of memory. */
int lr_stiffness_rate(lr_sim *s, int iterations, double *rate, lr_error *err);

#endif
