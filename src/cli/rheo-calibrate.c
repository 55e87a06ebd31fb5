/* rheo-calibrate: the paper's two-step calibration as a program (single-ring fit, then a search
   of the deformability parameters against double-ring targets by replicate ensembles). */
#include "config.h"

#include "base/clock.h"
#include "base/heap.h"
#include "calib/calibrate.h"
#include "cli/common.h"

#include <stdio.h>
#include <unistd.h>

static const char *prog = "rheo-calibrate";

static void usage(FILE *fp)
{
  fprintf(fp,
    "Usage: rheo-calibrate CALIBRATION.ini -o DIR [--jobs N] [--quiet]\n"
    "Step 1 fits V1 (v_a, mu_a) to [calibration] single_ring (columns r_in_um, r_out_um,\n"
    "v_um_per_h), when given. Step 2 searches the [parameters] (KEY = LOW:HIGH[:START]) for the\n"
    "double-ring ensemble (replicates runs of t_end_h, the same seeds for every candidate) closest\n"
    "to the [targets] (NAME = MEAN, SD, N; NAME a summary column v_mean, v1, v2, tau_min, tau_r2,\n"
    "elongation or tau_indirect_min, alone or with _ODR or _SDR, or frac_ODR): the distance is\n"
    "sum z^2, z = (sim - target) / sqrt(sd_t^2/n_t + sd_sim^2/n_sim), searched by NLopt's COBYLA\n"
    "within [calibration] evaluations ensembles. [limits] (COLUMN = MAX; a numeric summary column\n"
    "such as n_t1, or dt_lambda; or failed, the share of runs that did not finish) keep the\n"
    "search to healthy ensembles: where the median over the runs (the share) is past MAX, the\n"
    "distance grows by 1e4 value/MAX; COLUMN = MAX, SHARE bounds instead the share of the runs\n"
    "past MAX (1e4 share/SHARE). Format: rheo-calibrate(1).\n"
    "Writes into DIR:\n"
    "  best.ini        every key of the best set (rheo-sim reads it)\n"
    "  targets.tsv     target against the best ensemble: z, Welch's or Fisher's p, a verdict\n"
    "  history.tsv     every evaluation: the parameters, the distance, the simulated targets,\n"
    "                  the limits' values\n"
    "  neighbours.tsv  the distance at best +- 10%% of each range (how sharply it is pinned),\n"
    "                  and at the best with the next block of seeds (how much is chance)\n"
    "  evals/eNNN.ini and evals/eNNN/   each candidate's sweep file and rheo-sweep output\n"
    "Started again with the same command, it retraces the search and reuses the finished runs\n"
    "(analysing again those analysed otherwise, e.g. by an older rheo-kin).\n"
    "\n"
    "  -o, --output DIR  where to write (created)\n"
    "  --jobs N          simulations at once (default: the number of cores)\n"
    "  --quiet           no progress on stderr\n"
    "  --help, --version\n"
    "\n"
    "Exit status: 0 success, 1 bad input data, 2 usage error, 3 file error.\n");
}

int main(int argc, char **argv)
{
  lr_cli_init();
  lr_heap_keep();
  const char *input, *dir;
  int jobs, quiet,
      code = lr_cli_input_dir_jobs(prog, argc, argv, usage, "CALIBRATION.ini", &input, &dir, &jobs, &quiet);
  if (code >= 0)
    return code;
  lr_error err = {""};
  static lr_calibrator k;
  double t0 = lr_clock_now();
  int st = lr_calibrate_prepare(input, dir, jobs, PACKAGE_VERSION, quiet, &k, &err);
  if (!st && k.fitted && !quiet)
    fprintf(stderr, "%s: step 1, V1 fit of %zu single rings: v_a %.4g um/h, mu_a %.4g 1/h\n", prog, k.rings.n,
            k.fit.p[0].estimate, k.fit.p[1].estimate);
  if (!st)
    st = lr_calibrate_search(&k, &err);
  if (!st)
    st = lr_calibrate_report(&k, &err);
  lr_calibrate_free(&k);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  for (int l = 0; l < k.cal.nlimits; l++)
    if (k.best_limit_value[l] > lr_calib_limit_bound(&k.cal.limit[l])) {
      char what[128];
      lr_calib_limit_describe(&k.cal.limit[l], what, sizeof what);
      fprintf(stderr, "%s: warning: no candidate kept %s (the best's %s is %.4g): widen the search or the limit\n",
              prog, what, lr_calib_limit_label(&k.cal.limit[l]), k.best_limit_value[l]);
    }
  if (!quiet) {
    fprintf(stderr, "%s: best of %d evaluations, distance %.4g over %d targets:", prog, k.nsearch, k.best_distance,
            k.cal.ntargets);
    for (int j = 0; j < k.cal.nparams; j++)
      fprintf(stderr, " %s = %.4g", k.cal.param[j].key, k.best[j]);
    fprintf(stderr, "\n%s: wrote %s/best.ini, targets.tsv, history.tsv, neighbours.tsv in %.0f s\n", prog, dir,
            lr_clock_now() - t0);
  }
  return LR_EXIT_OK;
}
