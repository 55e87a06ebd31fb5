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

int lr_columns_groups(const lr_table *t, const char *value, const char *by, lr_groups *out,
                      lr_error *err)
{
  size_t vc, bc[LR_COLUMNS_MAXBY], nby = 0;
  out->g = NULL;
  out->k = out->missing = out->missing_line = 0;
  if (lr_table_column(t, value, &vc, err))
    return LR_EINVAL;
  for (const char *b = by; b && *b; nby++) { /* the grouping columns, comma-separated */
    size_t len = strcspn(b, ",");
    char name[256];
    if (nby == LR_COLUMNS_MAXBY || len == 0 || len >= sizeof name)
      return lr_error_set(err, LR_EINVAL, "grouping columns '%s': at most %d non-empty names", by, LR_COLUMNS_MAXBY);
    memcpy(name, b, len);
    name[len] = '\0';
    if (lr_table_column(t, name, &bc[nby], err))
      return LR_EINVAL;
    b += len + (b[len] == ',');
  }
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
    if (lr_table_number(t, r, vc, &v, err)) {
      lr_groups_free(out);
      return LR_EINVAL;
    }
    char key[1024] = "all";
    for (size_t j = 0; j < nby; j++) {
      const char *label = lr_table_cell(t, r, bc[j]);
      if (label[0] == '\0') {
        lr_groups_free(out);
        return lr_error_set(err, LR_EINVAL, "%s:%zu: column '%s': empty group label",
                            lr_table_name(t), lr_table_line(t, r), lr_table_header(t, bc[j]));
      }
      size_t used = j ? strlen(key) : 0;
      snprintf(key + used, sizeof key - used, "%s%s", j ? "/" : "", label);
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
