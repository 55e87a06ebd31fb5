/* rheo-pipeline: a new mutant from its single-ring data to simulated double rings, compared with
   the base set and the measured double rings, with tables, figures and a LaTeX report. */
#include "config.h"

#include "base/clock.h"
#include "base/heap.h"
#include "cli/common.h"
#include "io/atomic.h"
#include "pipeline/pipeline.h"
#include "report/external.h"
#include "report/mutantreport.h"
#include "report/plot.h"
#include "report/sweepreport.h"
#include "sweep/sweeplocal.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *prog = "rheo-pipeline";

static void usage(FILE *fp)
{
  fprintf(fp,
    "Usage: rheo-pipeline MUTANT.ini -o DIR [--jobs N] [--quiet]\n"
    "Takes a new mutant from its single-ring velocities to simulated double rings: fits V1 (v_a,\n"
    "mu_a with 80%% profile intervals, the paper's level), simulates the mutant's double rings\n"
    "with the base set's other parameters, and its base set with the same seeds, and compares\n"
    "them (and the measured double rings when given). MUTANT.ini (paths relative to it):\n"
    "  [mutant]      name = ShX; single_ring = FILE (columns r_in_um, r_out_um, v_um_per_h);\n"
    "                double_ring = FILE (optional: mode, v_um_per_h, tau_min, elongation; NA allowed)\n"
    "  [simulation]  base = PARAMS.ini (default: the built-in defaults, default.ini, which are\n"
    "                the WT set, data/params/wt.ini); replicates = 16; t_end_h = 48; seed = 1\n"
    "Every input is checked before anything is simulated. Writes into DIR:\n"
    "  fit.tsv, fit-band.tsv   the V1 fit (as rheo-fit v1 --band) \n"
    "  mutant.ini              the simulated parameter set (rheo-sim reads it)\n"
    "  sweep-mutant.ini, sweep-base.ini and their outputs mutant/ and base/ (rheo-sweep's)\n"
    "  comparison.tsv          quantity group_a mean_a sd_a n_a group_b mean_b sd_b n_b test p\n"
    "                          p_adjusted (Welch's t-test; Fisher's exact test for the ODR share;\n"
    "                          Holm's adjustment over the table)\n"
    "  sweep-table.tsv/.tex    the mutant's ODR against SDR (rheo-report sweep)\n"
    "  *.gp, *.dat, *.png      figures: v1-fit, tau-by-mode, omega-over-time, maxwell, snapshot\n"
    "  report.tex, report.pdf  the report (PNG and PDF when gnuplot and pdflatex are installed)\n"
    "Started again with the same command it reuses the finished runs (analysing again those analysed\n"
    "otherwise, e.g. by an older rheo-kin).\n"
    "\n"
    "  -o, --output DIR  where to write (created)\n"
    "  --jobs N          simulations at once (default: the number of cores)\n"
    "  --quiet           no progress\n"
    "  --help, --version\n"
    "\n"
    "Exit status: 0 success, 1 bad input data or failed runs, 2 usage error, 3 file error.\n");
}

typedef struct {
  const char *label;
  int total, done, show;
  double t0;
} progress;

static void on_run(int run, int ok, void *user)
{
  progress *p = user;
  (void)run, (void)ok;
  p->done++;
  if (p->show)
    fprintf(stderr, "\r%s: %s: %d / %d runs, %.0f s   ", prog, p->label, p->done, p->total, lr_clock_now() - p->t0);
}

/* Runs DIR/sweep-NAME.ini into DIR/NAME; res gets room for every run. */
static int run_sweep(const char *dir, const char *name, int jobs, int quiet, lr_sweep *sw, lr_sweep_result **res,
                     int *nfailed, lr_error *err)
{
  char path[4200], out[4200];
  snprintf(path, sizeof path, "%s/sweep-%s.ini", dir, name);
  snprintf(out, sizeof out, "%s/%s", dir, name);
  int st = lr_sweep_read(path, sw, err);
  if (st)
    return st;
  sw->reanalyse = 1; /* a finished run analysed otherwise (an older rheo-kin) is analysed again */
  int n = lr_sweep_nruns(sw);
  if (!(*res = calloc((size_t)n, sizeof **res)))
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  progress p = {name, n, 0, !quiet && isatty(STDERR_FILENO), lr_clock_now()};
  if (!quiet)
    fprintf(stderr, "%s: %s: %d runs into %s\n", prog, name, n, out);
  st = lr_sweep_execute(sw, out, jobs, PACKAGE_VERSION, on_run, &p, *res, nfailed, err);
  if (p.show)
    fputc('\n', stderr);
  return st;
}

/* The figures and the report; a missing gnuplot or pdflatex is a message, not a failure. */
static int report(const char *dir, const lr_pipeline *pl, const lr_comparison *rows, int nrows, int quiet,
                  lr_error *err)
{
  static const char *const figures[] = {"v1-fit", "tau-by-mode", "omega-over-time", "maxwell", "snapshot", NULL};
  char sweepdir[4200];
  lr_error why = {""};
  lr_sweep_report rep;
  snprintf(sweepdir, sizeof sweepdir, "%s/mutant", dir);
  int st = lr_mutant_report_figure(dir, pl->m.name, &pl->rings, &pl->fit, pl->fit_options.level, err);
  if (!st)
    st = lr_sweep_report_write(sweepdir, dir, &rep, err);
  for (int k = 0; figures[k] && !st; k++) {
    int r = lr_plot_render(dir, figures[k], &why);
    if (r && !quiet)
      fprintf(stderr, "%s: %s\n", prog, why.msg);
    if (r == LR_EABSENT)
      break;
  }
  if (!st)
    st = lr_mutant_report_tex(dir, pl->m.name, &pl->fit, pl->fit_options.level, rows, (size_t)nrows, figures, err);
  if (!st && lr_latex_render(dir, "report", &why) && !quiet)
    fprintf(stderr, "%s: %s\n", prog, why.msg);
  return st;
}

static int pipeline(const char *mutant, const char *dir, int jobs, int quiet)
{
  static lr_pipeline pl;
  static lr_sweep sw_mutant, sw_base;
  lr_sweep_result *res_mutant = NULL, *res_base = NULL;
  lr_comparison rows[LR_PIPELINE_MAXROWS];
  lr_error err = {""};
  double t0 = lr_clock_now();
  int failed_m = 0, failed_b = 0, nrows = 0, st = lr_pipeline_prepare(mutant, &pl, &err);
  if (!st && !quiet)
    fprintf(stderr, "%s: %s: V1 fit of %zu single rings: v_a %.4g um/h, mu_a %.4g 1/h\n", prog, pl.m.name,
            pl.rings.n, pl.fit.p[0].estimate, pl.fit.p[1].estimate);
  if (!st)
    st = lr_mkdir_p(dir, &err) || lr_pipeline_write_inputs(&pl, dir, &err) ? LR_EIO : LR_OK;
  if (!st)
    st = run_sweep(dir, "mutant", jobs, quiet, &sw_mutant, &res_mutant, &failed_m, &err);
  if (!st)
    st = run_sweep(dir, "base", jobs, quiet, &sw_base, &res_base, &failed_b, &err);
  if (!st && (nrows = lr_pipeline_compare(&pl, res_mutant, lr_sweep_nruns(&sw_mutant), res_base,
                                          lr_sweep_nruns(&sw_base), rows, &err)) < 0)
    st = LR_ENOMEM;
  if (!st) {
    char path[4200];
    snprintf(path, sizeof path, "%s/comparison.tsv", dir);
    st = lr_comparison_write(path, rows, (size_t)nrows, &err);
  }
  if (!st)
    st = report(dir, &pl, rows, nrows, quiet, &err);
  free(res_mutant), free(res_base);
  lr_pipeline_free(&pl);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  if (failed_m || failed_b)
    fprintf(stderr, "%s: %d mutant and %d base runs failed (their summary.tsv status says why)\n", prog,
            failed_m, failed_b);
  char pdf[4200];
  snprintf(pdf, sizeof pdf, "%s/report.pdf", dir);
  if (!quiet)
    fprintf(stderr, "%s: done in %.0f s: %s/comparison.tsv, %s/report.tex%s\n", prog, lr_clock_now() - t0, dir,
            dir, access(pdf, R_OK) ? "" : " and report.pdf");
  return failed_m || failed_b ? LR_EXIT_DATA : LR_EXIT_OK;
}

int main(int argc, char **argv)
{
  lr_cli_init();
  lr_heap_keep();
  const char *input, *dir;
  int jobs, quiet, code = lr_cli_input_dir_jobs(prog, argc, argv, usage, "MUTANT.ini", &input, &dir, &jobs, &quiet);
  if (code >= 0)
    return code;
  return pipeline(input, dir, jobs, quiet);
}
