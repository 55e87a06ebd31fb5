/* The mutant report's figure and LaTeX document. */
#include "report/mutantreport.h"

#include "io/atomic.h"
#include "report/latex.h"
#include "report/plot.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

int lr_mutant_report_figure(const char *dir, const char *name, const lr_ring_points *rings, const lr_ringfit *fit,
                            double level, lr_error *err)
{
  char *text = NULL, script[2048];
  size_t len = 0;
  FILE *d = open_memstream(&text, &len);
  if (!d)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  double r0 = INFINITY, r1 = -INFINITY;
  fputs("# single rings: r_um (rms radius) v_um_per_h\n", d);
  for (size_t i = 0; i < rings->n; i++) {
    fprintf(d, "%.10g %.10g\n", rings->r[i], rings->v[i]);
    r0 = fmin(r0, rings->r[i]), r1 = fmax(r1, rings->r[i]);
  }
  fputs("\n\n# r_um fit low high (confidence band) pred_low pred_high\n", d);
  r0 = fmax(r0 - 0.1 * (r1 - r0), 1e-3 * r1), r1 += 0.1 * (r1 - r0);
  for (int k = 0; k <= 200; k++) {
    double r = r0 + (r1 - r0) * k / 200, y[5];
    lr_ringfit_band(fit, r, 0, level, &y[0], &y[1], &y[2], &y[3], &y[4]);
    fprintf(d, "%.10g %.10g %.10g %.10g %.10g %.10g\n", r, y[0], y[1], y[2], y[3], y[4]);
  }
  fclose(d);
  snprintf(script, sizeof script,
           "# %s single rings: velocity against rms radius, the fitted V1 and its %.0f%% confidence band\n"
           "set terminal pngcairo size 640,480 font ',11'\nset output 'v1-fit.png'\n"
           "set xlabel 'rms ring radius r (um)'\nset ylabel 'ring velocity V (um/h)'\nset key bottom right\n"
           "set yrange [0:*]\n"
           "plot 'v1-fit.dat' index 1 using 1:3:4 with filledcurves fc rgb '#c6dbef' title '%.0f%% band', \\\n"
           "     '' index 1 using 1:2 with lines lw 2 lc rgb '#08519c' "
           "title 'V_1 fit: v_a = %.3g um/h, {/Symbol m}_a = %.3g 1/h', \\\n"
           "     '' index 0 using 1:2 with points pt 7 lc rgb 'black' title '%s'\n",
           name, 100 * level, 100 * level, fit->p[0].estimate, fit->p[1].estimate, name);
  int st = lr_plot_write(dir, "v1-fit", text, script, err);
  free(text);
  return st;
}

int lr_mutant_report_tex(const char *dir, const char *name, const lr_ringfit *fit, double level,
                         const lr_comparison *rows, size_t nrows, const char *const *figures, lr_error *err)
{
  char path[4200];
  lr_atomic a;
  snprintf(path, sizeof path, "%s/report.tex", dir);
  if (lr_atomic_open(&a, path, err))
    return LR_EIO;
  FILE *fp = a.fp;
  lr_tex_begin(fp, 1);
  fputs("\\section*{", fp);
  lr_tex_text(fp, name);
  fputs(": single rings and simulated double rings (rheo-pipeline)}\n", fp);
  fprintf(fp, "\\begin{table}[h]\n\\centering\n\\caption{Single-ring fit of $V_1(r) = v_a \\mu_a r / "
              "\\sqrt{\\mu_a^2 r^2 + v_a^2}$: estimate, standard error and %.0f\\%% profile-likelihood "
              "interval (fit.tsv).}\n\\begin{tabular}{lccc}\n\\toprule\nparameter & estimate & se & "
              "%.0f\\%% interval \\\\\n\\midrule\n", 100 * level, 100 * level);
  static const char *const units[] = {"$v_a$ ($\\mu$m/h)", "$\\mu_a$ (1/h)"};
  for (size_t j = 0; j < fit->np && j < 2; j++) {
    fprintf(fp, "%s & ", units[j]);
    lr_tex_num(fp, fit->p[j].estimate, "%.4g");
    fputs(" & ", fp);
    lr_tex_num(fp, fit->p[j].se, "%.3g");
    fputs(" & [", fp);
    lr_tex_num(fp, fit->p[j].ci_low, "%.4g");
    fputs(", ", fp);
    lr_tex_num(fp, fit->p[j].ci_high, "%.4g");
    fputs("] \\\\\n", fp);
  }
  fputs("\\bottomrule\n\\end{tabular}\n\\end{table}\n", fp);
  fputs("\\begin{table}[h]\n\\centering\n\\caption{Double rings: group $a$ against group $b$ (mean $\\pm$ sd "
        "($n$); the ODR share among stable rings with its binomial sd), the test, its two-sided $p$ and "
        "$p$ adjusted by Holm's method over the table (comparison.tsv).}\n\\begin{tabular}{llllcc}\n\\toprule\n"
        "quantity & group $a$ & group $b$ & test & $p$ & $p_{\\mathrm{Holm}}$ \\\\\n\\midrule\n", fp);
  for (size_t i = 0; i < nrows; i++) {
    const lr_comparison *c = &rows[i];
    lr_tex_text(fp, c->quantity);
    fputs(" & ", fp);
    lr_tex_text(fp, c->group_a);
    fputs(": ", fp);
    lr_tex_mean_sd(fp, c->mean_a, c->sd_a, c->n_a);
    fputs(" & ", fp);
    lr_tex_text(fp, c->group_b);
    fputs(": ", fp);
    lr_tex_mean_sd(fp, c->mean_b, c->sd_b, c->n_b);
    fputs(" & ", fp);
    lr_tex_text(fp, c->test);
    fputs(" & ", fp);
    lr_tex_num(fp, c->p, "%.2g");
    fputs(" & ", fp);
    lr_tex_num(fp, c->p_adjusted, "%.2g");
    fputs(" \\\\\n", fp);
  }
  fputs("\\bottomrule\n\\end{tabular}\n\\end{table}\n", fp);
  for (int k = 0; figures && figures[k]; k++) {
    char png[4200];
    snprintf(png, sizeof png, "%s/%s.png", dir, figures[k]);
    if (access(png, R_OK) == 0)
      fprintf(fp, "\\begin{figure}[h]\n\\centering\n\\includegraphics[width=0.6\\textwidth]{%s.png}\n"
                  "\\caption{%s (%s.gp)}\n\\end{figure}\n", figures[k], figures[k], figures[k]);
  }
  fputs("\\end{document}\n", fp);
  return lr_atomic_commit(&a, err);
}
