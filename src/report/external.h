/* The external programs the reports drive (gnuplot, pdflatex), run in the output directory. */
#ifndef LR_EXTERNAL_H
#define LR_EXTERNAL_H

#include <stddef.h>

/* Runs argv (argv[0] found on PATH) in dir, its standard output to /dev/null when quiet.
   Returns 0 when it exited with status 0, 1 when it is not installed (why says so, with
   hint), -1 when it failed (why names it and its exit status). */
int lr_external_run(const char *dir, const char *const *argv, int quiet, const char *hint, char *why, size_t len);

/* pdflatex on DIR/NAME.tex (twice, for the references), making DIR/NAME.pdf; as above. */
int lr_latex_render(const char *dir, const char *name, char *why, size_t len);

#endif
