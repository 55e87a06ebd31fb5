/* Output files that appear whole or not at all. */
#include "io/atomic.h"

#include <errno.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int lr_atomic_open(lr_atomic *a, const char *path, lr_error *err)
{
  a->fp = NULL;
  if (snprintf(a->path, sizeof a->path, "%s", path) >= (int)sizeof a->path ||
      snprintf(a->tmp, sizeof a->tmp, "%s.tmp.XXXXXX", path) >= (int)sizeof a->tmp)
    return lr_error_set(err, LR_EIO, "%s: path too long", path);
  int fd = mkstemp(a->tmp);
  if (fd < 0)
    return lr_error_set(err, LR_EIO, "%s: cannot create: %s", path, strerror(errno));
  fchmod(fd, 0644);
  a->fp = fdopen(fd, "w");
  if (!a->fp) {
    close(fd);
    unlink(a->tmp);
    return lr_error_set(err, LR_EIO, "%s: cannot open: %s", path, strerror(errno));
  }
  return LR_OK;
}

int lr_atomic_commit(lr_atomic *a, lr_error *err)
{
  int bad = ferror(a->fp) | (fflush(a->fp) != 0);
  bad |= fclose(a->fp) != 0;
  a->fp = NULL;
  if (bad || rename(a->tmp, a->path) != 0) {
    int e = errno;
    unlink(a->tmp);
    return lr_error_set(err, LR_EIO, "%s: cannot write: %s", a->path, strerror(e));
  }
  return LR_OK;
}

void lr_atomic_abort(lr_atomic *a)
{
  if (a->fp)
    fclose(a->fp);
  a->fp = NULL;
  unlink(a->tmp);
}

int lr_atomic_open_pair(lr_atomic *a, const char *path_a, lr_atomic *b, const char *path_b, lr_error *err)
{
  if (lr_atomic_open(a, path_a, err))
    return LR_EIO;
  if (lr_atomic_open(b, path_b, err)) {
    lr_atomic_abort(a);
    return LR_EIO;
  }
  return LR_OK;
}

int lr_atomic_commit_pair(lr_atomic *a, lr_atomic *b, lr_error *err)
{
  if (lr_atomic_commit(a, err)) {
    lr_atomic_abort(b);
    return LR_EIO;
  }
  return lr_atomic_commit(b, err);
}

int lr_mkdir_p(const char *path, lr_error *err)
{
  char buf[4096];
  size_t n = strlen(path);
  if (n == 0 || n >= sizeof buf)
    return lr_error_set(err, LR_EIO, "'%s': not a directory name", path);
  memcpy(buf, path, n + 1);
  for (size_t i = 1; i <= n; i++)
    if (buf[i] == '/' || buf[i] == '\0') {
      char c = buf[i];
      buf[i] = '\0';
      if (mkdir(buf, 0777) && errno != EEXIST)
        return lr_error_set(err, LR_EIO, "%s: cannot create the directory: %s", buf, strerror(errno));
      buf[i] = c;
    }
  struct stat st;
  if (stat(path, &st) || !S_ISDIR(st.st_mode))
    return lr_error_set(err, LR_EIO, "%s: not a directory", path);
  return LR_OK;
}
