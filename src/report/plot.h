/* Figures as gnuplot scripts beside their data files (NAME.gp reads NAME.dat and writes
   NAME.png), rendered when gnuplot is installed. */
#ifndef LR_PLOT_H
#define LR_PLOT_H

#include "base/error.h"

#include <stddef.h>

/* Writes DIR/NAME.dat (data) and DIR/NAME.gp (script, which must read "NAME.dat" and set its
   own terminal and output), each whole or not at all. */
int lr_plot_write(const char *dir, const char *name, const char *data, const char *script, lr_error *err);

/* Runs gnuplot on DIR/NAME.gp in DIR. Returns 0 when NAME.png was made, 1 when gnuplot is not
   installed (why says so), -1 when it failed (why holds its exit status). */
int lr_plot_render(const char *dir, const char *name, char *why, size_t len);

#endif
