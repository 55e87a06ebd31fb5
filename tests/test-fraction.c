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
  tap_close(lr_fraction_binom_test(10, 20, 0.3), 0.0834450296298121, 1e-9, "binom.test(10, 20, 0.3)");

  /* The paper's +-: 47/93 is 50.5 +- 5 %, 18/33 is 54.5 +- 8.7 % (closed form). */
  lr_fraction_result r;
  lr_error err;
  lr_fraction(47, 93, 0.95, 0.5, &r, &err);
  tap_close(r.sd, sqrt(47.0 * 46.0 / 93.0 / 93.0 / 93.0), 1e-14, "47/93 sd");
  tap_close(r.fraction, 47.0 / 93.0, 1e-15, "47/93 fraction");
  TAP_OK(lr_fraction(5, 4, 0.95, 0.5, &r, &err) != 0);
  TAP_OK(lr_fraction(0, 0, 0.95, 0.5, &r, &err) != 0);

  /* Two fractions. Fisher's exact test by its definition on R's TeaTasting table (3 of 4 vs 1 of
     4): the hypergeometric weights of a = 0..4 are 1, 16, 36, 16, 1 over 70 and those no larger
     than P(3) = 16/70 sum to 34/70 (fisher.test's documented p-value 0.4857). */
  lr_fraction_comparison c;
  TAP_OK(lr_fraction_compare(3, 4, 1, 4, 0.95, &c, &err) == LR_OK);
  tap_close(c.p_fisher, 34.0 / 70.0, 1e-12, "Fisher, TeaTasting: 34/70");
  /* R prop.test(c(3, 1), c(4, 4)): all four |O - E| = 1, Yates 0.5: X^2 = 4 (0.5^2 / 2) = 0.5,
     p = erfc(sqrt(X^2 / 2)) for 1 df */
  tap_close(c.chisq, 0.5, 1e-12, "prop.test(c(3, 1), c(4, 4)): X^2 = 0.5");
  tap_close(c.p_chisq, erfc(0.5), 1e-12, "... p = erfc(1/2) = 0.4795");
  tap_close(c.ci_high, 1, 0, "... the interval is clipped at 1");
  /* 6 of 20 against 11 of 20 (the ODR share of a mutant against WT's), by hand: pooled p = 17/40,
     E = 8.5 and 11.5, every |O - E| = 2.5, Yates 0.5: X^2 = 2 (2^2/8.5 + 2^2/11.5); the
     interval -0.25 -+ (z sqrt(0.3 0.7/20 + 0.55 0.45/20) + 0.5 (1/20 + 1/20)); Fisher's p the
     sum of the hypergeometric weights no larger than the table's, in exact rational arithmetic
     (Python fractions): 299797/1496835 */
  TAP_OK(lr_fraction_compare(6, 20, 11, 20, 0.95, &c, &err) == LR_OK);
  double x2 = 2 * (4 / 8.5 + 4 / 11.5), half = 1.959963984540054 * sqrt(0.3 * 0.7 / 20 + 0.55 * 0.45 / 20) + 0.05;
  tap_close(c.diff, -0.25, 1e-15, "6/20 vs 11/20: difference -0.25");
  tap_close(c.chisq, x2, 1e-12, "6/20 vs 11/20: X^2 with Yates' correction");
  tap_close(c.p_chisq, erfc(sqrt(x2 / 2)), 1e-12, "6/20 vs 11/20: p of X^2, 1 df");
  tap_close(c.ci_low, -0.25 - half, 1e-12, "6/20 vs 11/20: interval low (prop.test)");
  tap_close(c.ci_high, -0.25 + half, 1e-12, "6/20 vs 11/20: interval high (prop.test)");
  tap_close(c.p_fisher, 299797.0 / 1496835.0, 1e-10, "6/20 vs 11/20: Fisher's exact p");
  /* every trial a success: no chi-square, Fisher's p is 1 */
  TAP_OK(lr_fraction_compare(5, 5, 7, 7, 0.95, &c, &err) == LR_OK && isnan(c.chisq) && c.p_fisher == 1);
  TAP_OK(lr_fraction_compare(5, 4, 1, 4, 0.95, &c, &err) != LR_OK);
  return tap_done();
}
