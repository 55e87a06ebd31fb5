/* Numeric columns of a table, whole or split into groups by the values of another column. */
#ifndef LR_COLUMNS_H
#define LR_COLUMNS_H

#include "io/table.h"

#include <stddef.h>

#define LR_COLUMNS_MAXBY 4 /* grouping columns */

typedef struct {
  char *name;
  double *x;
  size_t n;
} lr_group;

typedef struct {
  lr_group *g;
  size_t k;
  size_t missing;      /* rows left out: their value is NaN or NA */
  size_t missing_line; /* the line of the first of them */
} lr_groups;

/* Reads column `value` as numbers, split by the text of column `by` (NULL: one group named
   "all"; "A,B": by the columns A and B together, labels "a/b"), groups in order of first
   appearance. A value NaN or NA is missing: its row is left
   out and counted (as R's t.test leaves NA out). Other non-numeric or empty cells are errors
   that name file, line and column. */
int lr_columns_groups(const lr_table *t, const char *value, const char *by, lr_groups *out,
                      lr_error *err);

/* Finds a group by name; NULL when absent. */
const lr_group *lr_groups_find(const lr_groups *gs, const char *name);

void lr_groups_free(lr_groups *gs);

#endif
