/* Helpers of the model tests: the former WT set, a simulation of it on a geometry, and a shaken
   mesh (every vertex moved, some out of the pattern, so that every energy term acts). */
#ifndef LR_SIMTEST_H
#define LR_SIMTEST_H

#include "model/sim.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <stdio.h>

/* The WT set the model tests were written with, before the cells of 300 um^2 on 30 um bands:
   cells of 50 um^2 on the paper's 10 um bands (many cells, every kind of edge), eta 6. */
__attribute__((unused)) static void former_wt(lr_params *p)
{
  p->r_in_um = 90, p->neck_fillet_um = 5, p->cell_area_um2 = 50, p->shape_index = 3.9;
  p->k_area = 3, p->k_perimeter = 10, p->eta = 6;
}

__attribute__((unused)) static lr_sim *make(lr_geometry g, double r_in, double r_out, unsigned long seed, double eta)
{
  lr_params p;
  lr_params_default(&p);
  former_wt(&p);
  p.geometry = g, p.r_in_um = r_in, p.r_out_um = r_out, p.eta = eta;
  lr_error err;
  lr_sim *s = lr_sim_alloc(&p, seed, &err);
  if (!s)
    printf("# %s\n", err.msg);
  return s;
}

/* Perturbs every vertex, some out of the pattern, so that every energy term acts. */
__attribute__((unused)) static void shake(lr_sim *s, double amp)
{
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 3);
  for (int i = 0; i < 2 * s->mesh->nv; i++)
    s->mesh->x[i] += gsl_ran_flat(r, -amp, amp);
  gsl_rng_free(r);
}

#endif
