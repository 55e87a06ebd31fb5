/* Forces against central differences of their energy, the check every energy term's test makes. */
#ifndef LR_TEST_GRADIENT_H
#define LR_TEST_GRADIENT_H

#include "mesh/mesh.h"

#include <math.h>
#include <stdlib.h>

/* The energy of m as it stands (an energy term's, with its parameters in arg); scratch holds
   2 nv doubles for forces the term computes on the way. */
typedef double lr_test_energy(lr_mesh *m, void *arg, double *scratch);

/* The largest of |fd - f_i| / (|fd| + 1) over the coordinates of m's vertices (free slots left
   out), fd = -(E(x_i + h) - E(x_i - h)) / (2 h); m is left as it was. */
__attribute__((unused)) static double worst_gradient_error(lr_mesh *m, const double *f, double h, lr_test_energy *energy,
                                                           void *arg)
{
  double worst = 0, *scratch = calloc((size_t)m->nv * 2, sizeof *scratch);
  for (int i = 0; i < 2 * m->nv; i++) {
    if (lr_mesh_vertex_free(m, i / 2))
      continue;
    double x = m->x[i];
    m->x[i] = x + h;
    double ep = energy(m, arg, scratch);
    m->x[i] = x - h;
    double em = energy(m, arg, scratch);
    m->x[i] = x;
    double fd = -(ep - em) / (2 * h), err = fabs(fd - f[i]) / (fabs(fd) + 1);
    worst = err > worst ? err : worst;
  }
  free(scratch);
  return worst;
}

#endif
