/* Pieces of the generated LaTeX tables. */
#ifndef LR_LATEX_H
#define LR_LATEX_H

#include <stddef.h>
#include <stdio.h>

/* The start of a standalone document: article, booktabs, graphicx when figures are included,
   2 cm margins, \begin{document}. */
void lr_tex_begin(FILE *fp, int graphics);

/* v with fmt, or "--" when it is not finite. */
void lr_tex_num(FILE *fp, double v, const char *fmt);

/* s with LaTeX's special characters _ % & # escaped and ^ ~ spelt out. */
void lr_tex_text(FILE *fp, const char *s);

/* "$mean \pm sd$ (n)": mean to 3 significant digits, sd to 2. */
void lr_tex_mean_sd(FILE *fp, double mean, double sd, size_t n);

#endif
