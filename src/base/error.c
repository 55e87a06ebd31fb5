/* Error reporting for the library: formatting of one-line messages. */
#include "base/error.h"

#include <stdarg.h>
#include <stdio.h>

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
