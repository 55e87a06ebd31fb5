/* Reproduction of the paper's reported statistics from its reported summaries (data/paper):
   each reported value, our recomputed value, the test used and a verdict. */
#ifndef LR_PAPERSTATS_H
#define LR_PAPERSTATS_H

#include "base/error.h"

#include <stddef.h>
#include <stdio.h>

/* Verdicts, from strongest to weakest. */
#define LR_VERDICT_REPRODUCED "reproduced"
#define LR_VERDICT_ROUNDING "within rounding"
#define LR_VERDICT_NOT "not reproducible from the summaries"
#define LR_VERDICT_BOUND "consistent with the bound"
#define LR_VERDICT_NODATA "no summaries reported"
#define LR_VERDICT_DERIVED "derived (not reported)"
#define LR_VERDICT_RAW "needs the raw data"
#define LR_VERDICT_UNREPORTED "computed (no value reported)"

typedef struct {
  char id[64];
  char source[128];
  char quantity[160];
  char reported[64];
  char recomputed[128];
  char test[32];
  char verdict[48];
  char note[320];
} lr_paper_row;

typedef struct {
  lr_paper_row *rows;
  size_t n;
} lr_paper_stats;

/* Reads groups.tsv, pooled.tsv, tests.tsv, fractions.tsv and fits.tsv from datadir and
   recomputes every reported value that the summaries determine. A reported p-value is
   "reproduced" when the recomputed p rounds to it, "within rounding" when some choice of the
   summaries inside their printed precision (each mean and sd +- half a unit of its last digit,
   all 2^V corners) gives it, and "not reproducible from the summaries" otherwise. Student's
   pooled test is preferred (the paper's Methods), then Welch's. */
int lr_paperstats_compute(const char *datadir, lr_paper_stats *out, lr_error *err);

/* Writes the rows as TSV with a header, or as a LaTeX table. */
void lr_paperstats_write_tsv(const lr_paper_stats *s, FILE *fp);
void lr_paperstats_write_tex(const lr_paper_stats *s, FILE *fp);

void lr_paperstats_free(lr_paper_stats *s);

#endif
