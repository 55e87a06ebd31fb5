/* The targets each parameter set was made for (data/params/targets.tsv), tested on the sets'
   sweep summaries: a mean or a share in a range, balanced modes, a Welch comparison with another
   mode or set; a row per target with its value, p and verdict. */
#ifndef LR_TARGETS_H
#define LR_TARGETS_H

#include "base/error.h"
#include "report/groups.h"

#include <stddef.h>

typedef struct {
  size_t met, missed, no_data, skipped; /* skipped: rows of sets not given */
} lr_targets_tally;

/* Tests the rows of the targets file whose set is one of g's names on that group's
   summary.tsv, and writes OUT/targets.tsv (set target quantity runs test value n ref_value
   ref_n p verdict; verdict met, missed or "no data") and OUT/targets.tex (standalone LaTeX).
   A bad targets file (an unknown test, mode or quantity, a reference set not given, a bound
   that is not a number) is LR_EINVAL naming its file, line and column; nothing is written. */
int lr_targets_write(const char *targets, const lr_group_source *g, int ng, const char *out, lr_targets_tally *tally,
                     lr_error *err);

#endif
