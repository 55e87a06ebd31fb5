/* rheo-fit: fits of the ring laws V1 (single rings) and V2 (double rings) with confidence
   intervals and bands, and synthetic single-ring data sets. */
#include "config.h"

#include "cli/common.h"
#include "fit/ringdata.h"
#include "fit/synth.h"
#include "io/atomic.h"
#include "io/format.h"
#include "io/table.h"

#include <getopt.h>
#include <math.h>
#include <nlopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *prog = "rheo-fit";

static void usage(FILE *fp)
{
  fprintf(fp,
    "Usage:\n"
    "  rheo-fit v1 FILE (--r COL | --r-in COL --r-out COL) --v COL [--sigma COL]\n"
    "              [--level 0.80] [--ci wald|profile|bootstrap] [--reps N --seed S]\n"
    "              [--band BAND.tsv] [--diagnostics FILE]\n"
    "  rheo-fit v2 FILE (--r COL | --r-in COL --r-out COL) --v COL --by MODE_COL\n"
    "              (--va X --mua Y | --joint SINGLE_RING_FILE) [same options]\n"
    "  rheo-fit synth --va X --mua Y --radii R1,R2,... --per-radius K --noise SD --seed S\n"
    "\n"
    "v1 fits V1(r) = v_a mu_a r / sqrt(mu_a^2 r^2 + v_a^2) (r in um, v in um/h) to a CSV/TSV\n"
    "table; r is the rms radius sqrt((R_in^2 + R_out^2)/2) when --r-in/--r-out are given.\n"
    "v2 fits V2 = v_a mu_a B r / sqrt(mu_a^2 B^2 r^2 + v_a^2) with one B per mode (B_ODR,\n"
    "B_SDR, ...), v_a and mu_a fixed or fitted jointly with a single-ring table (the same column\n"
    "names, or its own with --joint-r COL or --joint-r-in COL --joint-r-out COL, --joint-v COL,\n"
    "--joint-sigma COL).\n"
    "\n"
    "Fitting: bounded least squares by NLopt's BOBYQA from several starts. Without --sigma the\n"
    "standard errors come from the Jacobian scaled by rss/(n - p) and intervals use Student's t;\n"
    "with --sigma the points are weighted by 1/sigma^2 and sigma is taken as known.\n"
    "  --level X       confidence level of intervals and bands (default 0.80, the paper's)\n"
    "  --ci METHOD     wald, profile (likelihood; default) or bootstrap (case resampling)\n"
    "  --reps N        bootstrap resamples (default 2000)   --seed S   bootstrap seed (1)\n"
    "  --band FILE     the fitted curve with its confidence band (low high) and prediction\n"
    "                  band (pred_low pred_high): columns [mode] r fit low high pred_low pred_high\n"
    "  --band-range R1:R2[:N]  the band's radii: N (default 101) from R1 to R2 um (default:\n"
    "                  the data's smallest to largest radius)\n"
    "  --diagnostics FILE   rss, dof, convergence (default: one line on stderr)\n"
    "A parameter the radii cannot pin down is reported as not identifiable, with an unbounded\n"
    "interval. Output: TSV param estimate se ci_low ci_high level method.\n"
    "synth writes TSV r v: K points per radius from V1 plus Gaussian noise of sd SD.\n"
    "\n"
    "Exit status: 0 success, 1 bad input data or a failed fit, 2 usage error, 3 file error.\n");
}

typedef struct {
  const char *rcol, *rin, *rout, *vcol, *sigma, *by, *joint, *band, *diag, *radii, *out;
  const char *jrcol, *jrin, *jrout, *jvcol, *jsigma; /* the joint file's columns (NULL: the same) */
  double band_from, band_to; /* --band-range (NaN: the data's radii) */
  int band_points;
  double level, va, mua, noise;
  int have_va, have_mua, have_noise;
  lr_ci_method ci;
  unsigned long reps, seed, per_radius;
} opts;

/* The columns the options name for one table. */
static int read_points(const char *file, const opts *o, int with_mode, lr_ring_points *p, lr_error *err)
{
  memset(p, 0, sizeof *p);
  if (!o->vcol || (!o->rcol && !(o->rin && o->rout)))
    return lr_error_set(err, LR_EUSAGE, "give --v COL and --r COL (or --r-in COL --r-out COL)");
  if (o->rcol && (o->rin || o->rout))
    return lr_error_set(err, LR_EUSAGE, "give either --r COL or --r-in COL --r-out COL, not both");
  lr_ring_columns c = {o->rcol, o->rin, o->rout, o->vcol, o->sigma, with_mode ? o->by : NULL};
  return lr_ring_points_read(file, &c, p, err);
}

static lr_ringfit_options fit_options(const opts *o)
{
  return (lr_ringfit_options){o->level, o->ci, o->reps, o->seed};
}

static int report(const lr_ringfit *f, const lr_ring_points *p, const opts *o, int v2, lr_error *err)
{
  if (o->band && lr_ringfit_write_band(o->band, f, p, v2, o->band_from, o->band_to, o->band_points, o->level, err))
    return LR_EIO;
  FILE *dfp = stderr;
  lr_atomic a;
  if (o->diag) {
    if (lr_atomic_open(&a, o->diag, err))
      return LR_EIO;
    dfp = a.fp;
    fputs("rss\tdof\tscale\tn\tconvergence\tevaluations\tboot_failed\n", dfp);
    fprintf(dfp, "%.12g\t%g\t%.12g\t%zu\t%s\t%d\t%zu\n", f->fit.rss, f->fit.dof, f->fit.scale,
            f->fit.n, nlopt_result_to_string((nlopt_result)f->fit.nlopt_status), f->fit.evaluations,
            f->boot_failed);
    if (lr_atomic_commit(&a, err))
      return LR_EIO;
  } else {
    fprintf(dfp, "%s: rss %.6g, dof %g, n %zu, converged (%s) after %d evaluations\n", prog,
            f->fit.rss, f->fit.dof, f->fit.n,
            nlopt_result_to_string((nlopt_result)f->fit.nlopt_status), f->fit.evaluations);
  }
  if (f->warning[0])
    fprintf(stderr, "%s: %s\n", prog, f->warning);
  for (size_t j = 0; j < f->np; j++)
    if (f->p[j].at_bound)
      fprintf(stderr, "%s: %s = %g sits on its search bound\n", prog, f->p[j].name, f->p[j].estimate);
  if (o->ci == LR_CI_BOOTSTRAP && f->boot_failed)
    fprintf(stderr, "%s: %zu bootstrap resamples could not be fitted and were skipped\n", prog,
            f->boot_failed);
  lr_ringfit_options fo = fit_options(o);
  lr_ringfit_print(stdout, f, &fo);
  return LR_OK;
}

static int cmd_v1(int npos, char **pos, const opts *o, lr_error *err)
{
  if (npos != 1)
    return lr_error_set(err, LR_EUSAGE, "v1 needs one FILE");
  lr_ring_points p;
  lr_ringfit f;
  lr_ringfit_options fo = fit_options(o);
  int st = read_points(pos[0], o, 0, &p, err);
  if (!st)
    st = lr_ringfit_v1(p.r, p.v, p.s, p.n, &fo, &f, err);
  if (!st)
    st = report(&f, &p, o, 0, err);
  lr_ring_points_free(&p);
  return st;
}

static int cmd_v2(int npos, char **pos, const opts *o, lr_error *err)
{
  if (npos != 1)
    return lr_error_set(err, LR_EUSAGE, "v2 needs one FILE");
  if (!o->by)
    return lr_error_set(err, LR_EUSAGE, "v2 needs --by MODE_COL");
  if (!o->joint == !(o->have_va && o->have_mua) || (o->joint && (o->have_va || o->have_mua)))
    return lr_error_set(err, LR_EUSAGE, "v2 needs either --va X --mua Y or --joint SINGLE_RING_FILE");
  lr_ring_points p, s = {0};
  lr_ringfit f;
  lr_ringfit_options fo = fit_options(o);
  int st = read_points(pos[0], o, 1, &p, err);
  if (!st && o->joint) {
    opts js = *o; /* the single-ring file's own column names where given */
    if (o->jrcol || o->jrin || o->jrout)
      js.rcol = o->jrcol, js.rin = o->jrin, js.rout = o->jrout;
    js.vcol = o->jvcol ? o->jvcol : o->vcol;
    js.sigma = o->jsigma ? o->jsigma : o->sigma;
    st = read_points(o->joint, &js, 0, &s, err);
  }
  if (!st)
    st = lr_ringfit_v2(p.r, p.v, p.s, p.mode, p.n, (const char *const *)p.modes, p.nmodes, o->va,
                       o->mua, o->joint ? s.r : NULL, s.v, s.s, s.n, &fo, &f, err);
  if (!st)
    st = report(&f, &p, o, 1, err);
  lr_ring_points_free(&p);
  lr_ring_points_free(&s);
  return st;
}

static int cmd_synth(int npos, const opts *o, lr_error *err)
{
  if (npos != 0)
    return lr_error_set(err, LR_EINVAL, "synth takes no FILE");
  if (!o->have_va || !o->have_mua || !o->radii || !o->have_noise)
    return lr_error_set(err, LR_EUSAGE, "synth needs --va, --mua, --radii, --noise (and --per-radius, --seed)");
  double radii[256];
  size_t nr = 0;
  char *buf = strdup(o->radii);
  if (!buf)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  int st = LR_OK;
  for (char *tok = strtok(buf, ","); tok && !st; tok = strtok(NULL, ",")) {
    if (nr == 256)
      st = lr_error_set(err, LR_EINVAL, "option --radii: at most 256 radii");
    else
      st = lr_cli_double("--radii", tok, &radii[nr++], err);
  }
  free(buf);
  if (st)
    return st;
  if (nr == 0 || o->per_radius == 0)
    return lr_error_set(err, LR_EUSAGE, "synth needs at least one radius and --per-radius >= 1");
  size_t n = nr * o->per_radius;
  double *r = malloc(2 * n * sizeof *r);
  if (!r)
    return lr_error_set(err, LR_ENOMEM, "out of memory");
  st = lr_synth_v1(o->va, o->mua, radii, nr, o->per_radius, o->noise, o->seed, r, r + n, err);
  if (!st) {
    puts("r\tv");
    for (size_t i = 0; i < n; i++) {
      lr_fprint_num(stdout, r[i]);
      putchar('\t');
      lr_fprint_num(stdout, r[n + i]);
      putchar('\n');
    }
  }
  free(r);
  return st;
}

int main(int argc, char **argv)
{
  lr_cli_init();
  enum { O_R = 256, O_RIN, O_ROUT, O_V, O_SIGMA, O_BY, O_LEVEL, O_CI, O_REPS, O_SEED, O_BAND,
         O_DIAG, O_VA, O_MUA, O_JOINT, O_RADII, O_PER, O_NOISE, O_BAND_RANGE, O_JR, O_JRIN, O_JROUT, O_JV, O_JSIGMA };
  static const struct option longopts[] = {
      {"r", required_argument, 0, O_R},         {"r-in", required_argument, 0, O_RIN},
      {"r-out", required_argument, 0, O_ROUT},  {"v", required_argument, 0, O_V},
      {"sigma", required_argument, 0, O_SIGMA}, {"by", required_argument, 0, O_BY},
      {"level", required_argument, 0, O_LEVEL}, {"ci", required_argument, 0, O_CI},
      {"reps", required_argument, 0, O_REPS},   {"seed", required_argument, 0, O_SEED},
      {"band", required_argument, 0, O_BAND},   {"diagnostics", required_argument, 0, O_DIAG},
      {"va", required_argument, 0, O_VA},       {"mua", required_argument, 0, O_MUA},
      {"joint", required_argument, 0, O_JOINT}, {"radii", required_argument, 0, O_RADII},
      {"per-radius", required_argument, 0, O_PER}, {"noise", required_argument, 0, O_NOISE},
      {"band-range", required_argument, 0, O_BAND_RANGE},
      {"joint-r", required_argument, 0, O_JR},  {"joint-r-in", required_argument, 0, O_JRIN},
      {"joint-r-out", required_argument, 0, O_JROUT}, {"joint-v", required_argument, 0, O_JV},
      {"joint-sigma", required_argument, 0, O_JSIGMA},
      LR_CLI_STANDARD_OPTIONS,
      {0, 0, 0, 0}};
  opts o = {.level = 0.80, .ci = LR_CI_PROFILE, .reps = 2000, .seed = 1, .per_radius = 1,
            .band_from = NAN, .band_to = NAN, .band_points = 101};
  lr_error err = {""};
  if (argc < 2)
    return usage(stderr), LR_EXIT_USAGE;
  if (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))
    return usage(stdout), LR_EXIT_OK;
  if (!strcmp(argv[1], "--version"))
    return puts(PACKAGE_STRING), LR_EXIT_OK;
  const char *cmd = argv[1];
  optind = 2;
  opterr = 0;
  int c, st = LR_OK;
  unsigned char seen[256 + LR_CLI_MAXOPTS] = {0};
  static const int repeatable[] = {0};
  while ((c = getopt_long(argc, argv, ":h", longopts, NULL)) != -1 && !st) {
    if (lr_cli_repeated(seen, c, repeatable, longopts, &err)) /* a second value would be dropped */
      return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
    switch (c) {
    case O_BAND_RANGE: {
      char *end;
      o.band_from = strtod(optarg, &end);
      if (*end == ':')
        o.band_to = strtod(end + 1, &end);
      if (*end == ':')
        o.band_points = (int)strtol(end + 1, &end, 10);
      if (*end || !(o.band_to > o.band_from) || !(o.band_from >= 0) || o.band_points < 2 || o.band_points > 100000)
        st = lr_error_set(&err, LR_EINVAL,
                          "option --band-range: '%s' is not R1:R2[:N] with 0 <= R1 < R2, N >= 2", optarg);
      break;
    }
    case O_R: o.rcol = optarg; break;
    case O_RIN: o.rin = optarg; break;
    case O_ROUT: o.rout = optarg; break;
    case O_V: o.vcol = optarg; break;
    case O_SIGMA: o.sigma = optarg; break;
    case O_BY: o.by = optarg; break;
    case O_BAND: o.band = optarg; break;
    case O_DIAG: o.diag = optarg; break;
    case O_JOINT: o.joint = optarg; break;
    case O_JR: o.jrcol = optarg; break;
    case O_JRIN: o.jrin = optarg; break;
    case O_JROUT: o.jrout = optarg; break;
    case O_JV: o.jvcol = optarg; break;
    case O_JSIGMA: o.jsigma = optarg; break;
    case O_RADII: o.radii = optarg; break;
    case O_LEVEL:
      st = lr_cli_double("--level", optarg, &o.level, &err);
      if (!st && !(o.level > 0 && o.level < 1))
        st = lr_error_set(&err, LR_EINVAL, "option --level: %g is not in (0, 1)", o.level);
      break;
    case O_VA: st = lr_cli_double("--va", optarg, &o.va, &err), o.have_va = 1; break;
    case O_MUA: st = lr_cli_double("--mua", optarg, &o.mua, &err), o.have_mua = 1; break;
    case O_NOISE: st = lr_cli_double("--noise", optarg, &o.noise, &err), o.have_noise = 1; break;
    case O_REPS: st = lr_cli_ulong("--reps", optarg, &o.reps, &err); break;
    case O_SEED: st = lr_cli_ulong("--seed", optarg, &o.seed, &err); break;
    case O_PER: st = lr_cli_ulong("--per-radius", optarg, &o.per_radius, &err); break;
    case O_CI:
      if (!strcmp(optarg, "wald")) o.ci = LR_CI_WALD;
      else if (!strcmp(optarg, "profile")) o.ci = LR_CI_PROFILE;
      else if (!strcmp(optarg, "bootstrap")) o.ci = LR_CI_BOOTSTRAP;
      else st = lr_error_set(&err, LR_EINVAL, "option --ci: unknown method '%s'", optarg);
      break;
    default: return lr_cli_standard_option(prog, c, argv, usage);
    }
  }
  if (st)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
  int npos = argc - optind;
  char **pos = argv + optind;
  if (!strcmp(cmd, "v1"))
    st = cmd_v1(npos, pos, &o, &err);
  else if (!strcmp(cmd, "v2"))
    st = cmd_v2(npos, pos, &o, &err);
  else if (!strcmp(cmd, "synth"))
    st = cmd_synth(npos, &o, &err);
  else
    return lr_cli_fail(prog, LR_EXIT_USAGE, "unknown command '%s' (try --help)", cmd);
  if (st)
    return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  return fflush(stdout) == 0 ? LR_EXIT_OK : lr_cli_fail(prog, LR_EXIT_IO, "cannot write the output");
}
