/* Parameter files: INI (inih) plus key=value overrides, checked against the model's key table;
   errors name the file, line and key. */
#ifndef LR_PARAMFILE_H
#define LR_PARAMFILE_H

#include "base/error.h"
#include "model/params.h"

#include <stdio.h>

/* Reads path (sections are optional and only group keys) over the current values of *p. A first
   key "base = FILE" (relative to path) reads FILE first, so path's keys override its. Unknown
   keys, malformed or out-of-range values are errors "FILE:LINE: key 'K': ...". */
int lr_paramfile_read(const char *path, lr_params *p, lr_error *err);

/* Applies one "key=value" override; errors are "key 'K': ..." or "'TEXT': not key=value". */
int lr_paramfile_set(const char *assignment, lr_params *p, lr_error *err);

/* Sets one key from its text; errors are "key 'K': ...". */
int lr_paramfile_set_key(const char *key, const char *value, lr_params *p, lr_error *err);

/* The value of a key as text (for attributes and echoing). */
void lr_paramfile_format(const lr_params *p, const lr_param_key *k, char *buf, size_t len);

/* Writes every key of p as a parameter file lr_paramfile_read reads back to the same values:
   "key = value" lines, each after a comment with the key's meaning. */
void lr_paramfile_write(FILE *fp, const lr_params *p);

#endif
