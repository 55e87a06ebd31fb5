/* The trends as tests: over a sweep's stable runs (DIR/summary.tsv, ODR and SDR), a line fitted
   to each quantity (velocity, tau and each mode's tau, R^2 of the Maxwell fit, elongation, T1s;
   and, over every run with a mode, whether it is SDR) against the varied key, per value of a
   second key, with the slope's t-test and a verdict (rises, falls, no trend at p < 0.05): the
   paper's Discussion states its trends as directions. */
#ifndef LR_TRENDSLOPES_H
#define LR_TRENDSLOPES_H

#include "base/error.h"
#include "report/trend.h"

/* Writes OUT/NAME.tsv and OUT/NAME.tex (NAME as lr_trend_write names the figure); the x axis as
   the figure draws it: 1/x with o->inverse, log10 x with o->log_x; only the runs in o's range. */
int lr_trend_slopes_write(const char *sweepdir, const lr_trend_options *o, const char *out, const char *name,
                          lr_error *err);

#endif
