/* Mutant files through inih. */
#include "pipeline/mutantfile.h"

#include "io/inivalue.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  lr_mutant *m;
  char first[LR_ERRLEN]; /* the first error, without its line */
} parse_ctx;

#define fail(c, ...) lr_ini_fail((c)->first, sizeof (c)->first, __VA_ARGS__)

/* path relative to the mutant file's directory (absolute paths as they are). */
static int relative(parse_ctx *c, const char *key, const char *value, char *out, size_t len)
{
  if (lr_ini_relative(c->m->path, value, out, len))
    return fail(c, "key '%s': %s", key, *value ? "path too long" : "empty path");
  return 1;
}

static int mutant_key(parse_ctx *c, const char *name, const char *value)
{
  lr_mutant *m = c->m;
  if (!strcmp(name, "name")) {
    size_t n = strlen(value);
    if (n == 0 || n >= sizeof m->name || strspn(value, "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ"
                                                       "0123456789_-.") != n)
      return fail(c, "key 'name': '%s' is not 1-63 letters, digits, '_', '-' or '.'", value);
    snprintf(m->name, sizeof m->name, "%s", value);
    return 1;
  }
  if (!strcmp(name, "single_ring"))
    return relative(c, name, value, m->single_ring, sizeof m->single_ring);
  if (!strcmp(name, "double_ring"))
    return relative(c, name, value, m->double_ring, sizeof m->double_ring);
  return fail(c, "key '%s': unknown key in [mutant] (name, single_ring, double_ring)", name);
}

static int simulation_key(parse_ctx *c, const char *name, const char *value)
{
  lr_mutant *m = c->m;
  char *end;
  errno = 0;
  double x = strtod(value, &end);
  int is_number = value[0] && !*end && isfinite(x) && errno != ERANGE;
  if (!strcmp(name, "base"))
    return relative(c, name, value, m->base, sizeof m->base);
  if (!strcmp(name, "replicates")) {
    if (!is_number || x != floor(x) || x < 1 || x > 100000)
      return fail(c, "key 'replicates': '%s' is not an integer in [1, 100000]", value);
    m->replicates = (int)x;
  } else if (!strcmp(name, "t_end_h")) {
    if (!is_number || !(x > 0))
      return fail(c, "key 't_end_h': '%s' is not a number > 0", value);
    m->t_end_h = x;
  } else if (!strcmp(name, "seed")) {
    if (!is_number || x != floor(x) || x < 0 || x > 4e18)
      return fail(c, "key 'seed': '%s' is not a non-negative integer", value);
    m->seed = strtoul(value, NULL, 10);
  } else
    return fail(c, "key '%s': unknown key in [simulation] (base, replicates, t_end_h, seed)", name);
  return 1;
}

static int handler(void *user, const char *section, const char *name, const char *raw)
{
  parse_ctx *c = user;
  char buf[4096];
  const char *value = lr_ini_clean(raw, buf, sizeof buf);
  if (!strcmp(section, "mutant"))
    return mutant_key(c, name, value);
  if (!strcmp(section, "simulation"))
    return simulation_key(c, name, value);
  return fail(c, "section [%s]: unknown section (mutant, simulation)", section);
}

int lr_mutant_read(const char *path, lr_mutant *m, lr_error *err)
{
  memset(m, 0, sizeof *m);
  snprintf(m->path, sizeof m->path, "%s", path);
  m->replicates = 16, m->t_end_h = 48, m->seed = 1;
  FILE *fp = fopen(path, "r");
  if (!fp)
    return lr_error_set(err, LR_EIO, "%s: %s", path, strerror(errno));
  parse_ctx c = {m, ""};
  int line = lr_ini_parse_file(fp, handler, &c, c.first, sizeof c.first);
  fclose(fp);
  if (line != 0)
    return lr_error_set(err, LR_EINVAL, "%s:%d: %s", path, line, c.first[0] ? c.first : "not a key = value line");
  if (!m->name[0] || !m->single_ring[0])
    return lr_error_set(err, LR_EINVAL, "%s: [mutant] needs %s", path,
                        !m->name[0] ? "name = NAME" : "single_ring = FILE (r_in_um, r_out_um, v_um_per_h)");
  return LR_OK;
}
