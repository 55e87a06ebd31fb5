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

void lr_fprint_fields(FILE *fp, const double *v, int n)
{
  for (int i = 0; i < n; i++) {
    fputc('\t', fp);
    lr_fprint_num(fp, v[i]);
  }
}

void lr_fprint_row(FILE *fp, const char *lead, const double *v, int n)
{
  if (lead) {
    fputs(lead, fp);
    lr_fprint_fields(fp, v, n);
  } else if (n > 0) {
    lr_fprint_num(fp, v[0]);
    lr_fprint_fields(fp, v + 1, n - 1);
  }
  fputc('\n', fp);
}
