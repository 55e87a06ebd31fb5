/* The stiffest mode's relaxation rate by power iteration. */
#include "model/stiffness.h"

#include "model/implicit.h"

#include <gsl/gsl_rng.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  lr_sim *s;
  lr_force_work fw;
  lr_contact contact; /* its own, rebuilt at every call: the run's Verlet list is not touched */
  lr_outline outline; /* its own, checking every cell: the run's clearances are not touched */
  const double *x;    /* the positions */
  lr_rank1 stiff;     /* the implicit step's terms at the positions (semi_implicit), else empty */
} probe;

/* Passive forces at x + h u (no traction: it does not depend on the positions). */
static int forces_at(probe *p, double h, const double *u, double *f)
{
  lr_mesh *m = p->s->mesh;
  for (int i = 0; i < 2 * m->nv; i++)
    m->x[i] = p->x[i] + h * u[i];
  lr_mechanics k = lr_sim_mechanics(p->s);
  if (lr_forces_compute(m, &k, &p->fw, f, NULL, 0))
    return LR_ENOMEM;
  if (lr_contact_forces(&p->contact, m, f, NULL))
    return LR_ENOMEM;
  return lr_outline_forces(&p->outline, m, f, NULL);
}

/* u . A u in *out (A with the implicit step's dt H); scratch holds 2 nv. */
static int dissipation(const lr_sim *s, const lr_rank1 *stiff, const double *t, const double *u, double *scratch,
                       double *out)
{
  const lr_mesh *m = s->mesh;
  double cells = 0;
  if (s->p.eta_cell > 0 && lr_dissipation_cell_force(m, s->p.eta_cell, u, scratch, &cells))
    return LR_ENOMEM;
  *out = lr_dissipation_quadratic(m, t, s->w, s->p.xi, s->p.eta, stiff, u, scratch) + cells;
  return LR_OK;
}

/* Power iteration on A^-1 H + shift I from a fixed random start; the Rayleigh quotient of the
   last vector in *lambda (NaN when the start has no free vertex). work: u, hu, fm (2 nv each). */
static int power(probe *p, lr_wet_solver *ws, const double *t, double shift, int iterations,
                 double *u, double *hu, double *fm, double *lambda_out)
{
  lr_sim *s = p->s;
  const lr_mesh *m = s->mesh;
  size_t n2 = 2 * (size_t)m->nv;
  double h = 1e-6, lambda = NAN; /* um, against lengths of ~10 um: truncation and round-off ~1e-10 */
  gsl_rng *rng = gsl_rng_alloc(gsl_rng_mt19937);
  if (!rng)
    return LR_ENOMEM;
  gsl_rng_set(rng, 1);
  for (size_t i = 0; i < n2; i++)
    u[i] = lr_mesh_vertex_free(m, (int)(i / 2)) ? 0 : gsl_rng_uniform(rng) - 0.5;
  gsl_rng_free(rng);
  for (int it = 0; it < iterations; it++) {
    double uu = 0;
    for (size_t i = 0; i < n2; i++)
      uu += u[i] * u[i];
    if (!(uu > 0))
      break;
    for (size_t i = 0; i < n2; i++)
      u[i] /= sqrt(uu);
    if (forces_at(p, h, u, hu) || forces_at(p, -h, u, fm))
      return LR_ENOMEM;
    double uhu = 0;
    for (size_t i = 0; i < n2; i++)
      hu[i] = -(hu[i] - fm[i]) / (2 * h), uhu += u[i] * hu[i];
    double uau;
    if (dissipation(s, &p->stiff, t, u, fm, &uau))
      return LR_ENOMEM;
    lambda = uhu / uau;
    memcpy(fm, u, n2 * sizeof *u); /* u <- A^-1 H u + shift u */
    if (s->p.eta > 0 || s->p.eta_cell > 0 || !lr_rank1_empty(&p->stiff)) {
      memset(u, 0, n2 * sizeof *u);
      ws->stale = 1;
      if (lr_dissipation_velocity_wet(ws, m, t, s->w, s->p.xi, s->p.eta, s->p.eta_cell, &p->stiff, hu, 1e-10, u) ==
          LR_ENOMEM)
        return LR_ENOMEM;
    } else
      lr_dissipation_velocity_dry(m, s->w, s->p.xi, hu, u);
    for (size_t i = 0; shift > 0 && i < n2; i++)
      u[i] += shift * fm[i];
  }
  *lambda_out = lambda;
  return LR_OK;
}

int lr_stiffness_rate(lr_sim *s, int iterations, double *rate, lr_error *err)
{
  lr_mesh *m = s->mesh;
  size_t n2 = 2 * (size_t)m->nv;
  double *x = malloc(n2 * sizeof *x), *u = malloc(n2 * sizeof *u), *hu = malloc(n2 * sizeof *hu);
  double *fm = malloc(n2 * sizeof *fm), *t = malloc(2 * (size_t)m->ne * sizeof *t), lambda = NAN;
  int st = LR_ENOMEM;
  probe p;
  memset(&p, 0, sizeof p);
  p.s = s, p.x = x;
  lr_wet_solver ws;
  memset(&ws, 0, sizeof ws);
  p.contact.delta = s->contact.delta, p.contact.k = s->contact.k; /* skin 0: built at every call */
  p.contact.max_move = s->contact.max_move, p.contact.stale = 1;
  p.outline.delta = s->outline.delta, p.outline.k = s->outline.k, p.outline.check_all = 1;
  if (!x || !u || !hu || !fm || !t)
    goto done;
  memcpy(x, m->x, n2 * sizeof *x);
  memset(u, 0, n2 * sizeof *u);
  if (forces_at(&p, 0, u, hu)) /* the edge units at the positions */
    goto done;
  memcpy(t, p.fw.edge_u, 2 * (size_t)m->ne * sizeof *t);
  if (s->p.semi_implicit && lr_implicit_terms(&p.stiff, m, &p.fw, &p.outline, &p.contact, s->p.k_area,
                                                 s->p.k_perimeter, s->p.dt_h))
    goto done;
  st = power(&p, &ws, t, 0, iterations, u, hu, fm, &lambda);
  /* a fluid tissue (P < P0) has modes of negative rate, which may dominate: then A^-1 H +
     |lambda_min| I, whose largest eigenvalue is lambda_max + |lambda_min| */
  if (!st && lambda < 0)
    st = power(&p, &ws, t, -lambda, iterations, u, hu, fm, &lambda);
done:
  if (x)
    memcpy(m->x, x, n2 * sizeof *x);
  lr_force_work_free(&p.fw);
  lr_contact_free(&p.contact);
  lr_outline_free(&p.outline);
  lr_rank1_free(&p.stiff);
  lr_wet_solver_free(&ws);
  free(x), free(u), free(hu), free(fm), free(t);
  *rate = st ? NAN : lambda;
  return st ? lr_error_set(err, st, "out of memory for the stiffest mode's rate") : LR_OK;
}
