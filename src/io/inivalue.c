/* INI values: comments, blanks and relative paths. */
#include "io/inivalue.h"

#include <ctype.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

typedef struct {
  FILE *fp;
  int line, too_long;
} line_reader;

/* fgets for inih, which stops at a line that fills its buffer without ending in it (inih would
   read the rest as a line of its own) and notes its number; one pass, so pipes work too. */
static char *read_line(char *str, int num, void *stream)
{
  line_reader *r = stream;
  if (!fgets(str, num, r->fp))
    return NULL;
  r->line++;
  size_t n = strlen(str);
  if (n + 1 == (size_t)num && str[n - 1] != '\n' && !feof(r->fp)) {
    r->too_long = r->line;
    return NULL;
  }
  return str;
}

int lr_ini_parse_file(FILE *fp, ini_handler handler, void *user, char *first, size_t len)
{
  line_reader r = {fp, 0, 0};
  int line = ini_parse_stream(read_line, &r, handler, user);
  if (line == 0 && r.too_long) {
    snprintf(first, len, "line longer than %d characters", LR_INI_MAX_CHARS);
    return r.too_long;
  }
  return line;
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
