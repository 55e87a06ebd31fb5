/* A sweep on local cores: one child process per run, at most jobs at once. */
#include "sweep/sweeplocal.h"

#include "io/atomic.h"
#include "sweep/sweeptable.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

/* The exit statuses of a run's process. */
enum { RUN_OK = 0, RUN_FAILED = 1, RUN_IO = 3 };

int lr_sweep_pending(const lr_sweep *sw, const char *dir, int k, int n, lr_sweep_result *res, int *todo,
                     int *ntodo, int *nmine, int *nfailed, lr_error *err)
{
  *ntodo = *nmine = *nfailed = 0;
  for (int r = 0; r < lr_sweep_nruns(sw); r++) {
    if (r % n != k - 1)
      continue;
    ++*nmine;
    int s = lr_sweep_run_state(sw, dir, r, &res[r], err);
    if (s < 0)
      return LR_EINVAL;
    if (s == LR_SWEEP_TODO)
      todo[(*ntodo)++] = r;
    else
      *nfailed += !res[r].ok;
  }
  return LR_OK;
}

/* The child: one run, its outcome as the exit status. */
static void run_child(const lr_sweep *sw, const char *dir, int run, const char *version)
{
  lr_sweep_result res;
  lr_error e;
  int st = lr_sweep_run_one(sw, dir, run, version, &res, &e);
  if (st)
    fprintf(stderr, "\n%s\n", e.msg);
  _exit(st ? RUN_IO : res.ok ? RUN_OK : RUN_FAILED);
}

/* Handles the end of the child in slot k: a killed run is recorded as failed. */
static int reap(const lr_sweep *sw, const char *dir, int run, int status, lr_sweep_on_finished cb, void *user,
                lr_error *err)
{
  int st = LR_OK;
  if (WIFSIGNALED(status)) {
    char msg[64];
    snprintf(msg, sizeof msg, "the run's process was killed by signal %d", WTERMSIG(status));
    st = lr_sweep_record_failure(sw, dir, run, msg, err);
  } else if (WEXITSTATUS(status) != RUN_OK && WEXITSTATUS(status) != RUN_FAILED)
    st = lr_error_set(err, LR_EIO, "a run could not write its files (see above)");
  if (cb)
    cb(run, WIFEXITED(status) && WEXITSTATUS(status) == RUN_OK, user);
  return st;
}

int lr_sweep_run_local(const lr_sweep *sw, const char *dir, const int *todo, int n, int jobs,
                       const char *version, lr_sweep_on_finished on_finished, void *user, lr_error *err)
{
  pid_t *pid = calloc((size_t)jobs, sizeof *pid);
  int *slot_run = calloc((size_t)jobs, sizeof *slot_run), next = 0, running = 0, st = LR_OK;
  if (!pid || !slot_run) {
    free(pid), free(slot_run);
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  }
  fflush(NULL);
  while (running > 0 || (next < n && !st)) {
    for (int k = 0; k < jobs && next < n && !st; k++) {
      if (pid[k])
        continue;
      pid_t c = fork();
      if (c < 0) {
        st = lr_error_set(err, LR_EIO, "cannot start a run: fork: %s", strerror(errno));
        break;
      }
      if (c == 0)
        run_child(sw, dir, todo[next], version);
      pid[k] = c, slot_run[k] = todo[next++], running++;
    }
    if (!running)
      break;
    int status;
    pid_t c = wait(&status);
    if (c < 0) {
      st = lr_error_set(err, LR_EIO, "wait: %s", strerror(errno));
      break;
    }
    for (int k = 0; k < jobs; k++)
      if (pid[k] == c) {
        pid[k] = 0, running--;
        lr_error e;
        if (reap(sw, dir, slot_run[k], status, on_finished, user, &e) && !st)
          st = LR_EIO, *err = e;
      }
  }
  free(pid), free(slot_run);
  return st;
}

int lr_sweep_write_tables(const lr_sweep *sw, const char *dir, lr_sweep_result *res, int *nfailed, lr_error *err)
{
  *nfailed = 0;
  for (int r = 0; r < lr_sweep_nruns(sw); r++) {
    lr_error e = {""};
    if (lr_sweep_run_state(sw, dir, r, &res[r], &e) != LR_SWEEP_DONE) {
      char id[32];
      lr_sweep_run_id(sw, r, id, sizeof id);
      return lr_error_set(err, LR_EIO, "run %s: no finished run file after it ran%s%s", id, e.msg[0] ? ": " : "",
                          e.msg);
    }
    *nfailed += !res[r].ok;
  }
  char summary[4200], points[4200];
  snprintf(summary, sizeof summary, "%s/summary.tsv", dir);
  snprintf(points, sizeof points, "%s/points.tsv", dir);
  if (lr_sweep_write_summary(sw, res, summary, err) || lr_sweep_write_points(sw, res, points, err))
    return LR_EIO;
  return LR_OK;
}

int lr_sweep_execute(const lr_sweep *sw, const char *dir, int jobs, const char *version,
                     lr_sweep_on_finished on_finished, void *user, lr_sweep_result *res, int *nfailed,
                     lr_error *err)
{
  int nruns = lr_sweep_nruns(sw), ntodo, nmine, st;
  int *todo = malloc((size_t)nruns * sizeof *todo);
  char path[4200];
  if (!todo)
    return lr_error_set(err, LR_ENOMEM, "out of memory for %d runs", nruns);
  snprintf(path, sizeof path, "%s/runs", dir);
  if (!(st = lr_mkdir_p(path, err)) &&
      !(st = lr_sweep_pending(sw, dir, 1, 1, res, todo, &ntodo, &nmine, nfailed, err))) {
    snprintf(path, sizeof path, "%s/commands.sh", dir);
    if (!(st = lr_sweep_write_commands(sw, dir, path, err)) &&
        !(st = lr_sweep_run_local(sw, dir, todo, ntodo, jobs, version, on_finished, user, err)))
      st = lr_sweep_write_tables(sw, dir, res, nfailed, err);
  }
  free(todo);
  return st;
}
