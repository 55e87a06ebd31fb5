/* Ring-law fits. References: R 4.2.2 (optim BFGS to reltol 1e-16, then nls for the standard
   errors; confint() from MASS 7.3 for the profile intervals, which MASS interpolates, hence the
   looser tolerance) and scipy 1.10.1 curve_fit (same estimates and standard errors to 1e-8) on
   tests/data/v1-noisy.tsv, made once with `rheo-fit synth --va 32.9 --mua 0.265
   --radii 40,60,90,120,160,220 --per-radius 3 --noise 2 --seed 5`. */
#include "fit/ringfit.h"
#include "fit/ringlaw.h"
#include "fit/synth.h"
#include "tap.h"

#include <gsl/gsl_cdf.h>
#include <stdlib.h>
#include <string.h>

static const double radii[] = {40, 60, 90, 120, 160, 220};

static int read_tsv(const char *path, double *r, double *v, size_t max)
{
  FILE *fp = fopen(path, "r");
  char line[256];
  size_t n = 0;
  if (!fp)
    return 0;
  if (!fgets(line, sizeof line, fp)) {
    fclose(fp);
    return 0;
  }
  while (n < max && fscanf(fp, "%lf %lf", &r[n], &v[n]) == 2)
    n++;
  fclose(fp);
  return (int)n;
}

int main(void)
{
  lr_error err;
  lr_ringfit f;
  lr_ringfit_options prof = {0.80, LR_CI_PROFILE, 0, 1}, wald = {0.80, LR_CI_WALD, 0, 1};
  double r[400], v[400];

  /* exact recovery without noise */
  lr_synth_v1(32.9, 0.265, radii, 6, 2, 0, 1, r, v, &err);
  TAP_OK(lr_ringfit_v1(r, v, NULL, 12, &wald, &f, &err) == 0);
  tap_close(f.p[0].estimate, 32.9, 1e-8, "noise-free v_a recovered");
  tap_close(f.p[1].estimate, 0.265, 1e-8, "noise-free mu_a recovered");

  /* a fixed noisy set against R and scipy */
  const char *dir = getenv("top_srcdir");
  char path[1024];
  snprintf(path, sizeof path, "%s/tests/data/v1-noisy.tsv", dir ? dir : ".");
  int n = read_tsv(path, r, v, 400);
  TAP_OK(n == 18);
  TAP_OK(lr_ringfit_v1(r, v, NULL, (size_t)n, &prof, &f, &err) == 0);
  tap_close(f.p[0].estimate, 34.54939756807109, 1e-8, "v_a as R optim / scipy curve_fit");
  tap_close(f.p[1].estimate, 0.26864711973718, 1e-8, "mu_a as R / scipy");
  tap_close(f.p[0].se, 1.909007766397490, 1e-7, "se(v_a) as R nls / scipy");
  tap_close(f.p[1].se, 0.016700932877798, 1e-7, "se(mu_a) as R nls / scipy");
  tap_close(f.fit.rss, 63.439945432329, 1e-10, "rss as R");
  tap_close(f.p[0].ci_low, 32.149876664908, 2e-4, "profile 80% v_a low (MASS confint)");
  tap_close(f.p[0].ci_high, 37.423622653738, 2e-4, "profile 80% v_a high");
  tap_close(f.p[1].ci_low, 0.247185034619, 2e-4, "profile 80% mu_a low");
  tap_close(f.p[1].ci_high, 0.293049444851, 2e-4, "profile 80% mu_a high");
  TAP_OK(f.p[0].identifiable && f.p[1].identifiable && f.warning[0] == '\0');
  /* R: se of the fitted mean at r = 50 by the delta method, 0.61275561168539; t(0.9, 16) */
  double y, lo, hi, plo, phi;
  lr_ringfit_band(&f, 50, 0, 0.80, &y, &lo, &hi, &plo, &phi);
  tap_close(y, 12.519449456811, 1e-8, "fitted curve at r = 50 (R predict)");
  tap_close(hi - y, 1.33675716733 * 0.61275561168539, 1e-7, "confidence band half-width");
  TAP_OK(phi - y > hi - y); /* prediction band is wider */
  tap_close((phi - y) * (phi - y), 1.33675716733 * 1.33675716733 * (0.61275561168539 * 0.61275561168539 + 63.439945432329 / 16),
            1e-6, "prediction band adds the residual variance");

  /* not identifiable: every radius far above r_c = 124 um pins v_a but not mu_a */
  const double big[] = {3000, 4000, 6000, 8000};
  lr_synth_v1(32.9, 0.265, big, 4, 4, 0.5, 3, r, v, &err);
  TAP_OK(lr_ringfit_v1(r, v, NULL, 16, &prof, &f, &err) == 0);
  TAP_OK(!f.p[1].identifiable);
  TAP_OK(isinf(f.p[1].ci_high));
  TAP_OK(strstr(f.warning, "mu_a is not identifiable") && strstr(f.warning, "all r >> v_a/mu_a"));
  TAP_OK(lr_ringfit_v1(r, v, NULL, 16, &wald, &f, &err) == 0);
  TAP_OK(isinf(f.p[1].ci_high)); /* whatever the method */
  /* every radius far below r_c: V ~ mu_a r pins mu_a but not v_a */
  const double small[] = {2, 3, 4, 5};
  lr_synth_v1(32.9, 0.265, small, 4, 4, 0.01, 4, r, v, &err);
  TAP_OK(lr_ringfit_v1(r, v, NULL, 16, &prof, &f, &err) == 0);
  TAP_OK(!f.p[0].identifiable && isinf(f.p[0].ci_high));
  TAP_OK(strstr(f.warning, "v_a is not identifiable") && strstr(f.warning, "all r << v_a/mu_a"));

  /* coverage: 80% intervals over 300 seeded noisy sets contain the truth 80% of the time;
     binomial sd sqrt(0.8 * 0.2 / 300) = 0.023, tolerance 3.5 sd */
  int cover[2][2] = {{0, 0}, {0, 0}}, sets = 300;
  const double truth[2] = {32.9, 0.265};
  for (int s = 0; s < sets; s++) {
    lr_synth_v1(32.9, 0.265, radii, 6, 3, 2, 1000 + (unsigned long)s, r, v, &err);
    for (int m = 0; m < 2; m++) {
      lr_ringfit_v1(r, v, NULL, 18, m ? &wald : &prof, &f, &err);
      for (int k = 0; k < 2; k++)
        cover[m][k] += f.p[k].ci_low <= truth[k] && truth[k] <= f.p[k].ci_high;
    }
  }
  const char *what[2][2] = {{"profile coverage v_a", "profile coverage mu_a"},
                            {"wald coverage v_a", "wald coverage mu_a"}};
  for (int m = 0; m < 2; m++)
    for (int k = 0; k < 2; k++) {
      double c = (double)cover[m][k] / sets;
      printf("# %s: %.3f\n", what[m][k], c);
      tap_close(c, 0.80, 3.5 * sqrt(0.8 * 0.2 / sets), what[m][k]);
    }

  /* bootstrap: seeded, reproducible, brackets the estimate */
  n = read_tsv(path, r, v, 400);
  lr_ringfit_options boot = {0.80, LR_CI_BOOTSTRAP, 300, 9};
  lr_ringfit f2;
  TAP_OK(lr_ringfit_v1(r, v, NULL, (size_t)n, &boot, &f, &err) == 0);
  TAP_OK(lr_ringfit_v1(r, v, NULL, (size_t)n, &boot, &f2, &err) == 0);
  TAP_OK(f.p[0].ci_low == f2.p[0].ci_low && f.p[1].ci_high == f2.p[1].ci_high);
  TAP_OK(f.p[0].ci_low < f.p[0].estimate && f.p[0].estimate < f.p[0].ci_high);

  /* V2: B per mode recovered exactly, fixed activity and joint with single rings */
  double dr[40], dv[40];
  int dg[40];
  const char *modes[] = {"ODR", "SDR"};
  for (int i = 0; i < 40; i++) {
    dg[i] = i % 2;
    dr[i] = 80 + 3 * i;
    dv[i] = lr_ringlaw_v2(dr[i], 32.9, 0.265, dg[i] ? 0.45 : 0.6, NULL);
  }
  TAP_OK(lr_ringfit_v2(dr, dv, NULL, dg, 40, modes, 2, 32.9, 0.265, NULL, NULL, NULL, 0, &wald, &f, &err) == 0);
  TAP_OK(f.np == 2 && !strcmp(f.p[0].name, "B_ODR") && !strcmp(f.p[1].name, "B_SDR"));
  tap_close(f.p[0].estimate, 0.6, 1e-8, "B_ODR recovered");
  tap_close(f.p[1].estimate, 0.45, 1e-8, "B_SDR recovered");
  lr_synth_v1(32.9, 0.265, radii, 6, 2, 0, 1, r, v, &err);
  TAP_OK(lr_ringfit_v2(dr, dv, NULL, dg, 40, modes, 2, 0, 0, r, v, NULL, 12, &wald, &f, &err) == 0);
  TAP_OK(f.np == 4 && !strcmp(f.p[0].name, "v_a"));
  tap_close(f.p[0].estimate, 32.9, 1e-7, "joint v_a");
  tap_close(f.p[1].estimate, 0.265, 1e-7, "joint mu_a");
  tap_close(f.p[2].estimate, 0.6, 1e-7, "joint B_ODR");

  /* bad input */
  double bad_r[] = {50, -1, 90, 120};
  TAP_OK(lr_ringfit_v1(bad_r, v, NULL, 4, &wald, &f, &err) != 0 && strstr(err.msg, "point 2"));
  double nan_v[] = {1, NAN, 3, 4};
  TAP_OK(lr_ringfit_v1(radii, nan_v, NULL, 4, &wald, &f, &err) != 0);
  TAP_OK(lr_ringfit_v1(radii, v, NULL, 2, &wald, &f, &err) != 0);
  return tap_done();
}
