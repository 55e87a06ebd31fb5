/* Synthetic single-ring data from the V1 law with Gaussian noise: for tests, and for planning
   experiments (which radii pin mu_a down?). */
#ifndef LR_SYNTH_H
#define LR_SYNTH_H

#include "base/error.h"

#include <stddef.h>

/* Writes nr * per_radius points (r, V1(r) + N(0, noise_sd^2)) to r_out, v_out, radius by
   radius, from a GSL mt19937 generator seeded with seed (same seed, same bits). */
int lr_synth_v1(double va, double mua, const double *radii, size_t nr, size_t per_radius,
                double noise_sd, unsigned long seed, double *r_out, double *v_out, lr_error *err);

#endif
