/* A small TAP producer for the C unit tests: one "ok N - name" line per check, the plan at the
   end, and the failing expression with both values on a "#" line. */
#ifndef LR_TAP_H
#define LR_TAP_H

#include <math.h>
#include <stdio.h>

static int tap_count = 0, tap_failures = 0;

static int tap_ok(int cond, const char *name)
{
  tap_count++;
  if (!cond)
    tap_failures++;
  printf("%sok %d - %s\n", cond ? "" : "not ", tap_count, name);
  return cond;
}

/* Passes when got and want agree to relative tolerance rel (absolute near zero); NaN equals
   NaN, infinities must match exactly. */
__attribute__((unused)) static int tap_close(double got, double want, double rel, const char *name)
{
  int ok;
  if (isnan(want))
    ok = isnan(got);
  else if (isinf(want))
    ok = got == want;
  else
    ok = fabs(got - want) <= rel * (fabs(want) > 1 ? fabs(want) : 1);
  if (!tap_ok(ok, name))
    printf("#   got %.17g, want %.17g (rel tol %g)\n", got, want, rel);
  return ok;
}

#define TAP_OK(expr) tap_ok((expr), #expr)

__attribute__((unused)) static void tap_skip(const char *name, const char *why)
{
  printf("ok %d - %s # SKIP %s\n", ++tap_count, name, why);
}

/* Prints the plan and returns the exit status for main. */
static int tap_done(void)
{
  printf("1..%d\n", tap_count);
  return tap_failures ? 1 : 0;
}

#endif
