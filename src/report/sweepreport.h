/* A sweep's report, from rheo-sweep's DIR/summary.tsv and run files: sweep-table.tsv and
   sweep-table.tex (a standalone LaTeX document, booktabs: velocity, tau, R^2 and elongation of
   ODR against SDR with Welch's test, and the ODR share with its sd and Wilson interval), and
   gnuplot figures with their data: tau-by-mode (Fig. 2H of the paper), omega-over-time (both
   rings of the first ODR and the first SDR run, Fig. 1C) and maxwell (eps_cell_dev against
   epsdot_r_dev of the first ODR run with its tau, Fig. 2G) and snapshot (the tissue of the first
   SDR run at its end, cells coloured by elongation and by recent rearrangements, Fig. 3D-E). */
#ifndef LR_SWEEPREPORT_H
#define LR_SWEEPREPORT_H

#include "base/error.h"

#include <stddef.h>

typedef struct {
  size_t runs, ok, odr; /* rows, runs that succeeded, of them ODR */
} lr_sweep_report;

/* Writes the table and the figures' .dat and .gp files into out (which must exist). */
int lr_sweep_report_write(const char *sweepdir, const char *out, lr_sweep_report *rep, lr_error *err);

/* Writes out/sweep-vs-paper.tsv and .tex: for each of the conditions of datadir/groups.tsv
   (e.g. "exp WT", "sim WT") and each of its velocity, tau and elongation rows (group ODR, SDR
   or ODR+SDR), the sweep's runs of that mode (mean, sd, n) beside the paper's, with the
   difference and Welch's two-sided p from the two summaries. */
int lr_sweep_report_compare(const char *sweepdir, const char *datadir, const char *const *conditions, int n,
                            const char *out, lr_error *err);

/* The figures' names, NULL-terminated (NAME.gp, NAME.dat, NAME.png). */
extern const char *const lr_sweep_report_figures[];

#endif
