/* Error reporting for the library: a status code plus a one-line message the caller may print. */
#ifndef LR_ERROR_H
#define LR_ERROR_H

#include <stddef.h>

/* Status codes returned by library functions: 0 is success, every failure is positive. */
enum lr_status {
  LR_OK = 0,
  LR_EINVAL = 1, /* bad input: a value, a column */
  LR_ENOMEM = 2, /* allocation failed */
  LR_EIO = 3,    /* a file could not be read or written */
  LR_ENUM = 4,   /* a numerical failure: no convergence, a blow-up */
  LR_EABSENT = 5 /* an external program the library drives (gnuplot, pdflatex) is not installed */
};

/* A status's name: "ok", "bad input", "out of memory", "file error", "numerical failure", "not installed". */
const char *lr_status_string(int status);

#define LR_ERRLEN 512

/* A message buffer filled by a failing function; a function that succeeds leaves it as it was. */
typedef struct {
  char msg[LR_ERRLEN];
} lr_error;

/* Formats a message into err (when err is not NULL) and returns status, so that callers can
   write `return lr_error_set(err, LR_EINVAL, "...", ...)`. */
int lr_error_set(lr_error *err, int status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Appends to err's message (when err is not NULL), within its length. */
void lr_error_append(lr_error *err, const char *fmt, ...) __attribute__((format(printf, 2, 3)));

#endif
