/* LaTeX table cells. */
#include "report/latex.h"

#include <math.h>

void lr_tex_begin(FILE *fp, int graphics)
{
  fprintf(fp, "\\documentclass{article}\n\\usepackage{booktabs}\n%s\\usepackage[margin=2cm]{geometry}\n"
              "\\begin{document}\n", graphics ? "\\usepackage{graphicx}\n" : "");
}

void lr_tex_num(FILE *fp, double v, const char *fmt)
{
  if (isfinite(v))
    fprintf(fp, fmt, v);
  else
    fputs("--", fp);
}

void lr_tex_text(FILE *fp, const char *s)
{
  for (; *s; s++) {
    if (*s == '^' || *s == '~')
      fputs(*s == '^' ? "\\textasciicircum{}" : "\\textasciitilde{}", fp);
    else {
      if (*s == '_' || *s == '%' || *s == '&' || *s == '#')
        fputc('\\', fp);
      fputc(*s, fp);
    }
  }
}

void lr_tex_mean_sd(FILE *fp, double mean, double sd, size_t n)
{
  fputc('$', fp);
  lr_tex_num(fp, mean, "%.3g");
  fputs(" \\pm ", fp);
  lr_tex_num(fp, sd, "%.2g");
  fprintf(fp, "$ (%zu)", n);
}
