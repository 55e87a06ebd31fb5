/* rheo-kin: tissue kinematics of a simulated run (ring velocities, flow mode, strain,
   rearrangement rate, tau, elongation) as one summary row, plus the component fields. */
#include "config.h"

#include "cli/common.h"
#include "io/atomic.h"
#include "io/format.h"
#include "runio/runread.h"
#include "kin/analysis.h"
#include "kin/tracked.h"

#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *prog = "rheo-kin";

static void usage(FILE *fp)
{
  fprintf(fp,
    "Usage: rheo-kin RUN.h5 [--from HOURS] [--to HOURS] [--sigma CELLS] [--cutoff SIGMAS]\n"
    "                [--intercept] [--frame-links K] [--at X,Y]... [-o SUMMARY.tsv]\n"
    "                [--fields FIELDS.tsv] [--flow FLOW.tsv] [--rings RINGS.tsv] [--write-h5]\n"
    "       rheo-kin --cells CELLS.csv --links LINKS.csv --dt-min MIN --um-per-px X --m0-um L\n"
    "                [--at X,Y]... [same options]\n"
    "Kinematics of a rheo-sim run (the paper's Methods): mean angular velocity and speed of each\n"
    "ring over a steady window, the double ring's flow mode, kernel-averaged cell strain and\n"
    "rearrangement rate at sample points, tau (slope of eps_cell_dev on epsdot_r_dev over the\n"
    "xx, yy, xy components, through the origin unless --intercept; minutes), elongation.\n"
    "\n"
    "  --from, --to H   steady window (default: the last half of the run)\n"
    "  --sigma CELLS    kernel sd in cell lengths sqrt(A0) (default 0.75, the paper's)\n"
    "  --cutoff S       kernel cut-off in sigmas (default 3)\n"
    "  --frame-links K  rearrangements from the neighbour pairs that differ between every K-th\n"
    "                   frame of the window, as tracked experiments count them (default: every\n"
    "                   logged T1 and tissue-edge change; a pair that meets and parts between\n"
    "                   two compared frames is missed, so tau grows with K)\n"
    "  --at X,Y         a sample point in um (repeatable; default: a grid across the contact of a\n"
    "                   double ring, 16 points on the mid-radius of every other ring)\n"
    "  -o FILE          the summary (default: standard output)\n"
    "  --fields FILE    columns x y (um) component eps_cell_dev (no unit) epsdot_r_dev (1/h) ...\n"
    "  --flow FILE      one row per sample point: x y (um) vx vy (um/h), the flow's velocity there\n"
    "                   (intercept of the kernel-weighted least-squares fit v0 + G (r - p)),\n"
    "                   averaged over the window's frames\n"
    "  --rings FILE     one row per ring (every ring of a concentric run): ring r_in_um r_out_um\n"
    "                   r_um (rms radius) omega_rad_per_h v_um_per_h stable_share; rheo-fit v1\n"
    "                   reads it (--r-in r_in_um --r-out r_out_um --v v_um_per_h)\n"
    "  --write-h5       also store the summary (attributes) and the fields (x, y, component 0/1/2\n"
    "                   for xx/yy/xy, then the four field columns) in RUN.h5 under /analysis\n"
    "Tracked cells (experiments): CELLS has columns frame,cell,x,y (centroids in pixels), LINKS\n"
    "frame,cell_a,cell_b (neighbour pairs); M0 = L^2 (the paper: 32.5 um), cell length L; links\n"
    "appearing or disappearing between consecutive frames among cells present in both are the\n"
    "topological events; the window defaults to the whole series; default sample points: a 5 x 5\n"
    "grid over the first frame's cells (--at X,Y in um). No rings: mode and speeds are NaN;\n"
    "no outlines: the elongation is NaN.\n"
    "Mode: that of a double ring, else the geometry (single, concentric, disk).\n"
    "Mode rule: a ring is stable when >= 80%% of the window's frames share the sign of its mean\n"
    "angular velocity; two stable rings are ODR (opposite signs) or SDR (same); otherwise\n"
    "oscillating when a ring reverses >= 3 times, else unstable.\n"
    "Summary columns: mode omega1 omega2 v1 v2 v_mean tau_min tau_r2 n_points elongation n_t1\n"
    "from_h to_h tau_indirect_min rearrangement_share (omega in rad/h, v in um/h; NaN with the\n"
    "reason on stderr when undefined). FIELDS also gives epsdot_total_dev (the flow's strain rate:\n"
    "symmetric part of the kernel average of the cells' own velocity gradients, from their\n"
    "vertices' velocities; for files without them and for tracked cells, of the kernel-weighted\n"
    "least-squares plane through the cells' velocities) and epsdot_r_indirect_dev = total - D\n"
    "eps/Dt (the indirect estimate of Tlili et al. 2020; D eps/Dt, the rate along the cells'\n"
    "paths, is the strain's slope in time at the point plus its advection v . grad eps), so one\n"
    "estimator can check the other (tau_indirect_min from it), and rearrangement_share, the rms of\n"
    "epsdot_r_dev over that of epsdot_total_dev at the sample points, is the share of the flow's\n"
    "strain rate that rearrangements carry (NaN without velocities); every rate column (epsdot_*)\n"
    "is in 1/h, the strain eps_cell_dev has no unit, tau = strain / rate.\n"
    "Exit status: 0 success, 1 bad input data, 2 usage error, 3 file error.\n");
}

static void summary(FILE *fp, const lr_analysis *a)
{
  double v[LR_ANALYSIS_NSUMMARY];
  lr_analysis_summary(a, v);
  for (int k = 0; k < LR_ANALYSIS_NSUMMARY; k++)
    fprintf(fp, "%s%s", lr_analysis_summary_names[k], k + 1 < LR_ANALYSIS_NSUMMARY ? "\t" : "\n");
  lr_fprint_row(fp, lr_analysis_mode_text(a), v + 1, LR_ANALYSIS_NSUMMARY - 1);
}

static int write_fields(const char *path, const lr_analysis *a, lr_error *err)
{
  lr_atomic at;
  if (lr_atomic_open(&at, path, err))
    return LR_EIO;
  static const char *comp[3] = {"xx", "yy", "xy"};
  fputs("x\ty\tcomponent\teps_cell_dev\tepsdot_r_dev\tepsdot_total_dev\tepsdot_r_indirect_dev\n", at.fp);
  for (int p = 0; p < a->nsample; p++)
    for (int c = 0; c < 3; c++) {
      lr_fprint_num(at.fp, a->sample[2 * p]);
      fputc('\t', at.fp);
      lr_fprint_num(at.fp, a->sample[2 * p + 1]);
      fprintf(at.fp, "\t%s\t", comp[c]);
      lr_fprint_num(at.fp, a->eps_dev[3 * p + c]);
      fputc('\t', at.fp);
      lr_fprint_num(at.fp, a->rate_dev[3 * p + c]);
      fputc('\t', at.fp);
      lr_fprint_num(at.fp, a->total_dev[3 * p + c]);
      fputc('\t', at.fp);
      lr_fprint_num(at.fp, a->indirect_dev[3 * p + c]);
      fputc('\n', at.fp);
    }
  return lr_atomic_commit(&at, err);
}

/* One row per sample point: the flow's velocity there (where the shear of a contact sits). */
static int write_flow(const char *path, const lr_analysis *a, lr_error *err)
{
  lr_atomic at;
  if (lr_atomic_open(&at, path, err))
    return LR_EIO;
  fputs("x\ty\tvx\tvy\n", at.fp);
  for (int p = 0; p < a->nsample; p++) {
    double row[4] = {a->sample[2 * p], a->sample[2 * p + 1], a->velocity[2 * p], a->velocity[2 * p + 1]};
    lr_fprint_row(at.fp, NULL, row, 4);
  }
  return lr_atomic_commit(&at, err);
}

/* One row per ring: the table rheo-fit v1 takes (--r-in r_in_um --r-out r_out_um --v v_um_per_h),
   e.g. for the concentric rings of the high-throughput single-ring assay. */
static int write_rings(const char *path, const lr_analysis *a, lr_error *err)
{
  lr_atomic at;
  if (lr_atomic_open(&at, path, err))
    return LR_EIO;
  fputs("ring\tr_in_um\tr_out_um\tr_um\tomega_rad_per_h\tv_um_per_h\tstable_share\n", at.fp);
  for (int k = 0; k < a->nrings; k++) {
    char ring[16];
    snprintf(ring, sizeof ring, "%d", k);
    lr_fprint_row(at.fp, ring, a->rings + 6 * k, 6);
  }
  return lr_atomic_commit(&at, err);
}

int main(int argc, char **argv)
{
  lr_cli_init();
  enum { O_FROM = 256, O_TO, O_SIGMA, O_CUT, O_ICEPT, O_AT, O_FIELDS, O_CELLS,
         O_LINKS, O_DT, O_PX, O_M0, O_WRITE, O_RINGS, O_FLOW, O_FRAMES };
  static const struct option longopts[] = {
      {"from", required_argument, 0, O_FROM},   {"to", required_argument, 0, O_TO},
      {"sigma", required_argument, 0, O_SIGMA}, {"cutoff", required_argument, 0, O_CUT},
      {"intercept", no_argument, 0, O_ICEPT},   {"at", required_argument, 0, O_AT},
      {"output", required_argument, 0, 'o'},    {"fields", required_argument, 0, O_FIELDS},
      LR_CLI_STANDARD_OPTIONS,
      {"cells", required_argument, 0, O_CELLS}, {"links", required_argument, 0, O_LINKS},
      {"dt-min", required_argument, 0, O_DT},   {"um-per-px", required_argument, 0, O_PX},
      {"m0-um", required_argument, 0, O_M0},    {"write-h5", no_argument, 0, O_WRITE},
      {"rings", required_argument, 0, O_RINGS}, {"flow", required_argument, 0, O_FLOW},
      {"frame-links", required_argument, 0, O_FRAMES}, {0, 0, 0, 0}};
  int write_h5 = 0;
  const char *cells = NULL, *links = NULL;
  double dt_min = NAN, um_px = NAN, m0_um = NAN;
  lr_analysis_options o = LR_ANALYSIS_PAPER;
  const char *out = NULL, *fields = NULL, *rings = NULL, *flow = NULL;
  double pts[2 * 256];
  lr_error err = {""};
  int c;
  opterr = 0;
  unsigned char seen[256 + LR_CLI_MAXOPTS] = {0};
  static const int repeatable[] = {O_AT, O_ICEPT, O_WRITE, 0};
  while ((c = getopt_long(argc, argv, ":o:h", longopts, NULL)) != -1) {
    if (lr_cli_repeated(seen, c, repeatable, longopts, &err))
      return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
    int st = LR_OK;
    switch (c) {
    case O_FROM: st = lr_cli_double("--from", optarg, &o.from_h, &err); break;
    case O_TO: st = lr_cli_double("--to", optarg, &o.to_h, &err); break;
    case O_SIGMA:
      st = lr_cli_double("--sigma", optarg, &o.sigma_cells, &err);
      if (!st && !(o.sigma_cells > 0))
        st = lr_error_set(&err, LR_EINVAL, "option --sigma: %g is not > 0", o.sigma_cells);
      break;
    case O_CUT:
      st = lr_cli_double("--cutoff", optarg, &o.cutoff_sigmas, &err);
      if (!st && !(o.cutoff_sigmas > 0))
        st = lr_error_set(&err, LR_EINVAL, "option --cutoff: %g is not > 0", o.cutoff_sigmas);
      break;
    case O_ICEPT: o.intercept = 1; break;
    case O_FRAMES: {
      double k;
      st = lr_cli_double("--frame-links", optarg, &k, &err);
      if (!st && !(k >= 1 && k <= 1e6 && k == floor(k)))
        st = lr_error_set(&err, LR_EINVAL, "option --frame-links: %s is not a whole number of frames >= 1", optarg);
      o.frame_links = st ? 0 : (int)k;
      break;
    }
    case O_AT: {
      char *end;
      if (o.npts == 256)
        return lr_cli_fail(prog, LR_EXIT_USAGE, "at most 256 --at points");
      pts[2 * o.npts] = strtod(optarg, &end);
      if (*end != ',' || (pts[2 * o.npts + 1] = strtod(end + 1, &end), *end != '\0'))
        return lr_cli_fail(prog, LR_EXIT_USAGE, "option --at: '%s' is not X,Y", optarg);
      o.npts++;
      o.pts = pts;
      break;
    }
    case O_WRITE: write_h5 = 1; break;
    case O_CELLS: cells = optarg; break;
    case O_LINKS: links = optarg; break;
    case O_DT: st = lr_cli_double("--dt-min", optarg, &dt_min, &err); break;
    case O_PX: st = lr_cli_double("--um-per-px", optarg, &um_px, &err); break;
    case O_M0: st = lr_cli_double("--m0-um", optarg, &m0_um, &err); break;
    case 'o': out = optarg; break;
    case O_FIELDS: fields = optarg; break;
    case O_RINGS: rings = optarg; break;
    case O_FLOW: flow = optarg; break;
    default: return lr_cli_standard_option(prog, c, argv, usage);
    }
    if (st)
      return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
  }
  lr_analysis a;
  int st;
  if (cells || links) {
    if (!cells || !links || isnan(dt_min) || isnan(um_px) || isnan(m0_um))
      return lr_cli_fail(prog, LR_EXIT_USAGE, "tracked cells need --cells, --links, --dt-min, --um-per-px and --m0-um");
    if (!(dt_min > 0 && um_px > 0 && m0_um > 0))
      return lr_cli_fail(prog, LR_EXIT_USAGE, "--dt-min, --um-per-px and --m0-um must be > 0");
    if (argc != optind)
      return lr_cli_fail(prog, LR_EXIT_USAGE, "unexpected argument '%s' with --cells", argv[optind]);
    if (rings)
      return lr_cli_fail(prog, LR_EXIT_USAGE, "--rings needs a run file: tracked cells have no rings");
    if (o.frame_links)
      return lr_cli_fail(prog, LR_EXIT_USAGE, "--frame-links needs a run file: tracked cells' links are a frame's");
    st = lr_analysis_tracked(cells, links, dt_min, um_px, m0_um, &o, &a, &err);
    if (st)
      return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
  } else {
    if (argc - optind != 1)
      return lr_cli_fail(prog, LR_EXIT_USAGE, "give one RUN.h5 (try --help)");
    lr_run run;
    st = lr_run_read(argv[optind], &run, &err);
    if (st)
      return lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg);
    if (!run.complete)
      fprintf(stderr, "%s: warning: %s is marked incomplete (the run stopped before t_end_h): it holds "
                      "%.4g to %.4g h\n", prog, argv[optind], run.time[0], run.time[run.nf - 1]);
    st = lr_analysis_run(&run, &o, &a, &err);
    lr_run_free(&run);
    if (st) {
      lr_analysis_free(&a);
      return lr_cli_fail(prog, lr_cli_exit_code(st), "%s: %s", argv[optind], err.msg);
    }
  }
  if (a.note[0])
    fprintf(stderr, "%s: %s\n", prog, a.note);
  if (write_h5 && !cells && (st = lr_analysis_store(argv[optind], &a, &o, &err))) {
    lr_analysis_free(&a);
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  }
  if (fields && write_fields(fields, &a, &err))
    st = LR_EIO;
  if (!st && flow && write_flow(flow, &a, &err))
    st = LR_EIO;
  if (!st && rings && write_rings(rings, &a, &err))
    st = LR_EIO;
  if (!st && out) {
    lr_atomic at;
    if (lr_atomic_open(&at, out, &err))
      st = LR_EIO;
    else {
      summary(at.fp, &a);
      st = lr_atomic_commit(&at, &err);
    }
  } else if (!st)
    summary(stdout, &a);
  lr_analysis_free(&a);
  if (st)
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  return LR_EXIT_OK;
}
