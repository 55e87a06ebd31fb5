/* gnuplot figures: data and script files, and gnuplot run in the output directory. */
#include "report/plot.h"

#include "io/atomic.h"
#include "report/external.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static int write_text(const char *dir, const char *name, const char *ext, const char *text, lr_error *err)
{
  char path[4200];
  snprintf(path, sizeof path, "%s/%s.%s", dir, name, ext);
  lr_atomic a;
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  fputs(text, a.fp);
  return lr_atomic_commit(&a, err);
}

int lr_plot_write(const char *dir, const char *name, const char *data, const char *script, lr_error *err)
{
  return write_text(dir, name, "dat", data, err) || write_text(dir, name, "gp", script, err) ? LR_EIO : LR_OK;
}

int lr_plot_render(const char *dir, const char *name, lr_error *err)
{
  char script[512];
  snprintf(script, sizeof script, "%s.gp", name);
  const char *argv[] = {"gnuplot", script, NULL}; /* its messages go to stderr */
  int st = lr_external_run(dir, argv, 0, "apt-get install gnuplot-nox", err);
  if (st == LR_EABSENT)
    lr_error_append(err, ": %s/%s.gp is ready to render", dir, name);
  else if (st)
    lr_error_append(err, " on %s.gp", name);
  return st;
}
