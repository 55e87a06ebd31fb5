/* Calibration files through inih; parameter keys and bounds are checked against the key table. */
#include "calib/calibfile.h"

#include "io/inivalue.h"
#include "kin/analysis.h"
#include "model/params.h"
#include "runio/paramfile.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
  lr_calibration *c;
  char first[LR_ERRLEN];
} parse_ctx;

#define fail(p, ...) lr_ini_fail((p)->first, sizeof (p)->first, __VA_ARGS__)

/* Up to n numbers separated by sep; their count, -1 when one is not a finite number. */
static int numbers(const char *text, char sep, double *x, int n)
{
  char buf[256], *save = NULL, delim[2] = {sep, '\0'};
  int k = 0;
  snprintf(buf, sizeof buf, "%s", text);
  for (char *t = strtok_r(buf, delim, &save); t; t = strtok_r(NULL, delim, &save)) {
    char *end;
    errno = 0;
    if (k == n)
      return -1;
    x[k] = strtod(t, &end);
    while (isspace((unsigned char)*end))
      end++;
    if (end == t || *end || !isfinite(x[k]) || errno == ERANGE)
      return -1;
    k++;
  }
  return k;
}

static int relative(parse_ctx *p, const char *key, const char *value, char *out, size_t len)
{
  if (lr_ini_relative(p->c->path, value, out, len))
    return fail(p, "key '%s': %s", key, *value ? "path too long" : "empty path");
  return 1;
}

static int calibration_key(parse_ctx *p, const char *name, const char *value)
{
  lr_calibration *c = p->c;
  double x;
  if (!strcmp(name, "single_ring"))
    return relative(p, name, value, c->single_ring, sizeof c->single_ring);
  if (!strcmp(name, "base"))
    return relative(p, name, value, c->base, sizeof c->base);
  int ok = numbers(value, ',', &x, 1) == 1;
  if (!strcmp(name, "replicates") && ok && x == floor(x) && x >= 2 && x <= 10000)
    c->replicates = (int)x;
  else if (!strcmp(name, "evaluations") && ok && x == floor(x) && x >= 1 && x <= 10000)
    c->evaluations = (int)x;
  else if (!strcmp(name, "t_end_h") && ok && x > 0)
    c->t_end_h = x;
  else if (!strcmp(name, "seed") && ok && x == floor(x) && x >= 0 && x <= 4e18)
    c->seed = strtoul(value, NULL, 10);
  else if (!strcmp(name, "replicates") || !strcmp(name, "evaluations") || !strcmp(name, "t_end_h") ||
           !strcmp(name, "seed"))
    return fail(p, "key '%s': '%s' is out of range (replicates 2-10000, evaluations 1-10000, t_end_h > 0, "
                   "seed a non-negative integer)", name, value);
  else
    return fail(p, "key '%s': unknown key in [calibration] (single_ring, base, replicates, t_end_h, seed, "
                   "evaluations)", name);
  return 1;
}

static int parameter_key(parse_ctx *p, const char *name, const char *value)
{
  lr_calibration *c = p->c;
  const lr_param_key *k = lr_params_find(name);
  double x[3];
  int n = numbers(value, ':', x, 3);
  if (!k) {
    const char *near = lr_params_nearest(name);
    return fail(p, "key '%s': unknown parameter key%s%s%s", name, near ? " (did you mean '" : "", near ? near : "",
                near ? "'?)" : "");
  }
  if (k->type != LR_KEY_REAL)
    return fail(p, "key '%s': only real-valued keys can be searched", name);
  if (n < 2 || !(x[0] < x[1]) || (n == 3 && !(x[2] >= x[0] && x[2] <= x[1])))
    return fail(p, "key '%s': '%s' is not LOW:HIGH or LOW:HIGH:START with LOW < HIGH", name, value);
  if (x[0] < k->min || x[1] > k->max || (k->min_open && x[0] <= k->min))
    return fail(p, "key '%s': bounds %g:%g leave the key's range [%g, %g]", name, x[0], x[1], k->min, k->max);
  for (int j = 0; j < c->nparams; j++)
    if (!strcmp(c->param[j].key, name))
      return fail(p, "key '%s': given twice", name);
  if (c->nparams == LR_CALIB_MAXPARAMS)
    return fail(p, "key '%s': more than %d parameters", name, LR_CALIB_MAXPARAMS);
  lr_calib_param *q = &c->param[c->nparams++];
  snprintf(q->key, sizeof q->key, "%s", name);
  q->low = x[0], q->high = x[1], q->start = n == 3 ? x[2] : 0.5 * (x[0] + x[1]);
  return 1;
}

/* name = COLUMN[_ODR|_SDR] (a summary column) or frac_ODR. */
static int target_key(parse_ctx *p, const char *name, const char *value)
{
  lr_calibration *c = p->c;
  double x[3];
  if (c->ntargets == LR_CALIB_MAXTARGETS)
    return fail(p, "key '%s': more than %d targets", name, LR_CALIB_MAXTARGETS);
  lr_target *t = &c->target[c->ntargets];
  memset(t, 0, sizeof *t);
  snprintf(t->name, sizeof t->name, "%s", name);
  if (!strcmp(name, "frac_ODR"))
    t->kind = LR_TARGET_SHARE;
  else {
    static const char *const columns[] = {"v_mean", "v1", "v2", "tau_min", "tau_r2", "elongation",
                                          "tau_indirect_min", NULL};
    size_t len = strlen(name);
    const char *mode = "";
    if (len > 4 && (!strcmp(name + len - 4, "_ODR") || !strcmp(name + len - 4, "_SDR")))
      mode = name + len - 3, len -= 4;
    int k = 0;
    while (columns[k] && (strlen(columns[k]) != len || strncmp(columns[k], name, len)))
      k++;
    if (!columns[k])
      return fail(p, "key '%s': not a target (v_mean, v1, v2, tau_min, tau_r2, elongation, tau_indirect_min, "
                     "each alone or with _ODR or _SDR; frac_ODR)", name);
    t->kind = LR_TARGET_MEAN;
    snprintf(t->column, sizeof t->column, "%s", columns[k]);
    snprintf(t->mode, sizeof t->mode, "%s", mode);
  }
  if (numbers(value, ',', x, 3) != 3 || !(x[1] >= 0) || !(x[2] >= 1) || x[2] != floor(x[2]) ||
      (t->kind == LR_TARGET_SHARE && !(x[0] >= 0 && x[0] <= 1)))
    return fail(p, "key '%s': '%s' is not MEAN, SD, N (SD >= 0, N an integer >= 1; a share in [0, 1])", name, value);
  t->mean = x[0], t->sd = x[1], t->n = x[2];
  c->ntargets++;
  return 1;
}

/* COLUMN = MAX[, SHARE]: a numeric summary column of rheo-kin, dt_lambda or failed (a share). */
static int limit_key(parse_ctx *p, const char *name, const char *value)
{
  lr_calibration *c = p->c;
  double x;
  int share = !strcmp(name, "failed");
  if (!share && strcmp(name, "dt_lambda") && lr_analysis_summary_column(name) <= 0) /* 0 is the mode */
    return fail(p, "key '%s': not a limit (a numeric summary column such as n_t1, dt_lambda or failed)", name);
  double xs[2];
  int nx = numbers(value, ',', xs, 2);
  x = xs[0];
  if (nx < 1 || nx > 2 || !(x > 0) || (share && nx != 1))
    return fail(p, share ? "key '%s': '%s' is not a number > 0" : "key '%s': '%s' is not MAX > 0 or MAX, SHARE", name,
                value);
  if (nx == 2 && !(xs[1] > 0 && xs[1] < 1))
    return fail(p, "key '%s': the share of runs past %g, %g, is not in (0, 1)", name, x, xs[1]);
  for (int j = 0; j < c->nlimits; j++)
    if (!strcmp(c->limit[j].column, name))
      return fail(p, "key '%s': given twice", name);
  if (c->nlimits == LR_CALIB_MAXLIMITS)
    return fail(p, "key '%s': more than %d limits", name, LR_CALIB_MAXLIMITS);
  snprintf(c->limit[c->nlimits].column, sizeof c->limit[0].column, "%s", name);
  c->limit[c->nlimits].share = share;
  c->limit[c->nlimits].runs_share = nx == 2 ? xs[1] : 0;
  c->limit[c->nlimits++].max = x;
  return 1;
}

static int handler(void *user, const char *section, const char *name, const char *raw)
{
  parse_ctx *p = user;
  char buf[4096];
  const char *v = lr_ini_clean(raw, buf, sizeof buf);
  if (!strcmp(section, "calibration"))
    return calibration_key(p, name, v);
  if (!strcmp(section, "parameters"))
    return parameter_key(p, name, v);
  if (!strcmp(section, "targets"))
    return target_key(p, name, v);
  if (!strcmp(section, "limits"))
    return limit_key(p, name, v);
  return fail(p, "section [%s]: unknown section (calibration, parameters, targets, limits)", section);
}

int lr_calibration_read(const char *path, lr_calibration *c, lr_error *err)
{
  memset(c, 0, sizeof *c);
  snprintf(c->path, sizeof c->path, "%s", path);
  c->replicates = 8, c->t_end_h = 48, c->seed = 1, c->evaluations = 30;
  FILE *fp = fopen(path, "r");
  if (!fp)
    return lr_error_set(err, LR_EIO, "%s: %s", path, strerror(errno));
  parse_ctx p = {c, ""};
  int line = lr_ini_parse_file(fp, handler, &p, p.first, sizeof p.first);
  fclose(fp);
  if (line != 0)
    return lr_error_set(err, LR_EINVAL, "%s:%d: %s", path, line, p.first[0] ? p.first : "not a key = value line");
  if (c->nparams == 0 || c->ntargets == 0)
    return lr_error_set(err, LR_EINVAL, "%s: needs at least one [parameters] key and one [targets] key", path);
  return LR_OK;
}
