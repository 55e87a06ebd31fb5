/* Helpers shared by the programs: exit codes, option value parsing, one-line errors. */
#ifndef LR_CLI_COMMON_H
#define LR_CLI_COMMON_H

#include "base/error.h"
#include "stats/ttest.h"

#include <getopt.h>
#include <stdio.h>

/* Exit codes of every program (documented in each --help). */
enum {
  LR_EXIT_OK = 0,
  LR_EXIT_DATA = 1,  /* bad input data or a failed computation */
  LR_EXIT_USAGE = 2, /* unknown option, missing or malformed argument */
  LR_EXIT_IO = 3     /* a file could not be read or written */
};

/* The programs' own status beside the library's (base/error.h): the command line is wrong. */
enum { LR_EUSAGE = 16 };

/* What every program does first: GSL reports errors by status instead of aborting (the
   library checks every status). */
void lr_cli_init(void);

/* getopt values of the long options every program takes (--help, --version). */
enum { LR_CLI_O_HELP = 1000, LR_CLI_O_VERSION };
#define LR_CLI_STANDARD_OPTIONS {"help", no_argument, 0, LR_CLI_O_HELP}, {"version", no_argument, 0, LR_CLI_O_VERSION}

/* The end of every program's option switch: -h and --help print usage on stdout, --version the
   package name and version; getopt's ':' (a missing value) and anything else are usage
   errors naming the option. Returns the exit code to end with. */
int lr_cli_standard_option(const char *prog, int c, char **argv, void (*usage)(FILE *));

/* Whether option c (a getopt value below 256 + LR_CLI_MAXOPTS, or a short option) comes a
   second time, counted in seen (zeroed, LR_CLI_MAXOPTS + 256 entries); repeatable lists the
   codes that may repeat, ending with 0. Fills err with "option --NAME given twice". */
#define LR_CLI_MAXOPTS 64
int lr_cli_repeated(unsigned char *seen, int c, const int *repeatable, const struct option *list, lr_error *err);

/* The command line of a program that takes one INPUT file, -o DIR, --jobs N (default: the
   number of cores) and --quiet (rheo-pipeline, rheo-calibrate): fills *input, *dir, *jobs and
   *quiet and returns -1 to go on, or the exit code to end with (usage errors, --help). what
   names the input in the messages ("MUTANT.ini"). */
int lr_cli_input_dir_jobs(const char *prog, int argc, char **argv, void (*usage)(FILE *), const char *what,
                          const char **input, const char **dir, int *jobs, int *quiet);

/* Prints "PROGRAM: message" on stderr and returns the exit code for status. */
int lr_cli_fail(const char *prog, int status, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

/* Maps a library status to an exit code. */
int lr_cli_exit_code(int status);

/* Parses a finite number / a non-negative integer from an option value; fills err naming the
   option on failure. */
int lr_cli_double(const char *opt, const char *s, double *out, lr_error *err);
int lr_cli_ulong(const char *opt, const char *s, unsigned long *out, lr_error *err);

/* Parses "MEAN,SD,N" (N an integer >= 1, SD >= 0). */
int lr_cli_summary(const char *s, lr_summary *out, lr_error *err);

/* Splits "A,B" into at most max names (pointers into a copy owned by *buf); returns the count or
   -1 when there are more than max or an empty name. */
int lr_cli_split_names(const char *s, char **buf, const char **names, int max);

#endif
