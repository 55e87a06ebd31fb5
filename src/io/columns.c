/* Numeric columns of a table, split into groups. */
#include "io/columns.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

void lr_groups_free(lr_groups *gs)
{
  if (!gs || !gs->g)
    return;
  for (size_t i = 0; i < gs->k; i++) {
    free(gs->g[i].name);
    free(gs->g[i].x);
  }
  free(gs->g);
  gs->g = NULL;
  gs->k = 0;
}

const lr_group *lr_groups_find(const lr_groups *gs, const char *name)
{
  for (size_t i = 0; i < gs->k; i++)
    if (strcmp(gs->g[i].name, name) == 0)
      return &gs->g[i];
  return NULL;
}

int lr_columns_by(const lr_table *t, const char *by, size_t *cols, size_t *n, lr_error *err)
{
  *n = 0;
  for (const char *b = by; b && *b; (*n)++) {
    size_t len = strcspn(b, ",");
    char name[256];
    if (*n == LR_COLUMNS_MAXBY || len == 0 || len >= sizeof name)
      return lr_error_set(err, LR_EINVAL, "grouping columns '%s': at most %d non-empty names", by, LR_COLUMNS_MAXBY);
    memcpy(name, b, len);
    name[len] = '\0';
    if (lr_table_column(t, name, &cols[*n], err))
      return LR_EINVAL;
    b += len + (b[len] == ',');
  }
  return LR_OK;
}

int lr_columns_label(const lr_table *t, const size_t *cols, size_t n, size_t r, char *buf, size_t len,
                     lr_error *err)
{
  snprintf(buf, len, "all");
  for (size_t j = 0; j < n; j++) {
    const char *label = lr_table_cell(t, r, cols[j]);
    if (label[0] == '\0')
      return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': empty group label", lr_table_name(t),
                          lr_table_line(t, r), lr_table_header(t, cols[j]));
    size_t used = j ? strlen(buf) : 0;
    snprintf(buf + used, len - used, "%s%s", j ? "/" : "", label);
  }
  return LR_OK;
}

int lr_columns_groups(const lr_table *t, const char *value, const char *by, lr_groups *out,
                      lr_error *err)
{
  size_t vc, bc[LR_COLUMNS_MAXBY], nby = 0;
  out->g = NULL;
  out->k = out->missing = out->missing_line = 0;
  if (lr_table_column(t, value, &vc, err) || lr_columns_by(t, by, bc, &nby, err))
    return LR_EINVAL;
  size_t nr = lr_table_nrows(t);
  if (nr == 0)
    return lr_error_set(err, LR_EINVAL, "%s: the table has no data rows", lr_table_name(t));
  out->g = calloc(nr, sizeof *out->g); /* at most one group per row */
  if (!out->g)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  for (size_t r = 0; r < nr; r++) {
    double v;
    const char *cell = lr_table_cell(t, r, vc);
    if (!strcmp(cell, "NaN") || !strcmp(cell, "nan") || !strcmp(cell, "NA")) {
      if (!out->missing++)
        out->missing_line = lr_table_line(t, r);
      continue;
    }
    char key[1024];
    if (lr_table_number(t, r, vc, &v, err) || lr_columns_label(t, bc, nby, r, key, sizeof key, err)) {
      lr_groups_free(out);
      return LR_EINVAL;
    }
    lr_group *g = (lr_group *)lr_groups_find(out, key);
    if (!g) {
      g = &out->g[out->k];
      g->name = strdup(key);
      g->x = malloc(nr * sizeof *g->x);
      if (!g->name || !g->x) {
        free(g->name);
        free(g->x);
        lr_groups_free(out);
        return lr_error_set(err, LR_ENOMEM, "out of memory");
      }
      out->k++;
    }
    g->x[g->n++] = v;
  }
  return LR_OK;
}
