/* Number formatting for tables: enough digits to compare with reference tools. */
#ifndef LR_FORMAT_H
#define LR_FORMAT_H

#include <stdio.h>

/* Writes v with 12 significant digits (%.12g), "NaN" for a NaN, "inf"/"-inf" for infinities;
   never rounds a small p-value to 0. */
void lr_fprint_num(FILE *fp, double v);

/* Writes n numbers, each after a tab (fields that continue a row). */
void lr_fprint_fields(FILE *fp, const double *v, int n);

/* Writes a TSV row of n numbers after an optional leading text field (NULL: none). */
void lr_fprint_row(FILE *fp, const char *lead, const double *v, int n);

#endif
