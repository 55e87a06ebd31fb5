/* Parameter files: INI parsing through inih, with range checks from the key table. */
#include "runio/paramfile.h"

#include "io/inivalue.h"

#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdlib.h>
#include <string.h>

/* Parses value for key into *p; fills why with the reason on failure. */
static int set_value(const lr_param_key *k, const char *value, lr_params *p, char *why, size_t len)
{
  char *base = (char *)p + k->offset, *end;
  if (k->type == LR_KEY_GEOMETRY) {
    for (int g = 0; g <= LR_GEOM_DISK; g++)
      if (strcmp(value, lr_pattern_geometry_name((lr_geometry)g)) == 0) {
        *(lr_geometry *)base = (lr_geometry)g;
        return LR_OK;
      }
    snprintf(why, len, "'%s' is not one of single, concentric, double, disk", value);
    return LR_EINVAL;
  }
  errno = 0;
  double v = strtod(value, &end);
  if (value[0] == '\0' || *end != '\0' || !isfinite(v) || errno == ERANGE) {
    snprintf(why, len, "'%s' is not a number", value);
    return LR_EINVAL;
  }
  if (k->type == LR_KEY_INT && v != floor(v)) {
    snprintf(why, len, "'%s' is not an integer", value);
    return LR_EINVAL;
  }
  if (v < k->min || v > k->max || (k->min_open && v == k->min)) {
    snprintf(why, len, "%s is outside the allowed range %s%g, %g]", value, k->min_open ? "(" : "[",
             k->min, k->max);
    return LR_EINVAL;
  }
  if (k->type == LR_KEY_INT)
    *(int *)base = (int)v;
  else
    *(double *)base = v;
  return LR_OK;
}

enum { MAX_BASE_DEPTH = 8 };

typedef struct {
  lr_params *p;
  const char *path;
  int depth;             /* bases read on the way to this file */
  int nkeys;             /* keys set so far */
  char first[LR_ERRLEN]; /* the first error, without its line */
} parse_ctx;

static int read_file(const char *path, lr_params *p, int depth, lr_error *err);

/* base = FILE: that file's keys first (path relative to this file), this file's over them. */
static int read_base(parse_ctx *c, const char *value)
{
  char path[4096], clean[4096];
  lr_error err = {0};
  value = lr_ini_clean(value, clean, sizeof clean);
  if (c->nkeys > 0)
    return lr_ini_fail(c->first, sizeof c->first, "key 'base': must come before every other key");
  if (lr_ini_relative(c->path, value, path, sizeof path))
    return lr_ini_fail(c->first, sizeof c->first, "key 'base': '%s' is empty or too long a path", value);
  if (c->depth + 1 >= MAX_BASE_DEPTH)
    return lr_ini_fail(c->first, sizeof c->first, "key 'base': more than %d nested bases (a cycle?)",
                       MAX_BASE_DEPTH);
  if (read_file(path, c->p, c->depth + 1, &err))
    return lr_ini_fail(c->first, sizeof c->first, "base: %s", err.msg);
  c->nkeys++;
  return 1;
}

static int handler(void *user, const char *section, const char *name, const char *value)
{
  parse_ctx *c = user;
  (void)section;
  if (strcmp(name, "base") == 0)
    return read_base(c, value);
  const lr_param_key *k = lr_params_find(name);
  char why[256];
  if (!k) {
    const char *near = lr_params_nearest(name);
    if (!c->first[0])
      snprintf(c->first, sizeof c->first, "key '%s': unknown key%s%s%s", name, near ? " (did you mean '" : "",
               near ? near : "", near ? "'?)" : "");
    return 0;
  }
  if (set_value(k, value, c->p, why, sizeof why)) {
    if (!c->first[0])
      snprintf(c->first, sizeof c->first, "key '%s': %s", name, why);
    return 0;
  }
  c->nkeys++;
  return 1;
}

static int read_file(const char *path, lr_params *p, int depth, lr_error *err)
{
  FILE *fp = fopen(path, "r");
  if (!fp)
    return lr_error_set(err, LR_EIO, "%s: %s", path, strerror(errno));
  lr_params trial = *p;
  parse_ctx c = {&trial, path, depth, 0, ""};
  int line = lr_ini_parse_file(fp, handler, &c, c.first, sizeof c.first);
  fclose(fp);
  if (line != 0)
    return lr_error_set(err, LR_EINVAL, "%s:%d: %s", path, line,
                        c.first[0] ? c.first : "not a key = value line");
  if (lr_params_check(&trial, err)) {
    char msg[LR_ERRLEN];
    snprintf(msg, sizeof msg, "%s", err->msg);
    return lr_error_set(err, LR_EINVAL, "%s: %s", path, msg);
  }
  *p = trial;
  return LR_OK;
}

int lr_paramfile_read(const char *path, lr_params *p, lr_error *err)
{
  return read_file(path, p, 0, err);
}

int lr_paramfile_set_key(const char *key, const char *value, lr_params *p, lr_error *err)
{
  const lr_param_key *k = lr_params_find(key);
  const char *near = k ? NULL : lr_params_nearest(key);
  if (!k)
    return lr_error_set(err, LR_EINVAL, "key '%s': unknown key%s%s%s", key, near ? " (did you mean '" : "",
                        near ? near : "", near ? "'?)" : "");
  char why[256];
  if (set_value(k, value, p, why, sizeof why))
    return lr_error_set(err, LR_EINVAL, "key '%s': %s", key, why);
  return LR_OK;
}

int lr_paramfile_set(const char *assignment, lr_params *p, lr_error *err)
{
  const char *eq = strchr(assignment, '=');
  if (!eq || eq == assignment)
    return lr_error_set(err, LR_EINVAL, "'%s': not key=value", assignment);
  char key[128];
  size_t n = (size_t)(eq - assignment);
  if (n >= sizeof key)
    n = sizeof key - 1;
  memcpy(key, assignment, n);
  key[n] = '\0';
  while (n > 0 && key[n - 1] == ' ')
    key[--n] = '\0';
  const char *value = eq + 1;
  while (*value == ' ')
    value++;
  return lr_paramfile_set_key(key, value, p, err);
}

void lr_paramfile_format(const lr_params *p, const lr_param_key *k, char *buf, size_t len)
{
  const char *base = (const char *)p + k->offset;
  if (k->type == LR_KEY_GEOMETRY)
    snprintf(buf, len, "%s", lr_pattern_geometry_name(*(const lr_geometry *)base));
  else if (k->type == LR_KEY_INT)
    snprintf(buf, len, "%d", *(const int *)base);
  else
    snprintf(buf, len, "%.15g", *(const double *)base);
}

/* A key's doc as comment lines of at most 98 characters, folded at spaces: inih reads lines of
   at most 200 (INI_MAX_LINE) and takes the rest of a longer one for a line of its own. */
static void write_doc(FILE *fp, const char *doc)
{
  const size_t width = 96;
  while (*doc) {
    size_t n = strlen(doc);
    if (n > width) {
      n = width;
      while (n > 0 && doc[n] != ' ')
        n--;
      n = n > 0 ? n : width;
    }
    fprintf(fp, "# %.*s\n", (int)n, doc);
    doc += n;
    while (*doc == ' ')
      doc++;
  }
}

void lr_paramfile_write(FILE *fp, const lr_params *p)
{
  for (int k = 0; k < lr_param_nkeys; k++) {
    char buf[64];
    lr_paramfile_format(p, &lr_param_keys[k], buf, sizeof buf);
    write_doc(fp, lr_param_keys[k].doc);
    fprintf(fp, "%s = %s\n", lr_param_keys[k].name, buf);
  }
}
