/* One LaTeX document from the toolkit's generated parts: the bodies of standalone table
   documents (*.tex) and the rendered figures (*.png, captioned by the first comment line of
   their gnuplot script), in the order given. */
#ifndef LR_DOCUMENT_H
#define LR_DOCUMENT_H

#include "base/error.h"

/* Writes path (whole) with title; a part that is missing or not .tex/.png is an error naming it.
   Figures are referred to relative to path's directory when below it. */
int lr_document_write(const char *path, const char *title, const char *const *parts, int n, lr_error *err);

#endif
