/* Precision of reported numbers: does a recomputed value round to what a paper printed? */
#ifndef LR_ROUNDOFF_H
#define LR_ROUNDOFF_H

/* Half a unit in the last printed digit of a number written as text: "0.04" -> 0.005,
   "6.6e-8" -> 5e-10, "100" -> 0.5, "17.7" -> 0.05. Returns NaN when text is not a number. */
double lr_roundoff_halfunit(const char *text);

/* 1 when value lies within half a unit of the last digit of the number printed as text. */
int lr_roundoff_matches(double value, const char *text);

#endif
