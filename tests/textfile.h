/* Test inputs written as text files. */
#ifndef LR_TESTS_TEXTFILE_H
#define LR_TESTS_TEXTFILE_H

#include <stdio.h>

/* Writes text to path (replacing it). */
__attribute__((unused)) static void write_text(const char *path, const char *text)
{
  FILE *fp = fopen(path, "w");
  fputs(text, fp);
  fclose(fp);
}

/* Writes text to dir/name and returns the path (static: the next call overwrites it). */
__attribute__((unused)) static const char *text_file(const char *dir, const char *name, const char *text)
{
  static char path[512];
  snprintf(path, sizeof path, "%s/%s", dir, name);
  write_text(path, text);
  return path;
}

#endif
