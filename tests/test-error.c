/* Status codes and messages: lr_error_set formats into the buffer (or accepts NULL) and returns
   the status; lr_error_append adds to the message within its length; lr_status_string names each
   status. */
#include "base/error.h"
#include "tap.h"

#include <string.h>

int main(void)
{
  lr_error err = {""};
  TAP_OK(lr_error_set(&err, LR_EIO, "%s:%d: %s", "f.csv", 3, "bad") == LR_EIO);
  TAP_OK(strcmp(err.msg, "f.csv:3: bad") == 0);
  TAP_OK(lr_error_set(NULL, LR_EINVAL, "nobody reads this") == LR_EINVAL);
  char longer[2 * LR_ERRLEN];
  memset(longer, 'x', sizeof longer - 1);
  longer[sizeof longer - 1] = '\0';
  lr_error_set(&err, LR_EINVAL, "%s", longer);
  TAP_OK(strlen(err.msg) == LR_ERRLEN - 1);
  TAP_OK(strcmp(lr_status_string(LR_OK), "ok") == 0);
  TAP_OK(strcmp(lr_status_string(LR_EINVAL), "bad input") == 0);
  TAP_OK(strcmp(lr_status_string(LR_ENOMEM), "out of memory") == 0);
  TAP_OK(strcmp(lr_status_string(LR_EIO), "file error") == 0);
  TAP_OK(strcmp(lr_status_string(LR_ENUM), "numerical failure") == 0);
  TAP_OK(strcmp(lr_status_string(LR_EABSENT), "not installed") == 0);
  TAP_OK(strcmp(lr_status_string(99), "unknown status") == 0);
  lr_error_set(&err, LR_EIO, "gnuplot failed");
  lr_error_append(&err, " on %s.gp", "maxwell");
  TAP_OK(strcmp(err.msg, "gnuplot failed on maxwell.gp") == 0);
  lr_error_set(&err, LR_EINVAL, "%s", longer);
  lr_error_append(&err, "%s", "more");
  TAP_OK(strlen(err.msg) == LR_ERRLEN - 1);
  lr_error_append(NULL, "%s", "nobody reads this");
  return tap_done();
}
