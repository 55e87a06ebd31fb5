/* Synthetic single-ring data from the V1 law. */
#include "fit/synth.h"

#include "fit/ringlaw.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <math.h>

int lr_synth_v1(double va, double mua, const double *radii, size_t nr, size_t per_radius,
                double noise_sd, unsigned long seed, double *r_out, double *v_out, lr_error *err)
{
  if (!(va > 0) || !(mua > 0))
    return lr_error_set(err, LR_EINVAL, "v_a and mu_a must be > 0 (got %g, %g)", va, mua);
  if (!(noise_sd >= 0) || !isfinite(noise_sd))
    return lr_error_set(err, LR_EINVAL, "noise sd must be >= 0 (got %g)", noise_sd);
  for (size_t i = 0; i < nr; i++)
    if (!(radii[i] > 0) || !isfinite(radii[i]))
      return lr_error_set(err, LR_EINVAL, "radius %g is not > 0", radii[i]);
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (!rng)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  gsl_rng_set(rng, seed);
  size_t k = 0;
  for (size_t i = 0; i < nr; i++)
    for (size_t j = 0; j < per_radius; j++, k++) {
      r_out[k] = radii[i];
      v_out[k] = lr_ringlaw_v1(radii[i], va, mua, NULL) +
                 (noise_sd > 0 ? gsl_ran_gaussian_ziggurat(rng, noise_sd) : 0);
    }
  gsl_rng_free(rng);
  return LR_OK;
}
