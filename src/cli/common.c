/* Helpers shared by the programs. */
#include "cli/common.h"

#include "config.h"

#include <errno.h>
#include <getopt.h>
#include <gsl/gsl_errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

int lr_cli_standard_option(const char *prog, int c, char **argv, void (*usage)(FILE *))
{
  switch (c) {
  case 'h':
  case LR_CLI_O_HELP: usage(stdout); return LR_EXIT_OK;
  case LR_CLI_O_VERSION: puts(PACKAGE_STRING); return LR_EXIT_OK;
  case ':': return lr_cli_fail(prog, LR_EXIT_USAGE, "option %s needs a value", argv[optind - 1]);
  default: return lr_cli_fail(prog, LR_EXIT_USAGE, "unknown option '%s'", argv[optind - 1]);
  }
}

int lr_cli_exit_code(int status)
{
  switch (status) {
  case LR_OK: return LR_EXIT_OK;
  case LR_EIO: return LR_EXIT_IO;
  case LR_EUSAGE: return LR_EXIT_USAGE;
  default: return LR_EXIT_DATA;
  }
}

int lr_cli_fail(const char *prog, int code, const char *fmt, ...)
{
  va_list ap;
  fprintf(stderr, "%s: ", prog);
  va_start(ap, fmt);
  vfprintf(stderr, fmt, ap);
  va_end(ap);
  fputc('\n', stderr);
  return code;
}

int lr_cli_double(const char *opt, const char *s, double *out, lr_error *err)
{
  char *end;
  errno = 0;
  double v = strtod(s, &end);
  if (s[0] == '\0' || *end != '\0' || !isfinite(v) || errno == ERANGE)
    return lr_error_set(err, LR_EUSAGE, "option %s: '%s' is not a finite number", opt, s);
  *out = v;
  return LR_OK;
}

int lr_cli_ulong(const char *opt, const char *s, unsigned long *out, lr_error *err)
{
  char *end;
  errno = 0;
  unsigned long v = strtoul(s, &end, 10);
  if (s[0] == '\0' || s[0] == '-' || *end != '\0' || errno == ERANGE)
    return lr_error_set(err, LR_EUSAGE, "option %s: '%s' is not a non-negative integer", opt, s);
  *out = v;
  return LR_OK;
}

int lr_cli_summary(const char *s, lr_summary *out, lr_error *err)
{
  char *end;
  double v[3];
  const char *p = s;
  for (int i = 0; i < 3; i++) {
    errno = 0;
    v[i] = strtod(p, &end);
    if (end == p || !isfinite(v[i]) || (i < 2 ? *end != ',' : *end != '\0'))
      return lr_error_set(err, LR_EUSAGE, "summary '%s' is not MEAN,SD,N", s);
    p = end + 1;
  }
  if (v[1] < 0 || v[2] < 1 || v[2] != floor(v[2]))
    return lr_error_set(err, LR_EUSAGE, "summary '%s': SD must be >= 0 and N an integer >= 1", s);
  out->mean = v[0];
  out->sd = v[1];
  out->n = v[2];
  return LR_OK;
}

int lr_cli_split_names(const char *s, char **buf, const char **names, int max)
{
  *buf = strdup(s);
  if (!*buf)
    return -1;
  int n = 0;
  for (char *tok = *buf, *next; tok; tok = next) {
    next = strchr(tok, ',');
    if (next)
      *next++ = '\0';
    if (tok[0] == '\0' || n == max)
      return -1;
    names[n++] = tok;
  }
  return n;
}

void lr_cli_init(void) { gsl_set_error_handler_off(); }

int lr_cli_repeated(unsigned char *seen, int c, const int *repeatable, const struct option *list, lr_error *err)
{
  if (c < 0 || c >= 256 + LR_CLI_MAXOPTS || c == ':' || c == '?')
    return 0;
  for (; repeatable && *repeatable; repeatable++)
    if (*repeatable == c)
      return 0;
  if (!seen[c]++)
    return 0;
  const char *name = NULL;
  for (; list->name; list++)
    if (list->val == c)
      name = list->name;
  if (name)
    lr_error_set(err, LR_EUSAGE, "option --%s given twice", name);
  else
    lr_error_set(err, LR_EUSAGE, "option -%c given twice", c);
  return 1;
}

int lr_cli_input_dir_jobs(const char *prog, int argc, char **argv, void (*usage)(FILE *), const char *what,
                          const char **input, const char **dir, int *jobs, int *quiet)
{
  enum { O_JOBS = 256, O_QUIET };
  static const struct option longopts[] = {{"output", required_argument, 0, 'o'},
                                           {"jobs", required_argument, 0, O_JOBS},
                                           {"quiet", no_argument, 0, O_QUIET},
                                           LR_CLI_STANDARD_OPTIONS,
                                           {0, 0, 0, 0}};
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  unsigned long j = ncpu > 0 ? (unsigned long)ncpu : 1;
  unsigned char seen[LR_CLI_MAXOPTS + 256] = {0};
  lr_error err = {""};
  int c;
  *dir = NULL, *quiet = 0;
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":o:h", longopts, NULL)) != -1) {
    if (lr_cli_repeated(seen, c, (const int[]){0}, longopts, &err))
      return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
    switch (c) {
    case 'o': *dir = optarg; break;
    case O_JOBS:
      if (lr_cli_ulong("--jobs", optarg, &j, &err) || j < 1 || j > 4096)
        return lr_cli_fail(prog, LR_EXIT_USAGE, "option --jobs: '%s' is not an integer in [1, 4096]", optarg);
      break;
    case O_QUIET: *quiet = 1; break;
    default: return lr_cli_standard_option(prog, c, argv, usage);
    }
  }
  if (argc - optind != 1)
    return argc == optind ? lr_cli_fail(prog, LR_EXIT_USAGE, "give one %s (try --help)", what)
                          : lr_cli_fail(prog, LR_EXIT_USAGE, "unexpected argument '%s'", argv[optind + 1]);
  if (!*dir)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "give the output directory with -o DIR");
  *input = argv[optind], *jobs = (int)j;
  return -1;
}
