/* Number formatting for tables. */
#include "io/format.h"

#include <math.h>

void lr_fprint_num(FILE *fp, double v)
{
  if (isnan(v))
    fputs("NaN", fp);
  else if (isinf(v))
    fputs(v > 0 ? "inf" : "-inf", fp);
  else
    fprintf(fp, "%.12g", v);
}

void lr_fprint_row(FILE *fp, const char *lead, const double *v, int n)
{
  if (lead)
    fputs(lead, fp);
  for (int i = 0; i < n; i++) {
    if (lead || i)
      fputc('\t', fp);
    lr_fprint_num(fp, v[i]);
  }
  fputc('\n', fp);
}
