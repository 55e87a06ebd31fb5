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

/* The grouping columns named in by ("A" or "A,B"; NULL: none) into cols[0..*n-1]. */
int lr_columns_by(const lr_table *t, const char *by, size_t *cols, size_t *n, lr_error *err);

/* Row r's group label: the cells of cols joined by '/' ("all" without columns); an empty cell
   is an error naming the file, line and column. */
int lr_columns_label(const lr_table *t, const size_t *cols, size_t n, size_t r, char *buf, size_t len,
                     lr_error *err);

/* Finds a group by name; NULL when absent. */
const lr_group *lr_groups_find(const lr_groups *gs, const char *name);

void lr_groups_free(lr_groups *gs);

#endif
