/* rheo-sim: the reference simulator, an active dry/wet vertex model on rings, to HDF5. */
#include "config.h"

#include "base/clock.h"
#include "base/heap.h"
#include "cli/common.h"
#include "runio/paramfile.h"
#include "runio/runfile.h"
#include "model/runloop.h"

#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *prog = "rheo-sim";

static void usage(FILE *fp)
{
  fprintf(fp,
    "Usage: rheo-sim [CONFIG.ini] [--set key=value]... [--seed N] [--quiet] -o RUN.h5\n"
    "Simulates an active vertex model of a confined epithelium (dry: substrate friction; wet:\n"
    "plus junctional viscosity eta) on a single ring, concentric rings, a double ring or a disk\n"
    "and writes frames every t_out_h and every topological change to RUN.h5 (HDF5; schema in\n"
    "src/runio/runfile-schema.md of the sources, installed as share/doc/liverheo/runfile-schema.md).\n"
    "\n"
    "  CONFIG.ini       parameters (default: the built-in values of data/params/default.ini);\n"
    "                   a first key base = FILE reads FILE first, relative to CONFIG.ini\n"
    "  --set key=value  override one parameter (repeatable; applied after CONFIG.ini)\n"
    "  --seed N         random seed (default 1): same parameters and seed, same bits\n"
    "  -o, --output F   the run file to write (required)\n"
    "  --quiet          no progress line and no summary (warnings are still printed)\n"
    "  --list-keys      print every parameter key with its default and meaning\n"
    "  --help, --version\n"
    "\n"
    "Exit status: 0 success, 1 bad parameters or a blow-up (the message names the step and\n"
    "cell), 2 usage error, 3 file error, 128 + N after signal N. A run that stops early leaves\n"
    "RUN.h5 readable, with its root attribute complete = 0; on SIGINT or SIGTERM (Ctrl-C, a\n"
    "batch system's time limit) it first writes every frame made so far and /numerics.\n");
}

static void list_keys(void)
{
  lr_params p;
  lr_params_default(&p);
  for (int k = 0; k < lr_param_nkeys; k++) {
    char buf[64];
    lr_paramfile_format(&p, &lr_param_keys[k], buf, sizeof buf);
    printf("%s\t%s\t%s\n", lr_param_keys[k].name, buf, lr_param_keys[k].doc);
  }
}

/* The signal that asked the run to stop (SIGINT, SIGTERM), 0 while none did. */
static volatile sig_atomic_t stop_signal = 0;

static void on_stop(int sig) { stop_signal = sig; }

static void catch_stops(void)
{
  struct sigaction a;
  memset(&a, 0, sizeof a);
  a.sa_handler = on_stop;
  a.sa_flags = SA_RESETHAND | SA_RESTART; /* a second signal stops at once; writes go on */
  sigemptyset(&a.sa_mask);
  sigaction(SIGINT, &a, NULL);
  sigaction(SIGTERM, &a, NULL);
}

/* What the frame callback needs: the file, the progress line, the test hook. */
typedef struct {
  lr_runfile *f;
  int progress;
  double t0;
  unsigned long frames, kill_at;
} run_state;

static int on_frame(lr_sim *s, void *user, lr_error *err)
{
  run_state *rs = user;
  int st = lr_runfile_frame(rs->f, s, err);
  if (st)
    return st;
  if (rs->frames++ == rs->kill_at && rs->kill_at) /* frames after the first */
    raise(SIGKILL);
  if (rs->progress && s->t > 0) {
    double el = lr_clock_now() - rs->t0, frac = s->t / s->p.t_end_h;
    fprintf(stderr, "\r%s: t = %.1f / %.1f h (%3.0f%%), ETA %.0f s   ", prog, s->t, s->p.t_end_h,
            100 * frac, el / frac * (1 - frac));
  }
  return LR_OK;
}

int main(int argc, char **argv)
{
  lr_cli_init();
  enum { O_SET = 256, O_SEED, O_QUIET, O_LIST, O_KILL };
  static const struct option longopts[] = {
      {"set", required_argument, 0, O_SET},        {"seed", required_argument, 0, O_SEED},
      {"quiet", no_argument, 0, O_QUIET},          {"output", required_argument, 0, 'o'},
      {"list-keys", no_argument, 0, O_LIST},       {"kill-at-frame", required_argument, 0, O_KILL},
      LR_CLI_STANDARD_OPTIONS,
      {0, 0, 0, 0}};
  const char *out = NULL, *sets[256];
  int nsets = 0, quiet = 0, c;
  unsigned long seed = 1, kill_at = 0;
  lr_error err = {""};
  lr_heap_keep();
  opterr = 0;
  unsigned char seen[256 + LR_CLI_MAXOPTS] = {0};
  static const int repeatable[] = {O_SET, O_QUIET, 0};
  while ((c = getopt_long(argc, argv, ":o:h", longopts, NULL)) != -1) {
    if (lr_cli_repeated(seen, c, repeatable, longopts, &err))
      return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
    switch (c) {
    case O_SET:
      if (nsets == 256)
        return lr_cli_fail(prog, LR_EXIT_USAGE, "too many --set options");
      sets[nsets++] = optarg;
      break;
    case O_SEED:
      if (lr_cli_ulong("--seed", optarg, &seed, &err))
        return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
      break;
    case O_KILL: /* testing: die by SIGKILL after writing this many frames */
      if (lr_cli_ulong("--kill-at-frame", optarg, &kill_at, &err))
        return lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg);
      break;
    case O_QUIET: quiet = 1; break;
    case 'o': out = optarg; break;
    case O_LIST: list_keys(); return LR_EXIT_OK;
    default: return lr_cli_standard_option(prog, c, argv, usage);
    }
  }
  if (argc - optind > 1)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "unexpected argument '%s'", argv[optind + 1]);
  if (!out)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "give the output file with -o RUN.h5");
  lr_params p;
  lr_params_default(&p);
  int rst = optind < argc ? lr_paramfile_read(argv[optind], &p, &err) : LR_OK;
  if (rst)
    return lr_cli_fail(prog, lr_cli_exit_code(rst), "%s", err.msg);
  for (int k = 0; k < nsets; k++)
    if (lr_paramfile_set(sets[k], &p, &err))
      return lr_cli_fail(prog, LR_EXIT_DATA, "--set %s", err.msg);
  if (lr_params_check(&p, &err))
    return lr_cli_fail(prog, LR_EXIT_DATA, "%s%s", nsets ? "after --set: " : "", err.msg);
  char advice[LR_ERRLEN];
  if (lr_params_advice(&p, advice, sizeof advice))
    fprintf(stderr, "%s: warning: %s\n", prog, advice);

  double t0 = lr_clock_now();
  lr_sim *s = lr_sim_alloc(&p, seed, &err);
  if (!s)
    return lr_cli_fail(prog, LR_EXIT_DATA, "initial tissue: %s", err.msg);
  lr_runfile *f = lr_runfile_create(out, s, PACKAGE_VERSION, &err);
  if (!f) {
    lr_sim_free(s);
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  }
  run_state rs = {f, !quiet && isatty(STDERR_FILENO), t0, 0, kill_at};
  lr_run_hooks hooks = {on_frame, &rs, &stop_signal};
  long nsteps = lr_sim_run_steps(&p);
  catch_stops();
  int st = lr_sim_run(s, &hooks, &err);
  if (rs.progress)
    fputc('\n', stderr);
  int stopped = stop_signal, complete = st == LR_OK && !stopped;
  int cst = lr_runfile_close(f, s, complete, st ? NULL : &err);
  if (stopped && !st) {
    fprintf(stderr, "%s: stopped by %s at t = %.4f h (step %ld of %ld); %s holds its frames, "
                    "marked incomplete\n", prog, stopped == SIGINT ? "SIGINT" : "SIGTERM", s->t, s->step,
            nsteps, out);
    lr_sim_free(s);
    if (cst)
      return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
    return 128 + stopped;
  }
  if (!st) {
    /* warnings even with --quiet; the summary only without */
    char warning[LR_ERRLEN];
    const lr_sim_counts *n = lr_sim_counts_of(s);
    if (!quiet)
      fprintf(stderr, "%s: %d cells, %ld steps in %.2f s; T1s bulk %ld, detach %ld, join %ld "
                      "(%ld refused); zips %ld, splits %ld, holes closed %ld; %ld substeps, %ld capped "
                      "and %ld held moves; %.1f CG iterations and %.0f local relaxations a step; "
                      "stiffest mode at the end %.0f /h, dt times it %.2f (stable below 2)\n",
              prog, s->mesh->nc, nsteps, lr_clock_now() - t0, n->n_t1[0], n->n_t1[1], n->n_t1[2], n->refused_t1,
              n->n_t1[LR_T1_ZIP], n->n_t1[LR_T1_SPLIT], n->holes_closed, n->substeps, n->capped_moves,
              n->held_moves, (double)n->cg_iterations / (nsteps + 1), (double)n->relaxations / (nsteps + 1),
              s->stiffest_rate, s->stiffest_rate * p.dt_h);
    if (lr_sim_run_warning(s, warning, sizeof warning))
      fprintf(stderr, "%s: warning: %s\n", prog, warning);
  }
  lr_sim_free(s);
  if (st)
    return lr_cli_fail(prog, st == LR_EIO ? LR_EXIT_IO : LR_EXIT_DATA, "%s", err.msg);
  if (cst)
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  return LR_EXIT_OK;
}
