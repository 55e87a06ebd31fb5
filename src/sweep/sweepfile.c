/* Sweep files through inih; values are checked against the parameter table as they are read. */
#include "sweep/sweepfile.h"

#include "io/inivalue.h"
#include "runio/paramfile.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  lr_sweep *sw;
  char first[LR_ERRLEN]; /* the first error, without its line */
} parse_ctx;

#define fail(c, ...) lr_ini_fail((c)->first, sizeof (c)->first, __VA_ARGS__)

/* A number for a [sweep] or [kinematics] key; -1 when value is not one. */
static int number(const char *value, double *out)
{
  char *end;
  errno = 0;
  *out = strtod(value, &end);
  return value[0] && !*end && isfinite(*out) && errno != ERANGE ? 0 : -1;
}

/* start:stop:step into values, stop included when the steps reach it (to 1e-9 of a step). */
static int expand_range(lr_sweep_axis *a, const char *text, char *why, size_t len)
{
  double x[3];
  char buf[128], *parts[3], *save = NULL;
  snprintf(buf, sizeof buf, "%s", text);
  int n = 0;
  for (char *t = strtok_r(buf, ":", &save); t && n < 3; t = strtok_r(NULL, ":", &save))
    parts[n++] = lr_ini_trim(t);
  if (n != 3 || number(parts[0], &x[0]) || number(parts[1], &x[1]) || number(parts[2], &x[2])) {
    snprintf(why, len, "'%s' is not a range start:stop:step", text);
    return LR_EINVAL;
  }
  double steps = (x[1] - x[0]) / x[2];
  if (!(x[2] != 0) || !(steps >= -1e-9) || !(steps < LR_SWEEP_MAXVALUES)) {
    snprintf(why, len, "range '%s' has no values or more than %d (the step goes from start to stop)",
             text, LR_SWEEP_MAXVALUES);
    return LR_EINVAL;
  }
  a->nvalues = (int)floor(steps + 1e-9) + 1;
  for (int k = 0; k < a->nvalues; k++)
    snprintf(a->values[k], sizeof a->values[k], "%.12g", x[0] + k * x[2]);
  return LR_OK;
}

/* A list "a, b, c" or a range into a's values, each checked as a value of the key. */
static int read_axis(lr_sweep_axis *a, const char *text, char *why, size_t len)
{
  a->nvalues = 0;
  if (strchr(text, ':')) {
    if (expand_range(a, text, why, len))
      return -1;
  } else {
    char buf[4096];
    snprintf(buf, sizeof buf, "%s", text);
    for (char *t = buf, *comma; t; t = comma ? comma + 1 : NULL) {
      if ((comma = strchr(t, ',')))
        *comma = '\0';
      t = lr_ini_trim(t);
      if (!*t) {
        snprintf(why, len, "%s", a->nvalues || comma ? "an empty value in the list" : "an empty list");
        return -1;
      }
      if (a->nvalues == LR_SWEEP_MAXVALUES || strlen(t) >= sizeof a->values[0]) {
        snprintf(why, len, "more than %d values or a value over 31 characters", LR_SWEEP_MAXVALUES);
        return -1;
      }
      snprintf(a->values[a->nvalues++], sizeof a->values[0], "%s", t);
    }
  }
  lr_params trial;
  lr_params_default(&trial);
  lr_error e;
  for (int k = 0; k < a->nvalues; k++)
    if (lr_paramfile_set_key(a->key, a->values[k], &trial, &e)) {
      snprintf(why, len, "%s", strchr(e.msg, ':') ? strchr(e.msg, ':') + 2 : e.msg);
      return -1;
    }
  return 0;
}

static int sweep_key(parse_ctx *c, const char *name, const char *value)
{
  lr_sweep *sw = c->sw;
  double x;
  if (!strcmp(name, "base")) {
    if (!*value)
      return fail(c, "key '%s': empty path", name);
    snprintf(sw->base, sizeof sw->base, "%s", value);
  } else if (!strcmp(name, "combine")) {
    if (strcmp(value, "grid") && strcmp(value, "zip"))
      return fail(c, "key 'combine': '%s' is not grid or zip", value);
    sw->zip = !strcmp(value, "zip");
  } else if (!strcmp(name, "replicates")) {
    if (number(value, &x) || x != floor(x) || x < 1 || x > 100000)
      return fail(c, "key 'replicates': '%s' is not an integer in [1, 100000]", value);
    sw->replicates = (int)x;
  } else if (!strcmp(name, "seed")) {
    if (number(value, &x) || x != floor(x) || x < 0 || x > 4e18)
      return fail(c, "key 'seed': '%s' is not a non-negative integer", value);
    sw->seed = strtoul(value, NULL, 10);
  } else
    return fail(c, "key '%s': unknown key in [sweep] (base, combine, replicates, seed)", name);
  return 1;
}

static int kinematics_key(parse_ctx *c, const char *name, const char *value)
{
  lr_analysis_options *o = &c->sw->kin;
  double x;
  if (number(value, &x))
    return fail(c, "key '%s': '%s' is not a number", name, value);
  if (!strcmp(name, "from_h"))
    o->from_h = x;
  else if (!strcmp(name, "to_h"))
    o->to_h = x;
  else if (!strcmp(name, "sigma_cells") && x > 0)
    o->sigma_cells = x;
  else if (!strcmp(name, "cutoff_sigmas") && x > 0)
    o->cutoff_sigmas = x;
  else if (!strcmp(name, "intercept") && (x == 0 || x == 1))
    o->intercept = (int)x;
  else if (!strcmp(name, "frame_links") && x >= 0 && x <= 1e6 && x == floor(x))
    o->frame_links = (int)x;
  else if (!strcmp(name, "sigma_cells") || !strcmp(name, "cutoff_sigmas") || !strcmp(name, "intercept") ||
           !strcmp(name, "frame_links"))
    return fail(c, "key '%s': '%s' is out of range (sigma_cells, cutoff_sigmas > 0; intercept 0 or 1; "
                   "frame_links a whole number >= 0)", name, value);
  else
    return fail(c, "key '%s': unknown key in [kinematics] (from_h, to_h, sigma_cells, cutoff_sigmas, "
                   "intercept, frame_links)", name);
  return 1;
}

/* A key named twice in [vary] and [set] together. */
static int seen(const lr_sweep *sw, const char *name)
{
  for (int k = 0; k < sw->naxes; k++)
    if (!strcmp(sw->axis[k].key, name))
      return 1;
  for (int k = 0; k < sw->nfixed; k++)
    if (!strcmp(sw->fixed_key[k], name))
      return 1;
  return 0;
}

static int handler(void *user, const char *section, const char *name, const char *raw)
{
  parse_ctx *c = user;
  lr_sweep *sw = c->sw;
  char why[LR_ERRLEN], text[4096];
  const char *value = lr_ini_clean(raw, text, sizeof text);
  if (!strcmp(section, "sweep"))
    return sweep_key(c, name, value);
  if (!strcmp(section, "kinematics"))
    return kinematics_key(c, name, value);
  if (strcmp(section, "vary") && strcmp(section, "set"))
    return fail(c, "section [%s]: unknown section (sweep, vary, set, kinematics)", section);
  if (!lr_params_find(name)) {
    const char *near = lr_params_nearest(name);
    return fail(c, "key '%s': unknown parameter key%s%s%s", name, near ? " (did you mean '" : "", near ? near : "",
                near ? "'?)" : "");
  }
  if (seen(sw, name))
    return fail(c, "key '%s': given twice in [vary] and [set]", name);
  if (sw->naxes == LR_SWEEP_MAXKEYS || sw->nfixed == LR_SWEEP_MAXKEYS)
    return fail(c, "key '%s': more than 16 keys in [%s]", name, section);
  if (!strcmp(section, "set")) {
    lr_params trial;
    lr_error e;
    lr_params_default(&trial);
    if (strlen(value) >= sizeof sw->fixed_value[0] || lr_paramfile_set_key(name, value, &trial, &e))
      return fail(c, "%s", strlen(value) >= sizeof sw->fixed_value[0] ? "value too long" : e.msg);
    snprintf(sw->fixed_key[sw->nfixed], sizeof sw->fixed_key[0], "%s", name);
    snprintf(sw->fixed_value[sw->nfixed++], sizeof sw->fixed_value[0], "%s", value);
    return 1;
  }
  lr_sweep_axis *a = &sw->axis[sw->naxes];
  snprintf(a->key, sizeof a->key, "%s", name);
  if (read_axis(a, value, why, sizeof why))
    return fail(c, "key '%s': %s", name, why);
  sw->naxes++;
  return 1;
}

/* The line of key in [section] of path, for errors found after parsing; 0 when not found. */
static int find_line(const char *path, const char *section, const char *key)
{
  FILE *fp = fopen(path, "r");
  if (!fp)
    return 0;
  char line[4096], cur[128] = "";
  int n = 0, found = 0;
  while (!found && fgets(line, sizeof line, fp)) {
    n++;
    char *t = lr_ini_trim(line);
    if (*t == '[') {
      char *e = strchr(t, ']');
      if (e)
        *e = '\0';
      snprintf(cur, sizeof cur, "%s", lr_ini_trim(t + 1));
    } else if (!strcmp(cur, section) && !strncmp(t, key, strlen(key)) &&
               (isspace((unsigned char)t[strlen(key)]) || t[strlen(key)] == '=' || t[strlen(key)] == ':'))
      found = n;
  }
  fclose(fp);
  return found;
}

int lr_sweep_read(const char *path, lr_sweep *sw, lr_error *err)
{
  memset(sw, 0, sizeof *sw);
  snprintf(sw->path, sizeof sw->path, "%s", path);
  sw->replicates = 1, sw->seed = 1;
  sw->kin = (lr_analysis_options)LR_ANALYSIS_PAPER;
  FILE *fp = fopen(path, "r");
  if (!fp)
    return lr_error_set(err, LR_EIO, "%s: %s", path, strerror(errno));
  parse_ctx c = {sw, ""};
  int line = lr_ini_parse_file(fp, handler, &c, c.first, sizeof c.first);
  fclose(fp);
  if (line != 0)
    return lr_error_set(err, LR_EINVAL, "%s:%d: %s", path, line, c.first[0] ? c.first : "not a key = value line");
  sw->npoints = 1;
  for (int k = 0; k < sw->naxes; k++) {
    int n = sw->axis[k].nvalues;
    if (sw->zip && n != sw->axis[0].nvalues)
      return lr_error_set(err, LR_EINVAL, "%s:%d: key '%s': %d values, but '%s' has %d (combine = zip "
                          "needs lists of equal length)", path, find_line(path, "vary", sw->axis[k].key),
                          sw->axis[k].key, n, sw->axis[0].key, sw->axis[0].nvalues);
    sw->npoints = sw->zip ? n : sw->npoints * n;
    if (sw->npoints > 1000000)
      return lr_error_set(err, LR_EINVAL, "%s: more than 10^6 points", path);
  }
  if ((long)sw->npoints * sw->replicates > 1000000)
    return lr_error_set(err, LR_EINVAL, "%s: more than 10^6 runs", path);
  if (sw->base[0] && sw->base[0] != '/') { /* relative to the sweep file */
    char rel[4096];
    const char *slash = strrchr(path, '/');
    snprintf(rel, sizeof rel, "%s", sw->base);
    if (slash && (size_t)(slash - path) + strlen(rel) + 2 > sizeof sw->base)
      return lr_error_set(err, LR_EINVAL, "%s: the base file's path is too long", path);
    if (slash)
      snprintf(sw->base, sizeof sw->base, "%.*s/%.*s", (int)(slash - path), path, 4000, rel);
  }
  lr_params_default(&sw->base_params);
  if (sw->base[0] && lr_paramfile_read(sw->base, &sw->base_params, err)) {
    char msg[LR_ERRLEN];
    snprintf(msg, sizeof msg, "%s", err->msg);
    return lr_error_set(err, LR_EINVAL, "%s:%d: base: %s", path, find_line(path, "sweep", "base"), msg);
  }
  return LR_OK;
}

int lr_sweep_set(lr_sweep *sw, const char *key, const char *value, lr_error *err)
{
  lr_params trial;
  lr_params_default(&trial);
  if (!lr_params_find(key)) {
    const char *near = lr_params_nearest(key);
    return lr_error_set(err, LR_EINVAL, "key '%s': unknown parameter key%s%s%s", key, near ? " (did you mean '" : "",
                        near ? near : "", near ? "'?)" : "");
  }
  for (int k = 0; k < sw->naxes; k++)
    if (!strcmp(sw->axis[k].key, key))
      return lr_error_set(err, LR_EINVAL, "key '%s': the sweep varies it", key);
  if (strlen(value) >= sizeof sw->fixed_value[0])
    return lr_error_set(err, LR_EINVAL, "key '%s': value too long", key);
  if (lr_paramfile_set_key(key, value, &trial, err))
    return LR_EINVAL;
  int k = 0;
  while (k < sw->nfixed && strcmp(sw->fixed_key[k], key))
    k++;
  if (k == LR_SWEEP_MAXKEYS)
    return lr_error_set(err, LR_EINVAL, "key '%s': more than %d fixed keys", key, LR_SWEEP_MAXKEYS);
  snprintf(sw->fixed_key[k], sizeof sw->fixed_key[0], "%s", key);
  snprintf(sw->fixed_value[k], sizeof sw->fixed_value[0], "%s", value);
  sw->nfixed += k == sw->nfixed;
  return LR_OK;
}

int lr_sweep_nruns(const lr_sweep *sw) { return sw->npoints * sw->replicates; }

void lr_sweep_point_index(const lr_sweep *sw, int point, int *idx)
{
  for (int k = sw->naxes - 1; k >= 0; k--) {
    int n = sw->axis[k].nvalues;
    idx[k] = sw->zip ? point : point % n;
    if (!sw->zip)
      point /= n;
  }
}

int lr_sweep_point_params(const lr_sweep *sw, int point, lr_params *p, lr_error *err)
{
  *p = sw->base_params;
  for (int k = 0; k < sw->nfixed; k++)
    if (lr_paramfile_set_key(sw->fixed_key[k], sw->fixed_value[k], p, err))
      return LR_EINVAL;
  int idx[LR_SWEEP_MAXKEYS];
  lr_sweep_point_index(sw, point, idx);
  for (int k = 0; k < sw->naxes; k++)
    if (lr_paramfile_set_key(sw->axis[k].key, sw->axis[k].values[idx[k]], p, err))
      return LR_EINVAL;
  return lr_params_check(p, err);
}

unsigned long lr_sweep_seed(const lr_sweep *sw, int run) { return sw->seed + (unsigned long)run; }

void lr_sweep_run_id(const lr_sweep *sw, int run, char *buf, size_t len)
{
  snprintf(buf, len, "p%03d-r%03d", run / sw->replicates, run % sw->replicates);
}
