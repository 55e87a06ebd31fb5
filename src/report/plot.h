/* Figures as gnuplot scripts beside their data files (NAME.gp reads NAME.dat and writes
   NAME.png), rendered when gnuplot is installed. */
#ifndef LR_PLOT_H
#define LR_PLOT_H

#include "base/error.h"

#include <stddef.h>

/* Writes DIR/NAME.dat (data) and DIR/NAME.gp (script, which must read "NAME.dat" and set its
   own terminal and output), each whole or not at all. */
int lr_plot_write(const char *dir, const char *name, const char *data, const char *script, lr_error *err);

/* Runs gnuplot on DIR/NAME.gp in DIR. LR_OK when NAME.png was made, LR_EABSENT when gnuplot is
   not installed, LR_EIO when it failed (the message holds its exit status). */
int lr_plot_render(const char *dir, const char *name, lr_error *err);

#endif
