/* Contact of tissue-edge vertices: the self-avoidance force and the zips it prepares. */
#include "simtest.h"

#include "gradient.h"
#include "meshes.h"
#include "tap.h"

/* Two hexagonal patches pushed to within a fraction of the contact range of each other. */
static lr_mesh *touching_patches(void)
{
  lr_mesh *m = two_patches_apart(0.2);
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(r, 11);
  for (int i = 0; i < 2 * m->nv; i++)
    m->x[i] += gsl_ran_flat(r, -0.1, 0.1);
  gsl_rng_free(r);
  return m;
}

static double contact_energy(lr_mesh *m, void *c, double *scratch)
{
  double e;
  lr_contact_forces(c, m, scratch, &e);
  return e;
}

/* Self-avoidance: forces are -grad of the returned energy K/2 (delta - d)^2, and the Verlet list
   gives the forces of a fresh search after moves below half its skin. */
static void test_contact(void)
{
  lr_mesh *m = touching_patches();
  lr_contact c = {.delta = 0.5, .k = 200, .max_move = 0.25, .skin = 0};
  size_t n2 = (size_t)m->nv * 2;
  double *f = calloc(n2, sizeof *f), *g = calloc(n2, sizeof *g), e;
  lr_contact_forces(&c, m, f, &e);
  printf("# contact energy %g over %d candidate pairs\n", e, c.npairs);
  tap_ok(e > 1 && c.npairs > 10, "the patches touch: contact energy and candidate pairs");
  tap_close(worst_gradient_error(m, f, 1e-6, contact_energy, &c), 0, 1e-6,
            "contact forces = -grad E by central differences");
  lr_contact v = {.delta = 0.5, .k = 200, .max_move = 0.25, .skin = 0.5};
  memset(f, 0, n2 * sizeof *f);
  lr_contact_forces(&v, m, f, NULL); /* builds the list */
  gsl_rng *r = gsl_rng_alloc(gsl_rng_mt19937);
  double diff = 0;
  for (int round = 0; round < 20; round++) {
    for (size_t i = 0; i < n2; i++) /* drifts of at most 20 * 0.012 = 0.24 < skin / 2 */
      m->x[i] += gsl_ran_flat(r, -0.012, 0.012) / sqrt(2);
    memset(f, 0, n2 * sizeof *f), memset(g, 0, n2 * sizeof *g);
    lr_contact_forces(&v, m, f, NULL);
    lr_contact_forces(&c, m, g, NULL);
    for (size_t i = 0; i < n2; i++)
      diff = fmax(diff, fabs(f[i] - g[i]));
  }
  tap_ok(v.builds == 1, "the Verlet list is not rebuilt while every vertex stays within half its skin");
  tap_close(diff, 0, 1e-12, "and gives the forces of a fresh search");
  v.stale = 1;
  lr_contact_forces(&v, m, f, NULL);
  tap_ok(v.builds == 2, "a topological change (stale) rebuilds it");
  gsl_rng_free(r);
  lr_contact_free(&c), lr_contact_free(&v);
  free(f), free(g);
  lr_mesh_free(m);
}

int main(void)
{
  test_contact();
  return tap_done();
}
