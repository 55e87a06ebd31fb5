/* The mutant pipeline's report: the V1 figure (the single-ring points, the fitted V1 and its 80%
   band) and report.tex, a standalone LaTeX document (booktabs) with the fit, the comparison
   table and the figures that have been rendered. */
#ifndef LR_MUTANTREPORT_H
#define LR_MUTANTREPORT_H

#include "fit/ringdata.h"
#include "report/comparison.h"

/* Writes DIR/v1-fit.gp and .dat. */
int lr_mutant_report_figure(const char *dir, const char *name, const lr_ring_points *rings, const lr_ringfit *fit,
                            double level, lr_error *err);

/* Writes DIR/report.tex; figures[] (NULL-terminated names) are included when NAME.png exists. */
int lr_mutant_report_tex(const char *dir, const char *name, const lr_ringfit *fit, double level,
                         const lr_comparison *rows, size_t nrows, const char *const *figures, lr_error *err);

#endif
