/* One-way ANOVA against R 4.2.2 on PlantGrowth (weight ~ group):
   anova(lm(...)): F = 4.84608786238014, p = 0.0159099583256229 (df 2, 27);
   oneway.test(...): F = 5.18097240811319, df 2, 17.1284186166441, p = 0.01739282149017. */
#include "stats/anova.h"
#include "tap.h"

int main(void)
{
  const double ctrl[] = {4.17, 5.58, 5.18, 6.11, 4.50, 4.61, 5.17, 4.53, 5.33, 5.14};
  const double trt1[] = {4.81, 4.17, 4.41, 3.59, 5.87, 3.83, 6.03, 4.89, 4.32, 4.69};
  const double trt2[] = {6.31, 5.12, 5.54, 5.50, 5.37, 5.29, 4.92, 6.15, 5.80, 5.26};
  const double *g[] = {ctrl, trt1, trt2};
  const size_t n[] = {10, 10, 10};
  lr_anova_result r;
  lr_error err;
  TAP_OK(lr_anova_oneway(g, n, 3, 0, &r, &err) == 0);
  tap_close(r.F, 4.84608786238014, 1e-10, "classic F");
  tap_close(r.df1, 2, 0, "df1");
  tap_close(r.df2, 27, 0, "df2");
  tap_close(r.p, 0.0159099583256229, 1e-10, "classic p");
  TAP_OK(lr_anova_oneway(g, n, 3, 1, &r, &err) == 0);
  tap_close(r.F, 5.18097240811319, 1e-10, "welch F");
  tap_close(r.df2, 17.1284186166441, 1e-10, "welch df2");
  tap_close(r.p, 0.01739282149017, 1e-10, "welch p");
  /* Two groups: F equals the square of Student's t (sleep data, t = -1.86081346748685). */
  const double a[] = {0.7, -1.6, -0.2, -1.2, -0.1, 3.4, 3.7, 0.8, 0.0, 2.0};
  const double b[] = {1.9, 0.8, 1.1, 0.1, -0.1, 4.4, 5.5, 1.6, 4.6, 3.4};
  const double *ab[] = {a, b};
  TAP_OK(lr_anova_oneway(ab, n, 2, 0, &r, &err) == 0);
  tap_close(r.F, 1.86081346748685 * 1.86081346748685, 1e-10, "F = t^2 for two groups");
  tap_close(r.p, 0.0791867142159382, 1e-10, "and the same p as Student's t");
  TAP_OK(lr_anova_oneway(g, n, 1, 0, &r, &err) != 0);
  const size_t short_n[] = {10, 1, 10};
  TAP_OK(lr_anova_oneway(g, short_n, 3, 0, &r, &err) != 0);
  return tap_done();
}
