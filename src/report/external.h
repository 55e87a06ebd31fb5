/* The external programs the reports drive (gnuplot, pdflatex), run in the output directory. */
#ifndef LR_EXTERNAL_H
#define LR_EXTERNAL_H

#include "base/error.h"

/* Runs argv (argv[0] found on PATH) in dir, its standard output to /dev/null when quiet.
   LR_OK when it exited with status 0, LR_EABSENT when it is not installed (the message says
   so, with hint), LR_EIO when it failed (the message names it and its exit status). */
int lr_external_run(const char *dir, const char *const *argv, int quiet, const char *hint, lr_error *err);

/* pdflatex on DIR/NAME.tex (twice, for the references), making DIR/NAME.pdf; as above. */
int lr_latex_render(const char *dir, const char *name, lr_error *err);

#endif
