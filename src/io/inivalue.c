/* INI values: comments, blanks and relative paths. */
#include "io/inivalue.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

int lr_ini_parse_file(FILE *fp, ini_handler handler, void *user, char *first, size_t len)
{
  int line = 1, chars = 0, ch;
  while ((ch = getc(fp)) != EOF)
    if (ch == '\n')
      line++, chars = 0;
    else if (++chars > LR_INI_MAX_CHARS) {
      snprintf(first, len, "line longer than %d characters", LR_INI_MAX_CHARS);
      return line;
    }
  rewind(fp);
  return ini_parse_file(fp, handler, user);
}

int lr_ini_fail(char *first, size_t len, const char *fmt, ...)
{
  if (!first[0]) {
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(first, len, fmt, ap);
    va_end(ap);
  }
  return 0;
}

char *lr_ini_trim(char *s)
{
  while (isspace((unsigned char)*s))
    s++;
  size_t n = strlen(s);
  while (n > 0 && isspace((unsigned char)s[n - 1]))
    s[--n] = '\0';
  return s;
}

char *lr_ini_clean(const char *raw, char *buf, size_t len)
{
  snprintf(buf, len, "%s", raw);
  for (char *h = strchr(buf, '#'); h; h = strchr(h + 1, '#'))
    if (h > buf && isspace((unsigned char)h[-1])) {
      *h = '\0';
      break;
    }
  return lr_ini_trim(buf);
}

int lr_ini_relative(const char *file, const char *value, char *out, size_t len)
{
  const char *slash = strrchr(file, '/');
  if (!*value)
    return -1;
  int n = value[0] == '/' || !slash ? snprintf(out, len, "%s", value)
                                    : snprintf(out, len, "%.*s/%s", (int)(slash - file), file, value);
  return n < 0 || (size_t)n >= len ? -1 : 0;
}
