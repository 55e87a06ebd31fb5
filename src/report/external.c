/* External programs by fork and exec, waited for. */
#include "report/external.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

int lr_external_run(const char *dir, const char *const *argv, int quiet, const char *hint, lr_error *err)
{
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0)
    return lr_error_set(err, LR_EIO, "cannot start %s: %s", argv[0], strerror(errno));
  if (pid == 0) {
    if (quiet) {
      int fd = open("/dev/null", O_WRONLY);
      if (fd >= 0)
        dup2(fd, STDOUT_FILENO);
    }
    if (chdir(dir) == 0)
      execvp(argv[0], (char *const *)argv);
    _exit(errno == ENOENT ? 127 : 126);
  }
  int status;
  if (waitpid(pid, &status, 0) < 0)
    return lr_error_set(err, LR_EIO, "waiting for %s: %s", argv[0], strerror(errno));
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
    return LR_OK;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127)
    return lr_error_set(err, LR_EABSENT, "%s is not installed (%s)", argv[0], hint);
  return lr_error_set(err, LR_EIO, "%s failed in %s (exit status %d)", argv[0], dir,
                      WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
}

int lr_latex_render(const char *dir, const char *name, lr_error *err)
{
  char tex[512];
  snprintf(tex, sizeof tex, "%s.tex", name);
  const char *argv[] = {"pdflatex", "-interaction=nonstopmode", "-halt-on-error", tex, NULL};
  lr_error e = {""};
  int st = lr_external_run(dir, argv, 1, "apt-get install texlive-latex-recommended", &e);
  if (st == LR_OK)
    st = lr_external_run(dir, argv, 1, "", &e);
  if (st == LR_EIO)
    lr_error_append(&e, "; see %s/%s.log", dir, name);
  else if (st == LR_EABSENT)
    lr_error_append(&e, ": %s/%s.tex is ready to compile", dir, name);
  if (st && err)
    *err = e;
  return st;
}
