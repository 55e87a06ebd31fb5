/* Values of the project's INI files (parameter, sweep, mutant and calibration files, read with
   inih): the first error of a parse, a value without its trailing comment, paths relative to
   the file. */
#ifndef LR_INIVALUE_H
#define LR_INIVALUE_H

#include <ini.h>
#include <stddef.h>
#include <stdio.h>

#define LR_INI_MAX_CHARS (INI_MAX_LINE - 2) /* inih's line buffer holds the newline and a NUL */

/* ini_parse_file, but a line longer than LR_INI_MAX_CHARS (which inih would split into two)
   stops the parse as an error: its number is returned and why it failed put in first (len
   bytes). */
int lr_ini_parse_file(FILE *fp, ini_handler handler, void *user, char *first, size_t len);

/* Keeps the first error in first (len bytes; inih adds the line) and returns 0, inih's "stop". */
int lr_ini_fail(char *first, size_t len, const char *fmt, ...) __attribute__((format(printf, 3, 4)));

/* s without its leading and trailing blanks (in place). */
char *lr_ini_trim(char *s);

/* raw without a trailing comment (a '#' after a blank) and surrounding blanks, in buf. */
char *lr_ini_clean(const char *raw, char *buf, size_t len);

/* value made relative to the directory of file (an absolute value as it is) into out; -1 when it
   is empty or too long. */
int lr_ini_relative(const char *file, const char *value, char *out, size_t len);

#endif
