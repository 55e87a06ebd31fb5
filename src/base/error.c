/* Error reporting for the library: formatting of one-line messages. */
#include "base/error.h"

#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int lr_error_set(lr_error *err, int status, const char *fmt, ...)
{
  if (err) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(err->msg, sizeof err->msg, fmt, ap);
    va_end(ap);
  }
  return status;
}

const char *lr_status_string(int status)
{
  static const char *const names[] = {"ok", "bad input", "out of memory", "file error",
                                      "numerical failure", "not installed"};
  return status >= 0 && status <= LR_EABSENT ? names[status] : "unknown status";
}

void lr_error_append(lr_error *err, const char *fmt, ...)
{
  if (!err)
    return;
  size_t n = strlen(err->msg);
  va_list ap;
  va_start(ap, fmt);
  vsnprintf(err->msg + n, sizeof err->msg - n, fmt, ap);
  va_end(ap);
}
