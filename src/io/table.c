/* Delimited text tables: parsing with line tracking, column lookup, numeric cells. */
#include "io/table.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

struct lr_table {
  char *name;
  size_t ncols, nrows;
  char **cells; /* (nrows + 1) x ncols, row 0 the header */
  size_t *lines;
};

void lr_table_free(lr_table *t)
{
  if (!t)
    return;
  if (t->cells)
    for (size_t i = 0; i < (t->nrows + 1) * t->ncols; i++)
      free(t->cells[i]);
  free(t->cells);
  free(t->lines);
  free(t->name);
  free(t);
}

size_t lr_table_nrows(const lr_table *t) { return t->nrows; }
size_t lr_table_ncols(const lr_table *t) { return t->ncols; }
const char *lr_table_name(const lr_table *t) { return t->name; }
const char *lr_table_header(const lr_table *t, size_t col) { return t->cells[col]; }
size_t lr_table_line(const lr_table *t, size_t row) { return t->lines[row + 1]; }

const char *lr_table_cell(const lr_table *t, size_t row, size_t col)
{
  return t->cells[(row + 1) * t->ncols + col];
}

/* Splits one line (without its newline) into fields; returns the count or -1 on a quote error. */
static long split(const char *line, size_t len, char delim, char ***out)
{
  size_t cap = 8, n = 0;
  char **f = malloc(cap * sizeof *f);
  char *buf = malloc(len + 1);
  if (!f || !buf)
    goto fail;
  size_t i = 0;
  for (;;) {
    size_t m = 0;
    if (delim == ',' && i < len && line[i] == '"') {
      i++;
      for (;;) {
        if (i >= len)
          goto fail; /* unterminated quote */
        if (line[i] == '"') {
          if (i + 1 < len && line[i + 1] == '"') {
            buf[m++] = '"';
            i += 2;
            continue;
          }
          i++;
          break;
        }
        buf[m++] = line[i++];
      }
      if (i < len && line[i] != delim)
        goto fail;
    } else {
      while (i < len && line[i] != delim)
        buf[m++] = line[i++];
    }
    /* trim surrounding blanks so "a, b" reads as "a","b" */
    size_t s = 0;
    while (s < m && (buf[s] == ' ' || buf[s] == '\t'))
      s++;
    while (m > s && (buf[m - 1] == ' ' || buf[m - 1] == '\t'))
      m--;
    if (n == cap) {
      char **g = realloc(f, 2 * cap * sizeof *f);
      if (!g)
        goto fail;
      f = g;
      cap *= 2;
    }
    f[n] = malloc(m - s + 1);
    if (!f[n])
      goto fail;
    memcpy(f[n], buf + s, m - s);
    f[n][m - s] = '\0';
    n++;
    if (i >= len)
      break;
    i++; /* the delimiter */
  }
  free(buf);
  *out = f;
  return (long)n;
fail:
  if (f)
    for (size_t k = 0; k < n; k++)
      free(f[k]);
  free(f);
  free(buf);
  return -1;
}

static void free_fields(char **f, long nf)
{
  for (long q = 0; q < nf; q++)
    free(f[q]);
  free(f);
}

/* Appends a row of t->ncols fields (taken over) read at line lineno; rows counts the header. */
static int append_row(lr_table *t, char **f, size_t lineno, size_t *rows, size_t *cap)
{
  if (*rows == *cap) {
    size_t nc = *cap ? 2 * *cap : 64;
    char **c = realloc(t->cells, nc * t->ncols * sizeof *c);
    if (c)
      t->cells = c;
    size_t *ln = c ? realloc(t->lines, nc * sizeof *ln) : NULL;
    if (!ln)
      return LR_ENOMEM;
    t->lines = ln;
    *cap = nc;
  }
  memcpy(t->cells + *rows * t->ncols, f, t->ncols * sizeof *f);
  free(f);
  t->lines[*rows] = lineno;
  ++*rows;
  t->nrows = *rows - 1;
  return LR_OK;
}

/* The next line of text from *pos (without its end of line) in *line and *l; 0 at the end. */
static int next_line(const char *text, size_t len, size_t *pos, const char **line, size_t *l)
{
  if (*pos >= len)
    return 0;
  size_t end = *pos;
  while (end < len && text[end] != '\n')
    end++;
  *line = text + *pos, *l = end - *pos;
  *pos = end + 1;
  if (*l > 0 && (*line)[*l - 1] == '\r')
    --*l;
  return 1;
}

lr_table *lr_table_parse(const char *text, size_t len, const char *name, lr_error *err)
{
  lr_table *t = calloc(1, sizeof *t);
  if (!t || !(t->name = strdup(name))) {
    free(t);
    lr_error_set(err, LR_ENOMEM, "%s: out of memory", name);
    return NULL;
  }
  size_t cap = 0, rows = 0, lineno = 0, pos = 0, l; /* rows counted including the header */
  const char *line;
  char delim = 0;
  while (next_line(text, len, &pos, &line, &l)) {
    lineno++;
    size_t k = 0;
    while (k < l && (line[k] == ' ' || line[k] == '\t'))
      k++;
    if (k == l || line[k] == '#')
      continue;
    if (!delim)
      delim = memchr(line, '\t', l) ? '\t' : ',';
    char **f;
    long nf = split(line, l, delim, &f);
    if (nf < 0) {
      lr_error_set(err, LR_EINVAL, "%s:%zu: malformed quoted field", name, lineno);
      goto fail;
    }
    if (rows == 0)
      t->ncols = (size_t)nf;
    if ((size_t)nf != t->ncols) {
      lr_error_set(err, LR_EINVAL, "%s:%zu: %ld fields, but the header has %zu", name, lineno, nf, t->ncols);
      free_fields(f, nf);
      goto fail;
    }
    if (append_row(t, f, lineno, &rows, &cap)) {
      free_fields(f, nf);
      lr_error_set(err, LR_ENOMEM, "%s: out of memory", name);
      goto fail;
    }
  }
  if (rows == 0) {
    lr_error_set(err, LR_EINVAL, "%s: empty table (no header row)", name);
    goto fail;
  }
  for (size_t j = 0; j < t->ncols; j++)
    if (t->cells[j][0] == '\0') {
      lr_error_set(err, LR_EINVAL, "%s:%zu: header column %zu has no name", name, t->lines[0], j + 1);
      goto fail;
    }
  return t;
fail:
  t->nrows = rows ? rows - 1 : 0;
  if (rows == 0) {
    free(t->cells);
    t->cells = NULL;
  }
  lr_table_free(t);
  return NULL;
}

int lr_table_read(const char *path, lr_table **out, lr_error *err)
{
  *out = NULL;
  FILE *fp = strcmp(path, "-") == 0 ? stdin : fopen(path, "rb");
  if (!fp)
    return lr_error_set(err, LR_EIO, "%s: %s", path, strerror(errno));
  size_t cap = 1 << 16, len = 0;
  char *buf = malloc(cap);
  while (buf) {
    size_t got = fread(buf + len, 1, cap - len, fp);
    len += got;
    if (len < cap)
      break;
    char *b = realloc(buf, 2 * cap);
    if (!b) {
      free(buf);
      buf = NULL;
      break;
    }
    buf = b;
    cap *= 2;
  }
  int bad = ferror(fp);
  if (fp != stdin)
    fclose(fp);
  if (!buf)
    return lr_error_set(err, LR_ENOMEM, "%s: out of memory", path);
  if (bad) {
    free(buf);
    return lr_error_set(err, LR_EIO, "%s: read error", path);
  }
  *out = lr_table_parse(buf, len, strcmp(path, "-") == 0 ? "<stdin>" : path, err);
  free(buf);
  return *out ? LR_OK : LR_EINVAL;
}

int lr_table_column(const lr_table *t, const char *name, size_t *col, lr_error *err)
{
  for (size_t j = 0; j < t->ncols; j++)
    if (strcmp(t->cells[j], name) == 0) {
      *col = j;
      return LR_OK;
    }
  char have[256] = "";
  size_t used = 0;
  for (size_t j = 0; j < t->ncols && used < sizeof have - 1; j++)
    used += (size_t)snprintf(have + used, sizeof have - used, "%s%s", j ? ", " : "", t->cells[j]);
  return lr_error_set(err, LR_EINVAL, "%s: no column '%s' (columns: %s)", t->name, name, have);
}

int lr_table_number(const lr_table *t, size_t row, size_t col, double *out, lr_error *err)
{
  const char *s = lr_table_cell(t, row, col);
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (s[0] == '\0')
    return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': empty cell", t->name,
                        lr_table_line(t, row), t->cells[col]);
  if (*end != '\0' || end == s || !isfinite(v))
    return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': '%s' is not a finite number", t->name,
                        lr_table_line(t, row), t->cells[col], s);
  *out = v;
  return LR_OK;
}

double lr_table_number_or_nan(const lr_table *t, size_t row, size_t col)
{
  const char *s = lr_table_cell(t, row, col);
  char *end;
  double v = strtod(s, &end);
  return end != s && !*end && isfinite(v) ? v : NAN;
}

int lr_table_keep(lr_table *t, const char *col_name, const char *value, lr_error *err)
{
  size_t col, kept = 0;
  if (lr_table_column(t, col_name, &col, err))
    return LR_EINVAL;
  for (size_t r = 0; r < t->nrows; r++) {
    char **row = t->cells + (r + 1) * t->ncols;
    if (strcmp(row[col], value) != 0) {
      for (size_t c = 0; c < t->ncols; c++)
        free(row[c]);
      continue;
    }
    if (kept != r) {
      memmove(t->cells + (kept + 1) * t->ncols, row, t->ncols * sizeof *row);
      t->lines[kept + 1] = t->lines[r + 1];
    }
    kept++;
  }
  t->nrows = kept;
  return LR_OK;
}
