/* Fractions against R 4.2.2: binom.test(k, n) for the exact p and the Clopper-Pearson interval,
   prop.test(k, n, correct = FALSE) for the Wilson interval; the paper's +- is sqrt(p(1-p)/n). */
#include "stats/fraction.h"
#include "tap.h"

static void check(unsigned long k, unsigned long n, double p, double cpl, double cph, double wl,
                  double wh)
{
  lr_fraction_result r;
  lr_error err;
  char name[64];
  tap_ok(lr_fraction(k, n, 0.95, 0.5, &r, &err) == 0, "fraction computes");
  snprintf(name, sizeof name, "%lu/%lu exact binomial p", k, n);
  tap_close(r.p_binom, p, 1e-9, name);
  snprintf(name, sizeof name, "%lu/%lu Clopper-Pearson", k, n);
  tap_close(r.cp_low, cpl, 1e-9, name);
  tap_close(r.cp_high, cph, 1e-9, name);
  snprintf(name, sizeof name, "%lu/%lu Wilson", k, n);
  tap_close(r.wilson_low, wl, 1e-9, name);
  tap_close(r.wilson_high, wh, 1e-9, name);
}

int main(void)
{
  check(47, 93, 1, 0.399686388408528, 0.610714536922649, 0.405585095721904, 0.604741060163991);
  check(18, 33, 0.728332480881364, 0.363506531014847, 0.718933805706184, 0.379859385362175,
        0.701570614861239);
  check(50, 117, 0.138753168943026, 0.336337732330751, 0.522130728973479, 0.341428033441174,
        0.51789177148418);
  check(0, 10, 0.001953125, 0, 0.308497107818761, 0, 0.277532799862889);
  check(10, 10, 0.001953125, 0.691502892181239, 1, 0.722467200137111, 1);
  check(3, 20, 0.00257682800292969, 0.0320709371854637, 0.378926826545314, 0.0523687458962166,
        0.360418864740757);
  tap_close(lr_binom_test(10, 20, 0.3), 0.0834450296298121, 1e-9, "binom.test(10, 20, 0.3)");

  /* The paper's +-: 47/93 is 50.5 +- 5 %, 18/33 is 54.5 +- 8.7 % (closed form). */
  lr_fraction_result r;
  lr_error err;
  lr_fraction(47, 93, 0.95, 0.5, &r, &err);
  tap_close(r.sd, sqrt(47.0 * 46.0 / 93.0 / 93.0 / 93.0), 1e-14, "47/93 sd");
  tap_close(r.fraction, 47.0 / 93.0, 1e-15, "47/93 fraction");
  TAP_OK(lr_fraction(5, 4, 0.95, 0.5, &r, &err) != 0);
  TAP_OK(lr_fraction(0, 0, 0.95, 0.5, &r, &err) != 0);
  return tap_done();
}
