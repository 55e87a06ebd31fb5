/* Delimited text tables with a header row (CSV or TSV, detected from the header), with errors
   that name the file, line and column. */
#ifndef LR_TABLE_H
#define LR_TABLE_H

#include "base/error.h"

#include <stddef.h>

typedef struct lr_table lr_table;

/* Reads a table from path ("-" is standard input) into *out. The delimiter is a tab when the
   header line has one, a comma otherwise; CSV fields may be double-quoted ("" escapes a quote).
   Lines that start with '#' and blank lines are skipped. Every row must have as many fields as
   the header. Returns LR_EIO when the file cannot be read, LR_EINVAL when its text is not such
   a table (an empty file, a ragged row: the message names the line), LR_ENOMEM. */
int lr_table_read(const char *path, lr_table **out, lr_error *err);

/* Parses a table held in memory; name is used in messages. */
lr_table *lr_table_parse(const char *text, size_t len, const char *name, lr_error *err);

void lr_table_free(lr_table *t);

size_t lr_table_nrows(const lr_table *t);
size_t lr_table_ncols(const lr_table *t);
const char *lr_table_name(const lr_table *t);
const char *lr_table_header(const lr_table *t, size_t col);
const char *lr_table_cell(const lr_table *t, size_t row, size_t col);
/* The line of the source file that row came from (1-based). */
size_t lr_table_line(const lr_table *t, size_t row);

/* Finds a column by name; fills err naming the file and the columns it has when absent. */
int lr_table_column(const lr_table *t, const char *name, size_t *col, lr_error *err);

/* Keeps only the rows whose column col_name reads exactly value (rows keep their lines);
   an unknown column is an error naming the columns there are. */
int lr_table_keep(lr_table *t, const char *col_name, const char *value, lr_error *err);

/* Reads a cell as a finite number; "FILE:LINE: column 'X': ..." in err otherwise. */
int lr_table_number(const lr_table *t, size_t row, size_t col, double *out, lr_error *err);

/* A cell as a finite number, or NaN when it is none (empty, "nan", text): for optional values. */
double lr_table_number_or_nan(const lr_table *t, size_t row, size_t col);

#endif
