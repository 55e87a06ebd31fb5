/* gnuplot figures: data and script files, and gnuplot run in the output directory. */
#include "report/plot.h"

#include "io/atomic.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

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

int lr_plot_render(const char *dir, const char *name, char *why, size_t len)
{
  char script[512];
  snprintf(script, sizeof script, "%s.gp", name);
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    snprintf(why, len, "cannot start gnuplot: %s", strerror(errno));
    return -1;
  }
  if (pid == 0) { /* gnuplot's own messages go to stderr, the figure's name is in the caller's line */
    if (chdir(dir) == 0)
      execlp("gnuplot", "gnuplot", script, (char *)NULL);
    _exit(errno == ENOENT ? 127 : 126);
  }
  int status;
  if (waitpid(pid, &status, 0) < 0) {
    snprintf(why, len, "waiting for gnuplot: %s", strerror(errno));
    return -1;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
    return 0;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    snprintf(why, len, "gnuplot is not installed (apt-get install gnuplot-nox): %s/%s.gp is ready to render", dir,
             name);
    return 1;
  }
  snprintf(why, len, "gnuplot failed on %s/%s.gp (exit status %d)", dir, name,
           WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  return -1;
}
