/* rheo-report: generated tables and figures. `paper-stats` recomputes the paper's reported
   statistics from data/paper and writes paper-statistics.tsv and .tex; `sweep` reports a
   rheo-sweep output directory as a table and gnuplot figures. */
#include "config.h"

#include "cli/common.h"
#include "io/atomic.h"
#include "report/paperstats.h"
#include "report/plot.h"
#include "report/sweepreport.h"
#include "report/document.h"
#include "report/external.h"
#include "report/groups.h"
#include "report/targets.h"
#include "report/rings.h"
#include "report/snapshot.h"
#include "report/trend.h"
#include "report/trendslopes.h"

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static const char *prog = "rheo-report";

static void usage(FILE *fp)
{
  fprintf(fp,
    "Usage: rheo-report paper-stats [--data DIR] [--out DIR]\n"
    "       rheo-report sweep SWEEP_DIR [--out DIR] [--against CONDITION]... [--data DIR]\n"
    "       rheo-report trend SWEEP_DIR --x KEY [--by KEY] [--inverse] [--log-x] [--range LO:HI]\n"
    "                         [--out DIR]\n"
    "       rheo-report groups NAME=SWEEP_DIR NAME=SWEEP_DIR... [--out DIR] [--data DIR]\n"
    "       rheo-report rings NAME=SWEEP_DIR... [--out DIR]\n"
    "       rheo-report targets NAME=SWEEP_DIR... [--targets FILE] [--out DIR]\n"
    "       rheo-report document --out FILE.tex [--title TEXT] PART...\n"
    "       rheo-report snapshot RUN.h5 [--out DIR]\n"
    "Recomputes every statistic the paper reports from the summaries it prints (DIR/groups.tsv,\n"
    "pooled.tsv, tests.tsv, fractions.tsv, fits.tsv) and writes OUT/paper-statistics.tsv and\n"
    "OUT/paper-statistics.tex: reported value, recomputed value, test used and a verdict\n"
    "(reproduced / within rounding / not reproducible from the summaries / ...).\n"
    "\n"
    "sweep reads a rheo-sweep output directory (summary.tsv, runs/) and writes OUT/sweep-table.tsv,\n"
    "OUT/sweep-table.tex (standalone LaTeX, booktabs: ODR against SDR, Welch's test, the ODR share)\n"
    "and gnuplot figures, each NAME.gp with NAME.dat, rendered to NAME.png when gnuplot is\n"
    "installed: tau-by-mode, omega-over-time (an ODR and an SDR run, or an oscillating or\n"
    "unstable one in place of a mode without a run), maxwell (strain against rearrangement rate\n"
    "with tau), snapshot (the tissue of an SDR run, else of another mode's, cells coloured by\n"
    "elongation and by recent rearrangements). Without gnuplot the scripts are written and a line\n"
    "says so.\n"
    "--against CONDITION (repeatable; a condition of DIR/groups.tsv such as 'exp WT' or 'sim WT')\n"
    "adds OUT/sweep-vs-paper.tsv and .tex: the sweep's velocity, tau and elongation by mode\n"
    "beside the paper's, with Welch's p from the two summaries, the ODR share among stable rings\n"
    "and the stable share against DIR/fractions.tsv's counts (Fisher's exact test), and a verdict\n"
    "(consistent, or differs at p < 0.05).\n"
    "\n"
    "trend reads a sweep's DIR/points.tsv and summary.tsv and draws OUT/trend-KEY.png (.gp, .dat):\n"
    "velocity and tau (all stable runs, ODR, SDR), R^2, elongation and T1s in the window (mean +-\n"
    "sd over each point's runs) and the shares of runs SDR, oscillating and unstable, against the\n"
    "varied --x KEY (1/KEY with --inverse; on a logarithmic axis with --log-x), one line per value\n"
    "of --by KEY (the paper's Fig. 3H-J, 3L-N, 5D-E); and the trends as tests, OUT/trend-KEY.tsv\n"
    "and .tex: a line fitted to each quantity over the stable runs (tau also over each mode's, and\n"
    "the SDR share over the runs with a mode) against the axis's x, per --by value: slope, se,\n"
    "two-sided p, and rises, falls or no trend at p < 0.05. --range LO:HI keeps the points with\n"
    "KEY from LO to HI, for a trend that turns (OUT/trend-KEY-LO-HI.*).\n"
    "\n"
    "groups compares ensembles with the first (e.g. WT=wt ShIIA=shiia ShIIB=shiib): velocity, tau,\n"
    "R^2, elongation over the stable runs (Welch) and the ODR share (Fisher), Holm-adjusted over\n"
    "the table, into OUT/groups.tsv (rheo-pipeline's comparison columns) and OUT/groups.tex, with\n"
    "the paper's single-ring fits of the groups' names (DIR/fits.tsv).\n"
    "\n"
    "rings reads sweeps of concentric rings (the single-ring assay) and fits V1 to every ring's\n"
    "speed against its rms radius, per sweep: OUT/rings-fit.tsv (group param estimate se ci_low\n"
    "ci_high level method input; input is the set's own v_a or mu_a) and the figure v1-bands\n"
    "(the rings, the fits and their 80%% bands; the paper's Fig. 3C, 4B).\n"
    "\n"
    "targets tests each parameter set's targets (the file's header says how) on the sweeps named\n"
    "as its set column names them (e.g. wt=DIR dry=DIR): the mean, share or ratio in a range,\n"
    "balanced modes (exact binomial test), or Welch's test against another mode or set;\n"
    "OUT/targets.tsv (set target quantity runs test value n ref_value ref_n p verdict: met,\n"
    "missed or no data) and OUT/targets.tex. Rows of sets not given are left out.\n"
    "  --targets FILE  default: " TARGETS_DEFAULT "\n"
    "\n"
    "document puts generated parts into one LaTeX document, FILE.tex (and FILE.pdf with pdflatex):\n"
    "each PART a table (.tex: a standalone document's body, or a bare tabular) or a rendered\n"
    "figure (.png, captioned by its .gp's first comment line), in the order given.\n"
    "\n"
    "snapshot draws a run's last frame: cells coloured by elongation and by the topological\n"
    "changes they took part in over the last 2 h (OUT/snapshot.gp, .dat, .png).\n"
    "\n"
    "  --data DIR   the paper's numbers (default: " DATADIR_DEFAULT ")\n"
    "  --out DIR    where to write (default: reports)\n"
    "  --help, --version\n"
    "\n"
    "Exit status: 0 success, 1 bad input data, 2 usage error, 3 file not readable or writable.\n");
}

static int write_both(const lr_paper_stats *s, const char *outdir, lr_error *err)
{
  char tsv[4000], texp[4000];
  snprintf(tsv, sizeof tsv, "%s/paper-statistics.tsv", outdir);
  snprintf(texp, sizeof texp, "%s/paper-statistics.tex", outdir);
  lr_atomic a, b;
  if (lr_atomic_open_pair(&a, tsv, &b, texp, err))
    return LR_EIO;
  lr_paperstats_write_tsv(s, a.fp);
  lr_paperstats_write_tex(s, b.fp);
  return lr_atomic_commit_pair(&a, &b, err);
}

/* rheo-report sweep: the table and the figures, rendered where gnuplot is. */
static int report_sweep(const char *dir, const char *out, const char *data, const char *const *against, int nagainst)
{
  lr_error err = {""};
  lr_sweep_report rep;
  if (lr_mkdir_p(out, &err))
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  int st = lr_sweep_report_write(dir, out, &rep, &err);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  if (nagainst > 0 && (st = lr_sweep_report_compare(dir, data, against, nagainst, out, &err)))
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  int rendered = 0, missing = 0;
  for (const char *const *name = lr_sweep_report_figures; *name; name++) {
    char gp[4200];
    lr_error why = {""};
    snprintf(gp, sizeof gp, "%s/%s.gp", out, *name);
    if (access(gp, F_OK))
      continue; /* no run to draw it from */
    int r = missing ? LR_EABSENT : lr_plot_render(out, *name, &why);
    if (r && r != LR_EABSENT)
      return lr_cli_fail(prog, LR_EXIT_IO, "%s", why.msg);
    if (r == LR_EABSENT && !missing++)
      fprintf(stderr, "%s: %s\n", prog, why.msg);
    rendered += r == LR_OK;
  }
  fprintf(stderr, "%s: %zu runs (%zu ok, %zu ODR): wrote %s/sweep-table.tsv, %s/sweep-table.tex and %d figure%s "
                  "(PNG)%s\n", prog, rep.runs, rep.ok, rep.odr, out, out, rendered, rendered == 1 ? "" : "s",
          missing ? "; the gnuplot scripts are there to render" : "");
  return LR_EXIT_OK;
}

/* NAME=SWEEP_DIR arguments into g; -1 (with the message printed) when one is not. */
static int parse_groups(int n, char **args, int min, const char *cmd, lr_group_source *g)
{
  if (n < min || n > LR_GROUPS_MAX) {
    lr_cli_fail(prog, LR_EXIT_USAGE, "%s needs %d to %d NAME=SWEEP_DIR arguments", cmd, min, LR_GROUPS_MAX);
    return -1;
  }
  for (int k = 0; k < n; k++) {
    char *eq = strchr(args[k], '=');
    if (!eq || eq == args[k] || !eq[1]) {
      lr_cli_fail(prog, LR_EXIT_USAGE, "'%s' is not NAME=SWEEP_DIR", args[k]);
      return -1;
    }
    *eq = '\0';
    g[k] = (lr_group_source){args[k], eq + 1};
  }
  return 0;
}

/* rheo-report groups: the first group is the reference. */
static int report_groups(int n, char **args, const char *out, const char *data)
{
  lr_group_source g[LR_GROUPS_MAX];
  lr_error err = {""};
  char fits[4200];
  if (parse_groups(n, args, 2, "groups", g))
    return LR_EXIT_USAGE;
  snprintf(fits, sizeof fits, "%s/fits.tsv", data);
  if (lr_mkdir_p(out, &err))
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  int st = lr_groups_write(g, n, access(fits, R_OK) ? NULL : fits, out, &err);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  fprintf(stderr, "%s: wrote %s/groups.tsv and %s/groups.tex (%d groups against %s)\n", prog, out, out, n - 1,
          g[0].name);
  return LR_EXIT_OK;
}

/* rheo-report targets: each group's rows of the targets file. */
static int report_targets(int n, char **args, const char *targets, const char *out)
{
  lr_group_source g[LR_GROUPS_MAX];
  lr_error err = {""};
  lr_targets_tally tally;
  if (parse_groups(n, args, 1, "targets", g))
    return LR_EXIT_USAGE;
  if (lr_mkdir_p(out, &err))
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  int st = lr_targets_write(targets, g, n, out, &tally, &err);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  fprintf(stderr, "%s: %zu targets met, %zu missed, %zu without data (%zu rows of other sets left out)\n", prog,
          tally.met, tally.missed, tally.no_data, tally.skipped);
  fprintf(stderr, "%s: wrote %s/targets.tsv and %s/targets.tex\n", prog, out, out);
  return LR_EXIT_OK;
}

/* Renders OUT/NAME.gp: LR_OK when NAME.png was made, LR_EABSENT when gnuplot is missing, LR_EIO
   when it failed; one line says why. */
static int render(const char *out, const char *name)
{
  lr_error why = {""};
  int r = lr_plot_render(out, name, &why);
  if (r)
    fprintf(stderr, "%s: %s\n", prog, why.msg);
  return r;
}

/* rheo-report rings: V1 fits of simulated single-ring assays, and their figure. */
static int report_rings(int n, char **args, const char *out)
{
  lr_group_source g[LR_GROUPS_MAX];
  lr_error err = {""};
  if (parse_groups(n, args, 1, "rings", g))
    return LR_EXIT_USAGE;
  if (lr_mkdir_p(out, &err))
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  int st = lr_rings_write(g, n, out, &err);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  if (render(out, "v1-bands") == LR_EIO)
    return LR_EXIT_IO;
  fprintf(stderr, "%s: wrote %s/rings-fit.tsv and the figure v1-bands\n", prog, out);
  return LR_EXIT_OK;
}

/* rheo-report document: the parts into one LaTeX file, compiled where pdflatex is. */
static int report_document(int n, char **parts, const char *out, const char *title)
{
  lr_error err = {""};
  char dir[4200], name[4200];
  if (n < 1)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "document needs at least one PART (.tex or .png)");
  size_t len = strlen(out);
  if (len < 5 || strcmp(out + len - 4, ".tex"))
    return lr_cli_fail(prog, LR_EXIT_USAGE, "document: --out names the .tex file to write (got '%s')", out);
  const char *slash = strrchr(out, '/');
  snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - out) : 1, slash ? out : ".");
  size_t skip = slash ? (size_t)(slash + 1 - out) : 0;
  snprintf(name, sizeof name, "%.*s", (int)(len - 4 - skip), out + skip);
  if (lr_mkdir_p(dir, &err))
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  int st = lr_document_write(out, title, (const char *const *)parts, n, &err);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  lr_error why = {""};
  int r = lr_latex_render(dir, name, &why);
  if (r)
    fprintf(stderr, "%s: %s\n", prog, why.msg);
  fprintf(stderr, "%s: wrote %s%s%s/%s.pdf\n", prog, out, r ? "" : " and ", r ? "" : dir, r ? "" : name);
  return r == LR_EIO ? LR_EXIT_IO : LR_EXIT_OK;
}

/* rheo-report snapshot: one run's tissue at its end. */
static int report_snapshot(int n, char **args, const char *out)
{
  lr_error err = {""};
  if (n != 1)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "snapshot needs one RUN.h5");
  if (lr_mkdir_p(out, &err))
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  int st = lr_snapshot_write(args[0], out, "snapshot", 2, &err);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  int r = render(out, "snapshot");
  if (r == LR_EIO)
    return LR_EXIT_IO;
  fprintf(stderr, "%s: wrote %s/snapshot.gp and .dat%s\n", prog, out, r ? "" : " and .png");
  return LR_EXIT_OK;
}

/* rheo-report trend: one figure, rendered where gnuplot is. */
static int report_trend(const char *dir, const char *out, const lr_trend_options *o)
{
  lr_error err = {""};
  char name[256];
  if (!o->x)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "trend needs --x KEY (a varied key of the sweep)");
  if (lr_mkdir_p(out, &err))
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  int st = lr_trend_write(dir, o, out, name, sizeof name, &err);
  if (!st)
    st = lr_trend_slopes_write(dir, o, out, name, &err);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  int r = render(out, name);
  if (r == LR_EIO)
    return LR_EXIT_IO;
  fprintf(stderr, "%s: wrote %s/%s.gp and .dat%s, and the slopes %s.tsv and .tex\n", prog, out, name,
          r ? "" : " and .png", name);
  return LR_EXIT_OK;
}

int main(int argc, char **argv)
{
  lr_cli_init();
  static const struct option longopts[] = {{"data", required_argument, 0, 'd'},
                                           {"against", required_argument, 0, 'a'},
                                           {"out", required_argument, 0, 'o'},
                                           {"x", required_argument, 0, 'x'},
                                           {"by", required_argument, 0, 'b'},
                                           {"inverse", no_argument, 0, 'i'},
                                           {"log-x", no_argument, 0, 'l'},
                                           {"range", required_argument, 0, 'r'},
                                           {"title", required_argument, 0, 't'},
                                           {"targets", required_argument, 0, 'T'},
                                           LR_CLI_STANDARD_OPTIONS,
                                           {0, 0, 0, 0}};
  const char *data = DATADIR_DEFAULT, *out = "reports", *against[8], *targets = NULL;
  int nagainst = 0;
  if (argc >= 2 && (strcmp(argv[1], "--help") == 0 || strcmp(argv[1], "-h") == 0))
    return usage(stdout), LR_EXIT_OK;
  if (argc >= 2 && strcmp(argv[1], "--version") == 0)
    return puts(PACKAGE_STRING), LR_EXIT_OK;
  if (argc < 2)
    return usage(stderr), LR_EXIT_USAGE;
  int sweep = strcmp(argv[1], "sweep") == 0, trend = strcmp(argv[1], "trend") == 0;
  int groups = strcmp(argv[1], "groups") == 0, rings = strcmp(argv[1], "rings") == 0;
  int document = strcmp(argv[1], "document") == 0, snapshot = strcmp(argv[1], "snapshot") == 0;
  int targets_cmd = strcmp(argv[1], "targets") == 0;
  const char *title = "liverheo report";
  lr_trend_options to = {NULL, NULL, 0, 0, 0, 0, 0};
  if (strcmp(argv[1], "paper-stats") != 0 && !sweep && !trend && !groups && !rings && !document &&
      !snapshot && !targets_cmd)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "unknown command '%s' (try --help)", argv[1]);
  optind = 2;
  opterr = 0;
  int c;
  unsigned char seen[256 + LR_CLI_MAXOPTS] = {0};
  lr_error err = {""};
  while ((c = getopt_long(argc, argv, ":ho:", longopts, NULL)) != -1) {
    static const int repeatable[] = {'a', 0};
    if (lr_cli_repeated(seen, c, repeatable, longopts, &err))
      return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
    switch (c) {
    case 'd': data = optarg; break;
    case 'a':
      if (nagainst == 8)
        return lr_cli_fail(prog, LR_EXIT_USAGE, "at most 8 --against conditions");
      against[nagainst++] = optarg;
      break;
    case 'o': out = optarg; break;
    case 'x': to.x = optarg; break;
    case 'b': to.by = optarg; break;
    case 'i': to.inverse = 1; break;
    case 'l': to.log_x = 1; break;
    case 'r': {
      const char *colon = strchr(optarg, ':');
      char lo[64] = "";
      lr_error ignored;
      if (colon && colon - optarg < (long)sizeof lo)
        snprintf(lo, sizeof lo, "%.*s", (int)(colon - optarg), optarg);
      to.ranged = 1;
      if (!colon || lr_cli_double("--range", lo, &to.lo, &ignored) ||
          lr_cli_double("--range", colon + 1, &to.hi, &ignored) || !(to.lo <= to.hi))
        return lr_cli_fail(prog, LR_EXIT_USAGE, "option --range: '%s' is not LO:HI with LO <= HI", optarg);
      break;
    }
    case 't': title = optarg; break;
    case 'T': targets = optarg; break;
    default: return lr_cli_standard_option(prog, c, argv, usage);
    }
  }
  if ((to.x || to.by || to.inverse || to.log_x || to.ranged) && !trend)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "--x, --by, --inverse, --log-x and --range belong to trend");
  if (targets && !targets_cmd)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "--targets belongs to targets");
  if (targets_cmd)
    return report_targets(argc - optind, argv + optind, targets ? targets : TARGETS_DEFAULT, out);
  if (groups)
    return report_groups(argc - optind, argv + optind, out, data);
  if (rings)
    return report_rings(argc - optind, argv + optind, out);
  if (snapshot)
    return report_snapshot(argc - optind, argv + optind, out);
  if (document)
    return report_document(argc - optind, argv + optind, out, title);
  if (trend)
    return argc - optind == 1 ? report_trend(argv[optind], out, &to)
                              : lr_cli_fail(prog, LR_EXIT_USAGE, "trend needs one SWEEP_DIR (try --help)");
  if (sweep)
    return argc - optind == 1 ? report_sweep(argv[optind], out, data, against, nagainst)
                              : lr_cli_fail(prog, LR_EXIT_USAGE, "sweep needs one SWEEP_DIR (try --help)");
  if (optind != argc)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "unexpected argument '%s'", argv[optind]);
  lr_paper_stats s;
  int st = lr_paperstats_compute(data, &s, &err);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  st = lr_mkdir_p(out, &err) ? LR_EIO : write_both(&s, out, &err);
  if (!st) { /* the tally, verdicts in order of first appearance */
    const char *verdicts[16];
    int count[16], nv = 0;
    for (size_t i = 0; i < s.n; i++) {
      int k = 0;
      while (k < nv && strcmp(verdicts[k], s.rows[i].verdict))
        k++;
      if (k == nv && nv < 16)
        verdicts[nv] = s.rows[i].verdict, count[nv++] = 0;
      if (k < nv)
        count[k]++;
    }
    fprintf(stderr, "%s: %zu items:", prog, s.n);
    for (int k = 0; k < nv; k++)
      fprintf(stderr, "%s %d %s", k ? "," : "", count[k], verdicts[k]);
    fprintf(stderr, "\n%s: wrote %s/paper-statistics.tsv and %s/paper-statistics.tex\n", prog, out, out);
  }
  lr_paperstats_free(&s);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  return LR_EXIT_OK;
}
