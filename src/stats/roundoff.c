/* Precision of reported numbers from the way they are printed. */
#include "stats/roundoff.h"

#include <ctype.h>
#include <math.h>
#include <stdlib.h>

double lr_roundoff_halfunit(const char *s)
{
  char *end;
  strtod(s, &end);
  if (end == s || *end != '\0')
    return NAN;
  /* digits after the decimal point, before any exponent */
  int decimals = 0, seen_point = 0;
  const char *p = s;
  while (*p && *p != 'e' && *p != 'E') {
    if (*p == '.')
      seen_point = 1;
    else if (seen_point && isdigit((unsigned char)*p))
      decimals++;
    p++;
  }
  int exponent = (*p == 'e' || *p == 'E') ? atoi(p + 1) : 0;
  return 0.5 * pow(10, exponent - decimals);
}

int lr_roundoff_matches(double value, const char *text)
{
  double h = lr_roundoff_halfunit(text);
  if (isnan(h))
    return 0;
  double v = strtod(text, NULL);
  return fabs(value - v) <= h * (1 + 1e-9);
}
