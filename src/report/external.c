/* External programs by fork and exec, waited for. */
#include "report/external.h"

#include <errno.h>
#include <fcntl.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

int lr_external_run(const char *dir, const char *const *argv, int quiet, const char *hint, char *why, size_t len)
{
  fflush(NULL);
  pid_t pid = fork();
  if (pid < 0) {
    snprintf(why, len, "cannot start %s: %s", argv[0], strerror(errno));
    return -1;
  }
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
  if (waitpid(pid, &status, 0) < 0) {
    snprintf(why, len, "waiting for %s: %s", argv[0], strerror(errno));
    return -1;
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0)
    return 0;
  if (WIFEXITED(status) && WEXITSTATUS(status) == 127) {
    snprintf(why, len, "%s is not installed (%s)", argv[0], hint);
    return 1;
  }
  snprintf(why, len, "%s failed in %s (exit status %d)", argv[0], dir,
           WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status));
  return -1;
}

int lr_latex_render(const char *dir, const char *name, char *why, size_t len)
{
  char tex[512];
  snprintf(tex, sizeof tex, "%s.tex", name);
  const char *argv[] = {"pdflatex", "-interaction=nonstopmode", "-halt-on-error", tex, NULL};
  int st = lr_external_run(dir, argv, 1, "apt-get install texlive-latex-recommended", why, len);
  if (st == 0)
    st = lr_external_run(dir, argv, 1, "", why, len);
  if (st < 0)
    snprintf(why + strlen(why), len - strlen(why), "; see %s/%s.log", dir, name);
  else if (st > 0)
    snprintf(why + strlen(why), len - strlen(why), ": %s/%s.tex is ready to compile", dir, name);
  return st;
}
