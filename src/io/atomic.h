/* Output files that appear whole or not at all: write to a temporary name, then rename. */
#ifndef LR_ATOMIC_H
#define LR_ATOMIC_H

#include "base/error.h"

#include <stdio.h>

typedef struct {
  FILE *fp;
  char tmp[4096];
  char path[4096];
} lr_atomic;

/* Opens a temporary file beside path for writing. */
int lr_atomic_open(lr_atomic *a, const char *path, lr_error *err);

/* Flushes and closes the temporary file and renames it to path; removes it on failure. */
int lr_atomic_commit(lr_atomic *a, lr_error *err);

/* Closes and removes the temporary file; path is left as it was. */
void lr_atomic_abort(lr_atomic *a);

/* Two files that appear together: opens both (neither is left open on failure), and commits a
   then b (a failed commit of a aborts b). */
int lr_atomic_open_pair(lr_atomic *a, const char *path_a, lr_atomic *b, const char *path_b, lr_error *err);
int lr_atomic_commit_pair(lr_atomic *a, lr_atomic *b, lr_error *err);

/* Creates directory path and its missing parents (as mkdir -p); an existing one is fine. */
int lr_mkdir_p(const char *path, lr_error *err);

#endif
