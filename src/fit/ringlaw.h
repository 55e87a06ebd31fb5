/* The paper's ring laws: V1(r) = v_a mu_a r / sqrt(mu_a^2 r^2 + v_a^2) on single rings (Eq. vfinal)
   and V2 = v_a mu_a B r / sqrt(mu_a^2 B^2 r^2 + v_a^2) on double rings (Eq. v2). Units: um, h. */
#ifndef LR_RINGLAW_H
#define LR_RINGLAW_H

/* V1 at radius r (um) for v_a (um/h) and mu_a (1/h); grad (may be NULL) gets dV1/dv_a, dV1/dmu_a. */
double lr_ringlaw_v1(double r, double v_a, double mu_a, double *grad);

/* V2 at radius r; grad (may be NULL) gets dV2/dv_a, dV2/dmu_a, dV2/dB. */
double lr_ringlaw_v2(double r, double v_a, double mu_a, double b, double *grad);

/* The rms radius sqrt((r_in^2 + r_out^2) / 2) the paper plots velocities against. */
double lr_ringlaw_rms_radius(double r_in, double r_out);

#endif
