/* Trend figures of a parameter sweep (the paper's Fig. 3H-J, 3L-N, 5D-E): velocity, tau, R^2 of
   the Maxwell fit, elongation, T1 count (mean +- sd over each point's stable runs) and the
   shares of runs SDR, oscillating and unstable against a varied parameter, one line per value
   of a second one, from rheo-sweep's DIR/points.tsv. */
#ifndef LR_TREND_H
#define LR_TREND_H

#include "base/error.h"
#include "io/table.h"

#include <stddef.h>

typedef struct {
  const char *x;  /* the varied key on the x axis */
  const char *by; /* NULL, or a second varied key: one line per value */
  int inverse;    /* plot 1/x (e.g. 1/mu_a, the alignment time) */
  int log_x;      /* a logarithmic x axis (x spanning decades) */
  int ranged;     /* only the points with lo <= x <= hi (x the key's value, before inverse or log) */
  double lo, hi;
} lr_trend_options;

/* Whether the key's value x lies in o's range (always, without one). */
int lr_trend_in_range(const lr_trend_options *o, double x);

/* The distinct cells of column *cby (cby NULL: one group, "") in order of appearance, into
   groups (room for a row each); returns their count. */
size_t lr_trend_groups(const lr_table *t, const size_t *cby, const char **groups);

/* The sweep's name in captions: the last component of its directory. */
const char *lr_trend_sweep_name(const char *sweepdir);

/* Writes OUT/NAME.dat and OUT/NAME.gp, NAME = trend-X[-by-BY][-LO-HI] (its name in name); a
   range that holds no point is an error. */
int lr_trend_write(const char *sweepdir, const lr_trend_options *o, const char *out, char *name, size_t len,
                   lr_error *err);

#endif
