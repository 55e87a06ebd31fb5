/* A sweep's runs on disk: ID.h5.part while running, ID.h5 when whole, ID.failed for a failure. */
#include "sweep/sweeprun.h"

#include "io/atomic.h"
#include "runio/h5setup.h"
#include "runio/paramfile.h"
#include "runio/runfile.h"
#include "runio/runrecord.h"
#include "model/runloop.h"

#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

void lr_sweep_run_path(const lr_sweep *sw, const char *dir, int run, const char *suffix, char *buf, size_t len)
{
  char id[32];
  lr_sweep_run_id(sw, run, id, sizeof id);
  snprintf(buf, len, "%s/runs/%s%s", dir, id, suffix);
}

/* The seed and every parameter on one line: a failure record is of the sweep's run when its
   line is the same. */
static void fingerprint(const lr_params *p, unsigned long seed, char *buf, size_t len)
{
  size_t n = (size_t)snprintf(buf, len, "seed=%lu", seed);
  for (int k = 0; k < lr_param_nkeys && n < len; k++) {
    char v[64];
    lr_paramfile_format(p, &lr_param_keys[k], v, sizeof v);
    n += (size_t)snprintf(buf + n, len - n, " %s=%s", lr_param_keys[k].name, v);
  }
}

/* One line: tabs and newlines of a message would break the tables. */
static void one_line(char *s)
{
  for (; *s; s++)
    if (*s == '\t' || *s == '\n' || *s == '\r')
      *s = ' ';
}

static void set_failed(lr_sweep_result *res, const char *msg)
{
  res->ok = 0;
  snprintf(res->error, sizeof res->error, "%s", msg);
  one_line(res->error);
  snprintf(res->mode, sizeof res->mode, "-");
  for (int k = 0; k < LR_ANALYSIS_NSUMMARY; k++)
    res->summary[k] = NAN;
  res->dt_lambda = NAN;
}

static int record_failure(const char *path, const lr_sweep_result *res, const char *print, lr_error *err)
{
  lr_atomic a;
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  fprintf(a.fp, "%s\n%s\n", res->error, print);
  return lr_atomic_commit(&a, err);
}

typedef struct {
  lr_runfile *f;
  lr_run_record *rec;
} sinks;

static int both(lr_sim *s, void *user, lr_error *err)
{
  sinks *k = user;
  int st = lr_run_record_frame(k->rec, s, err); /* first: the file's frame clears the events */
  return st ? st : lr_runfile_frame(k->f, s, err);
}

/* Simulates and analyses into part; LR_EIO for a file error, another status for a failure of
   the run (message in fail). */
static int simulate(const lr_sweep *sw, const lr_params *p, unsigned long seed, const char *part,
                    const char *version, lr_sweep_result *res, lr_error *fail)
{
  lr_sim *s = lr_sim_alloc(p, seed, fail);
  if (!s) {
    char msg[LR_ERRLEN];
    snprintf(msg, sizeof msg, "%s", fail->msg);
    return lr_error_set(fail, LR_EINVAL, "initial tissue: %s", msg);
  }
  lr_run_record rec;
  lr_runfile *f = lr_runfile_create(part, s, version, fail);
  int st = f ? lr_run_record_init(&rec, s, fail) : LR_EIO;
  if (!st) {
    sinks k = {f, &rec};
    lr_run_hooks h = {both, &k, NULL};
    st = lr_sim_run(s, &h, fail);
  }
  if (f) {
    lr_error cerr;
    int cst = lr_runfile_close(f, s, st == LR_OK, &cerr);
    if (!st && cst)
      st = cst, *fail = cerr;
  }
  if (!st) {
    lr_analysis a;
    st = lr_analysis_run(&rec.run, &sw->kin, &a, fail);
    if (st) {
      char msg[LR_ERRLEN];
      snprintf(msg, sizeof msg, "%s", fail->msg);
      st = lr_error_set(fail, st == LR_EIO ? LR_ENUM : st, "kinematics: %s", msg);
    } else if (!(st = lr_analysis_store(part, &a, &sw->kin, fail))) {
      res->ok = 1;
      snprintf(res->mode, sizeof res->mode, "%s", lr_analysis_mode_text(&a));
      lr_analysis_summary(&a, res->summary);
      res->dt_lambda = s->stiffest_rate * p->dt_h;
    }
    lr_analysis_free(&a);
  }
  if (f)
    lr_run_record_free(&rec);
  lr_sim_free(s);
  return st;
}

static int differs(hid_t f, const lr_params *p, unsigned long seed, char *why, size_t len);

/* The run's dt times its stiffest rate at the end (NaN when /numerics lacks it). */
static double file_dt_lambda(hid_t f)
{
  double x;
  return lr_h5_attr(f, "/numerics", "dt_times_stiffest_rate", H5T_NATIVE_DOUBLE, &x) ? NAN : x;
}

/* 1 when path is a complete run file of p and seed; its dt_lambda in res. */
static int finished_run_of(const char *path, const lr_params *p, unsigned long seed, lr_sweep_result *res)
{
  lr_h5_setup();
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  int complete = 0;
  char why[512];
  int yes = f >= 0 && !lr_h5_attr(f, "/", "complete", H5T_NATIVE_INT, &complete) && complete == 1 &&
            !differs(f, p, seed, why, sizeof why);
  if (yes)
    res->dt_lambda = file_dt_lambda(f);
  if (f >= 0)
    H5Fclose(f);
  H5Eclear2(H5E_DEFAULT);
  return yes;
}

/* Copies file from to to; LR_EIO with the file's name in fail. */
static int copy_file(const char *from, const char *to, lr_error *fail)
{
  FILE *in = fopen(from, "rb"), *out = in ? fopen(to, "wb") : NULL;
  char buf[1 << 16];
  size_t n;
  int st = in && out ? LR_OK : lr_error_set(fail, LR_EIO, "%s: cannot copy to %s: %s", from, to, strerror(errno));
  while (!st && (n = fread(buf, 1, sizeof buf, in)) > 0)
    if (fwrite(buf, 1, n, out) != n)
      st = lr_error_set(fail, LR_EIO, "%s: cannot write: %s", to, strerror(errno));
  if (!st && ferror(in))
    st = lr_error_set(fail, LR_EIO, "%s: cannot read: %s", from, strerror(errno));
  if (out && fclose(out) && !st)
    st = lr_error_set(fail, LR_EIO, "%s: cannot write: %s", to, strerror(errno));
  if (in)
    fclose(in);
  return st;
}

/* A finished run analysed again with the sweep's kinematics, into part (a copy of final); its
   simulation is kept, res->dt_lambda already set. LR_EIO for a file error, another status when
   the analysis fails (message in fail). */
static int reanalyse(const lr_sweep *sw, const char *final, const char *part, lr_sweep_result *res, lr_error *fail)
{
  lr_run run;
  lr_analysis a;
  int st = copy_file(final, part, fail);
  if (!st)
    st = lr_run_read(part, &run, fail);
  if (!st) {
    if (!(st = lr_analysis_run(&run, &sw->kin, &a, fail)) && !(st = lr_analysis_store(part, &a, &sw->kin, fail))) {
      res->ok = 1;
      snprintf(res->mode, sizeof res->mode, "%s", lr_analysis_mode_text(&a));
      lr_analysis_summary(&a, res->summary);
    }
    lr_analysis_free(&a);
    lr_run_free(&run);
  }
  return st;
}

int lr_sweep_run_one(const lr_sweep *sw, const char *dir, int run, const char *version,
                     lr_sweep_result *res, lr_error *err)
{
  char part[4200], final[4200], failed[4200], print[8192];
  lr_sweep_run_path(sw, dir, run, ".h5.part", part, sizeof part);
  lr_sweep_run_path(sw, dir, run, ".h5", final, sizeof final);
  lr_sweep_run_path(sw, dir, run, ".failed", failed, sizeof failed);
  memset(res, 0, sizeof *res);
  unsigned long seed = lr_sweep_seed(sw, run);
  lr_params p;
  lr_error fail = {""};
  int st = lr_sweep_point_params(sw, run / sw->replicates, &p, &fail);
  fingerprint(&p, seed, print, sizeof print);
  int again = !st && sw->reanalyse && finished_run_of(final, &p, seed, res);
  if (!st)
    st = again ? reanalyse(sw, final, part, res, &fail) : simulate(sw, &p, seed, part, version, res, &fail);
  if (st && again) { /* the run stays as it was, and the sweep stops */
    remove(part);
    return lr_error_set(err, LR_EIO, "%s: analysed again: %s (the run is kept as it was)", final, fail.msg);
  }
  if (st == LR_EIO)
    return lr_error_set(err, LR_EIO, "%s", fail.msg);
  if (st) {
    remove(part);
    set_failed(res, fail.msg);
    remove(final);
    return record_failure(failed, res, print, err);
  }
  if (rename(part, final))
    return lr_error_set(err, LR_EIO, "%s: cannot rename to %s: %s", part, final, strerror(errno));
  remove(failed);
  return LR_OK;
}

int lr_sweep_record_failure(const lr_sweep *sw, const char *dir, int run, const char *msg, lr_error *err)
{
  char failed[4200], print[8192];
  lr_sweep_result res;
  lr_params p;
  lr_error ignored;
  lr_sweep_point_params(sw, run / sw->replicates, &p, &ignored);
  fingerprint(&p, lr_sweep_seed(sw, run), print, sizeof print);
  lr_sweep_run_path(sw, dir, run, ".failed", failed, sizeof failed);
  set_failed(&res, msg);
  return record_failure(failed, &res, print, err);
}

/* The first parameter of the file that differs from p (its name and both values in why);
   0 when all agree. */
static int differs(hid_t f, const lr_params *p, unsigned long seed, char *why, size_t len)
{
  unsigned long long fseed;
  if (lr_h5_attr(f, "/", "seed", H5T_NATIVE_ULLONG, &fseed) || fseed != seed) {
    snprintf(why, len, "seed %llu in the file, %lu in the sweep", fseed, seed);
    return 1;
  }
  lr_params got = *p;
  for (int k = 0; k < lr_param_nkeys; k++) {
    const lr_param_key *key = &lr_param_keys[k];
    char *base = (char *)&got + key->offset, text[32];
    int st;
    if (key->type == LR_KEY_REAL)
      st = lr_h5_attr(f, "/parameters", key->name, H5T_NATIVE_DOUBLE, base);
    else if (key->type == LR_KEY_INT)
      st = lr_h5_attr(f, "/parameters", key->name, H5T_NATIVE_INT, base);
    else
      st = lr_h5_attr_string(f, "/parameters", key->name, text, sizeof text) ||
           lr_paramfile_set_key(key->name, text, &got, NULL);
    char want[64], have[64];
    lr_paramfile_format(p, key, want, sizeof want);
    lr_paramfile_format(&got, key, have, sizeof have);
    if (st || memcmp((char *)&got + key->offset, (const char *)p + key->offset,
                     key->type == LR_KEY_REAL  ? sizeof(double)
                     : key->type == LR_KEY_INT ? sizeof(int)
                                               : sizeof(lr_geometry))) {
      snprintf(why, len, "parameter '%s' is %s in the file, %s in the sweep", key->name, st ? "missing" : have, want);
      return 1;
    }
  }
  return 0;
}

static int near(double a, double b) { return fabs(a - b) <= 1e-9 * (fabs(b) > 1 ? fabs(b) : 1); }

/* The first option of the file's /analysis that differs from kin (in why); 0 when all agree.
   The window is the summary's (from_h, to_h); a file without the other options (written before
   they were stored) is taken to have the sweep's. */
static int other_kinematics(hid_t f, const lr_analysis_options *kin, double t_end_h, const double *summary, char *why,
                            size_t len)
{
  double want[LR_ANALYSIS_NOPTIONS], got;
  lr_analysis_option_values(kin, want);
  for (int k = 0; k < LR_ANALYSIS_NOPTIONS; k++) {
    if (lr_h5_attr(f, "/analysis", lr_analysis_option_names[k], H5T_NATIVE_DOUBLE, &got)) {
      snprintf(why, len, "no %s in the file (an older analysis), %g in the sweep", lr_analysis_option_names[k],
               want[k]);
      return 1;
    }
    if (got != want[k]) {
      snprintf(why, len, "%s %g in the file, %g in the sweep", lr_analysis_option_names[k], got, want[k]);
      return 1;
    }
  }
  int c_from = lr_analysis_summary_column("from_h"), c_to = lr_analysis_summary_column("to_h");
  double from, to;
  lr_analysis_window_bounds(kin, t_end_h, &from, &to);
  if (!near(summary[c_from], from) || !near(summary[c_to], to)) {
    snprintf(why, len, "the window %g to %g h in the file, %g to %g h in the sweep", summary[c_from], summary[c_to],
             from, to);
    return 1;
  }
  return 0;
}

/* A finished run file: TODO when it is not one, -1 when its parameters or its analysis's
   options are not the sweep's. */
static int read_run(const char *path, const lr_params *p, unsigned long seed, const lr_analysis_options *kin,
                    int reanalyse, lr_sweep_result *res, lr_error *err)
{
  lr_h5_setup();
  hid_t f = H5Fopen(path, H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0)
    return LR_SWEEP_TODO;
  int complete = 0, state = LR_SWEEP_DONE, again = 0;
  char geometry[16], why[512];
  if (lr_h5_attr(f, "/", "complete", H5T_NATIVE_INT, &complete) || complete != 1 ||
      lr_h5_attr_string(f, "/", "geometry", geometry, sizeof geometry))
    state = LR_SWEEP_TODO;
  const char *lacks = NULL; /* a summary column an older analysis did not store */
  for (int k = 0; state == LR_SWEEP_DONE && k < LR_ANALYSIS_NSUMMARY; k++)
    if (lr_h5_attr(f, "/analysis", lr_analysis_summary_names[k], H5T_NATIVE_DOUBLE, &res->summary[k])) {
      if (k == 0)
        state = LR_SWEEP_TODO;
      else if (!lacks)
        lacks = lr_analysis_summary_names[k];
    }
  if (state == LR_SWEEP_DONE && differs(f, p, seed, why, sizeof why))
    state = -1, lr_error_set(err, LR_EINVAL, "%s: %s (remove it to run it again)", path, why);
  else if (state == LR_SWEEP_DONE &&
           (lacks || other_kinematics(f, kin, p->t_end_h, res->summary, why, sizeof why))) {
    if (lacks)
      snprintf(why, sizeof why, "no %s in the file (an older analysis)", lacks);
    if (reanalyse)
      state = LR_SWEEP_TODO, again = 1; /* lr_sweep_run_one analyses it again */
    else {
      char args[256];
      lr_analysis_option_args(kin, args, sizeof args);
      state = -1, lr_error_set(err, LR_EINVAL, "%s: analysed with other [kinematics] than the sweep's: %s (--reanalyse "
                               "or rheo-kin %s --write-h5%s analyses it again)", path, why, path, args);
    }
  }
  res->dt_lambda = file_dt_lambda(f);
  H5Fclose(f);
  H5Eclear2(H5E_DEFAULT);
  if (again) { /* a window the run cannot give stops the sweep now, before anything changes */
    double *time;
    int nf;
    lr_error e;
    if (lr_run_read_times(path, &time, &nf, &e) || lr_analysis_check_window(time, nf, kin, &e))
      state = -1, lr_error_set(err, LR_EINVAL, "%s: with the sweep's [kinematics]: %s", path, e.msg);
    free(time);
  }
  if (state == LR_SWEEP_DONE) {
    double m = res->summary[0];
    res->ok = 1;
    snprintf(res->mode, sizeof res->mode, "%s", isnan(m) ? geometry : lr_kin_mode_name((lr_mode)(int)m));
  }
  return state;
}

/* A failure record: TODO when unreadable, -1 when of other parameters. */
static int read_failure(const char *path, const char *print, lr_sweep_result *res, lr_error *err)
{
  FILE *fp = fopen(path, "r");
  if (!fp)
    return LR_SWEEP_TODO;
  static char line[2][16384];
  int n = 0;
  while (n < 2 && fgets(line[n], sizeof line[n], fp))
    line[n][strcspn(line[n], "\n")] = '\0', n++;
  fclose(fp);
  if (n < 2)
    return LR_SWEEP_TODO;
  if (strcmp(line[1], print))
    return lr_error_set(err, LR_EINVAL, "%s: a failure of other parameters or seed than the sweep's "
                        "(remove it to run it again)", path), -1;
  set_failed(res, line[0]);
  return LR_SWEEP_DONE;
}

int lr_sweep_run_state(const lr_sweep *sw, const char *dir, int run, lr_sweep_result *res, lr_error *err)
{
  char final[4200], failed[4200], print[8192];
  memset(res, 0, sizeof *res);
  lr_params p;
  lr_error ignored;
  unsigned long seed = lr_sweep_seed(sw, run);
  lr_sweep_point_params(sw, run / sw->replicates, &p, &ignored);
  lr_sweep_run_path(sw, dir, run, ".h5", final, sizeof final);
  lr_sweep_run_path(sw, dir, run, ".failed", failed, sizeof failed);
  if (access(final, F_OK) == 0)
    return read_run(final, &p, seed, &sw->kin, sw->reanalyse, res, err);
  fingerprint(&p, seed, print, sizeof print);
  return read_failure(failed, print, res, err);
}
