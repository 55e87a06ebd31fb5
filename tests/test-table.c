/* Table reading: delimiters, quoting, comments, and errors naming file, line and column. */
#include "io/columns.h"
#include "io/table.h"
#include "tap.h"

#include <math.h>
#include <string.h>

static lr_table *parse(const char *s, lr_error *err) { return lr_table_parse(s, strlen(s), "t.csv", err); }

int main(void)
{
  lr_error err;
  lr_table *t = parse("# comment\na,b,c\n1,2,3\n\n\"x, y\",\"q\"\"q\",5\r\n", &err);
  TAP_OK(t != NULL);
  TAP_OK(lr_table_ncols(t) == 3 && lr_table_nrows(t) == 2);
  TAP_OK(strcmp(lr_table_cell(t, 1, 0), "x, y") == 0);
  TAP_OK(strcmp(lr_table_cell(t, 1, 1), "q\"q") == 0);
  TAP_OK(strcmp(lr_table_cell(t, 1, 2), "5") == 0);
  TAP_OK(lr_table_line(t, 1) == 5);
  size_t col;
  TAP_OK(lr_table_column(t, "b", &col, &err) == 0 && col == 1);
  TAP_OK(lr_table_column(t, "zz", &col, &err) != 0);
  TAP_OK(strstr(err.msg, "t.csv") && strstr(err.msg, "'zz'"));
  double v;
  TAP_OK(lr_table_number(t, 0, 2, &v, &err) == 0 && v == 3);
  TAP_OK(lr_table_number(t, 1, 0, &v, &err) != 0);
  TAP_OK(strstr(err.msg, "t.csv:5") && strstr(err.msg, "column 'a'"));
  lr_table_free(t);

  /* optional numbers: a finite value, else NaN */
  t = parse("v\n3.5\nnan\n\n2x\ninf\n", &err);
  TAP_OK(t && lr_table_nrows(t) == 4 && lr_table_number_or_nan(t, 0, 0) == 3.5);
  TAP_OK(isnan(lr_table_number_or_nan(t, 1, 0)) && isnan(lr_table_number_or_nan(t, 2, 0)));
  TAP_OK(isnan(lr_table_number_or_nan(t, 3, 0)));
  lr_table_free(t);

  t = parse("v\tg\n1.5\tA\n2.5\tB\n3.5\tA\n", &err);
  TAP_OK(t && lr_table_ncols(t) == 2);
  lr_groups gs;
  TAP_OK(lr_columns_groups(t, "v", "g", &gs, &err) == 0);
  TAP_OK(gs.k == 2 && strcmp(gs.g[0].name, "A") == 0 && gs.g[0].n == 2 && gs.g[0].x[1] == 3.5);
  lr_groups_free(&gs);
  lr_table_free(t);

  /* keeping the rows of one value: the others go, lines stay with their rows */
  t = parse("v,g\n1,A\n2,B\n3,A\n", &err);
  TAP_OK(lr_table_keep(t, "g", "A", &err) == 0 && lr_table_nrows(t) == 2);
  TAP_OK(strcmp(lr_table_cell(t, 1, 0), "3") == 0 && lr_table_line(t, 1) == 4);
  TAP_OK(lr_table_keep(t, "h", "A", &err) != 0 && strstr(err.msg, "no column 'h'"));
  lr_table_free(t);

  /* NaN and NA are missing values: left out and counted; other text is an error */
  t = parse("v,g\n1,A\nnan,B\n2,B\nNA,A\n", &err);
  TAP_OK(lr_columns_groups(t, "v", "g", &gs, &err) == 0);
  TAP_OK(gs.k == 2 && gs.g[0].n == 1 && gs.g[1].n == 1 && gs.missing == 2 && gs.missing_line == 3);
  lr_groups_free(&gs);
  lr_table_free(t);
  t = parse("v,g\n1,A\nnone,B\n", &err);
  TAP_OK(lr_columns_groups(t, "v", "g", &gs, &err) != 0);
  TAP_OK(strstr(err.msg, "t.csv:3") && strstr(err.msg, "column 'v'"));
  lr_table_free(t);

  TAP_OK(parse("a,b\n1,2,3\n", &err) == NULL);
  TAP_OK(strstr(err.msg, "t.csv:2") != NULL);
  TAP_OK(parse("# only comments\n", &err) == NULL);
  TAP_OK(parse("a,b\n\"open,2\n", &err) == NULL);
  lr_table *none;
  TAP_OK(lr_table_read("/nonexistent/x.csv", &none, &err) == LR_EIO && none == NULL);
  TAP_OK(strstr(err.msg, "/nonexistent/x.csv") != NULL);
  return tap_done();
}
