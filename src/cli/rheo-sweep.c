/* rheo-sweep: replicates and parameter sweeps of rheo-sim with their kinematics, on local cores,
   MPI ranks or a batch scheduler's job array, into one table per ensemble; resumable. */
#include "config.h"

#include "base/clock.h"
#include "base/heap.h"
#include "cli/common.h"
#include "io/atomic.h"
#include "sweep/sweeplocal.h"
#include "sweep/sweeptable.h"

#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>
#ifdef LR_WITH_MPI
#include <mpi.h>
#endif

static const char *prog = "rheo-sweep";

static void usage(FILE *fp)
{
  fprintf(fp,
    "Usage: rheo-sweep SWEEP.ini -o DIR [--jobs N] [--shard K/N | --merge] [--quiet]\n"
    "                  [--replicates N] [--set KEY=VALUE]... [--reanalyse]\n"
    "Runs every run of a sweep (points x replicates of rheo-sim, each with rheo-kin's analysis)\n"
    "and writes one table per ensemble. The sweep file's format: rheo-sweep(1).\n"
    "\n"
    "  -o, --output DIR  where to write (created): DIR/runs/ID.h5 (each run as rheo-sim writes it,\n"
    "                    its kinematics under /analysis), DIR/summary.tsv (a row per run),\n"
    "                    DIR/points.tsv (a row per point), DIR/commands.sh (each run's commands)\n"
    "  --jobs N          simulations at once on this machine (default: the number of cores)\n"
    "  --shard K/N       run only the K-th of N shares of the runs (a job array's task K), and\n"
    "                    write no tables\n"
    "  --merge           run nothing: write the tables once every run of every shard is there\n"
    "  --quiet           no progress line and no final line (failures are still reported)\n"
    "  --replicates N    replicates per point instead of the sweep file's (a quick look)\n"
    "  --set KEY=VALUE   a parameter fixed for every run, over [set] (repeatable; not a varied key)\n"
    "  --reanalyse       analyse again, with the sweep file's [kinematics], the finished runs\n"
    "                    analysed otherwise (their simulations kept; without it they are an error)\n"
    "  --help, --version\n"
    "\n"
    "Run r (from 0) is point r / replicates, replicate r %% replicates, with seed = base seed + r:\n"
    "DIR/commands.sh has the rheo-sim and rheo-kin commands that redo any run alone, bit for bit.\n"
    "Started again with the same command, a sweep redoes only the runs that did not finish (a\n"
    "killed sweep leaves no half-written table or run file); a finished run of other parameters\n"
    "than the sweep file's, or analysed with other [kinematics] (unless --reanalyse), is an\n"
    "error. The tables do not depend on --jobs, --shard or MPI.\n"
    "Under MPI (built with ./configure --with-mpi): mpirun -n N rheo-sweep SWEEP.ini -o DIR.\n"
    "\n"
    "Exit status: 0 every run succeeded, 1 some runs failed (their status column says why) or a\n"
    "bad sweep file, 2 usage error, 3 file error.\n");
}

/* What the progress line counts. */
typedef struct {
  int total, reused, done, failed, show;
  double t0;
} progress;

static void show(const progress *p)
{
  if (!p->show)
    return;
  double el = lr_clock_now() - p->t0;
  int left = p->total - p->reused - p->done;
  fprintf(stderr, "\r%s: %d / %d runs done, %d failed", prog, p->reused + p->done, p->total, p->failed);
  if (p->done > 0 && left > 0)
    fprintf(stderr, ", ETA %.0f s", el / p->done * left);
  fputs("   ", stderr);
}

/* testing: the whole process group dies by SIGKILL once this many runs are done (0: never) */
static unsigned long kill_after = 0;

/* After run r finished (ok: it succeeded): a failure is reported with its recorded error. */
static void finished(const lr_sweep *sw, const char *dir, int r, int ok, progress *p)
{
  lr_sweep_result res;
  lr_error err;
  if (++p->done == (int)kill_after)
    kill(0, SIGKILL);
  if (!ok && lr_sweep_run_state(sw, dir, r, &res, &err) == LR_SWEEP_DONE && !res.ok) {
    char id[32];
    lr_sweep_run_id(sw, r, id, sizeof id);
    p->failed++;
    fprintf(stderr, "%s%s: run %s failed: %s\n", p->show ? "\n" : "", prog, id, res.error);
  }
  show(p);
}

/* lr_sweep_run_local's callback */
typedef struct {
  const lr_sweep *sw;
  const char *dir;
  progress *p;
} local_context;

static void finished_local(int run, int ok, void *user)
{
  local_context *c = user;
  finished(c->sw, c->dir, run, ok, c->p);
}

#ifdef LR_WITH_MPI
/* Every rank takes the next run from a counter on rank 0 (MPI_Fetch_and_op), so ranks that
   finish early take more; runs in this process. */
static int run_mpi(const lr_sweep *sw, const char *dir, const int *todo, int n, progress *p, lr_error *err)
{
  int rank, st = LR_OK;
  long *counter, one = 1, got;
  MPI_Win win;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Win_allocate(rank == 0 ? sizeof(long) : 0, sizeof(long), MPI_INFO_NULL, MPI_COMM_WORLD, &counter, &win);
  if (rank == 0)
    *counter = 0;
  MPI_Barrier(MPI_COMM_WORLD);
  MPI_Win_lock_all(0, win);
  for (;;) {
    MPI_Fetch_and_op(&one, &got, MPI_LONG, 0, 0, MPI_SUM, win);
    MPI_Win_flush(0, win);
    if (got >= n || st)
      break;
    lr_sweep_result res;
    if ((st = lr_sweep_run_one(sw, dir, todo[got], PACKAGE_VERSION, &res, err)))
      break;
    finished(sw, dir, todo[got], res.ok, p);
  }
  MPI_Win_unlock_all(win);
  MPI_Win_free(&win);
  return st;
}
#endif

/* Parses "K/N" with 1 <= K <= N. */
static int parse_shard(const char *s, int *k, int *n)
{
  char *end;
  long a = strtol(s, &end, 10), b = *end == '/' ? strtol(end + 1, &end, 10) : 0;
  if (*end || a < 1 || b < 1 || a > b || b > 1000000)
    return -1;
  *k = (int)a, *n = (int)b;
  return 0;
}

/* Whether an MPI launcher started this process (Open MPI's mpirun, a PMI or PMIx one such as
   MPICH's or srun): a local sweep has no use for a singleton MPI_Init, which is slow. */
static int launched_by_mpi(void)
{
  return getenv("OMPI_COMM_WORLD_SIZE") || getenv("PMI_SIZE") || getenv("PMIX_RANK");
}

static int use_mpi = 0;

/* Ends the program with code on every rank (MPI) or this process. */
static int finish(int code)
{
#ifdef LR_WITH_MPI
  if (!use_mpi)
    return code;
  int size;
  MPI_Comm_size(MPI_COMM_WORLD, &size);
  if (code != LR_EXIT_OK && code != 1 && size > 1) {
    fflush(NULL);
    MPI_Abort(MPI_COMM_WORLD, code);
  }
  MPI_Finalize();
#endif
  return code;
}

/* The points whose parameters are valid but almost surely not meant: the first one's reason. */
static void warn_points(const lr_sweep *sw)
{
  int n = 0, first = -1;
  char advice[LR_ERRLEN], reason[LR_ERRLEN];
  for (int k = 0; k < sw->npoints; k++) {
    lr_params p;
    lr_error ignored;
    if (!lr_sweep_point_params(sw, k, &p, &ignored) && lr_params_advice(&p, advice, sizeof advice) && n++ == 0)
      first = k, memcpy(reason, advice, sizeof reason);
  }
  if (n == 1)
    fprintf(stderr, "%s: warning: point %d: %s\n", prog, first, reason);
  else if (n > 1)
    fprintf(stderr, "%s: warning: %d of %d points (the first: point %d): %s\n", prog, n, sw->npoints, first, reason);
}

/* Everything after the options: the runs' states, the runs to do, the tables. Returns the exit
   code; res and todo have room for every run. */
static int sweep(const lr_sweep *sw, const char *dir, int jobs, int shard_k, int shard_n, int merge, int quiet,
                 int rank, int ranks, lr_sweep_result *res, int *todo)
{
  lr_error err = {""};
  int nruns = lr_sweep_nruns(sw), ntodo = 0, mine = 0, st;
  char commands[4200];
  progress pr = {0, 0, 0, 0, !quiet && rank == 0 && isatty(STDERR_FILENO), lr_clock_now()};
  if (lr_sweep_pending(sw, dir, merge ? 1 : shard_k, merge ? 1 : shard_n, res, todo, &ntodo, &mine, &pr.failed,
                       &err))
    return lr_cli_fail(prog, LR_EXIT_DATA, "%s", err.msg);
  pr.reused = mine - ntodo;
  pr.total = mine;
  if (merge && ntodo > 0) {
    char id[32];
    lr_sweep_run_id(sw, todo[0], id, sizeof id);
    return lr_cli_fail(prog, LR_EXIT_DATA, "%d of %d runs are not finished (the first: %s/runs/%s.h5); "
                       "run the missing shards first", ntodo, nruns, dir, id);
  }
  if (rank == 0)
    warn_points(sw);
  snprintf(commands, sizeof commands, "%s/commands.sh", dir);
  if (rank == 0 && lr_sweep_write_commands(sw, dir, commands, &err))
    return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  show(&pr);
  if (ranks > 1) {
#ifdef LR_WITH_MPI
    st = run_mpi(sw, dir, todo, ntodo, &pr, &err);
    int any = st, all;
    MPI_Allreduce(&any, &all, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
    if (all && !st)
      st = lr_error_set(&err, LR_EIO, "another rank could not write its files");
#endif
  } else
    st = lr_sweep_run_local(sw, dir, todo, ntodo, jobs, PACKAGE_VERSION, finished_local,
                            &(local_context){sw, dir, &pr}, &err);
  if (pr.show)
    fputc('\n', stderr);
  if (st)
    return lr_cli_fail(prog, LR_EXIT_IO, "%s (the runs finished so far are kept: run the same "
                       "command again to go on)", err.msg);
  if (rank != 0)
    return LR_EXIT_OK;

  /* the tables, from the files: the same whichever way the runs were made */
  int failed = 0;
  if (shard_n == 1) {
    if (lr_sweep_write_tables(sw, dir, res, &failed, &err))
      return lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg);
  } else
    failed = pr.failed;
  if (!quiet && shard_n == 1)
    fprintf(stderr, "%s: %d runs (%d run now, %d finished before), %d failed, in %.1f s; tables: "
                    "%s/summary.tsv, %s/points.tsv\n", prog, pr.total, pr.done, pr.reused, failed,
            lr_clock_now() - pr.t0, dir, dir);
  else if (!quiet)
    fprintf(stderr, "%s: shard %d/%d: %d runs (%d run now, %d finished before), %d failed, in %.1f s; "
                    "rheo-sweep --merge writes the tables once every shard is done\n", prog, shard_k,
            shard_n, pr.total, pr.done, pr.reused, failed, lr_clock_now() - pr.t0);
  if (shard_n == 1) { /* explicit Euler past its limit: the step does not resolve the stiffest
                         mode, and the fold guard holds the moves it makes */
    int unstable = 0;
    for (int r = 0; r < lr_sweep_nruns(sw); r++)
      unstable += lr_sweep_past_limit(&res[r]);
    if (unstable)
      fprintf(stderr, "%s: warning: %d of %d runs ended past the step's stability limit "
                      "(dt_lambda > %g in %s/summary.tsv): the step did not resolve them; rerun them "
                      "with a smaller dt_h\n", prog, unstable, lr_sweep_nruns(sw), LR_EULER_LIMIT, dir);
  }
  return failed ? LR_EXIT_DATA : LR_EXIT_OK;
}

int main(int argc, char **argv)
{
  lr_cli_init();
  enum { O_JOBS = 256, O_SHARD, O_MERGE, O_QUIET, O_KILL, O_REPLICATES, O_SET, O_REANALYSE };
  static const struct option longopts[] = {
      {"output", required_argument, 0, 'o'}, {"jobs", required_argument, 0, O_JOBS},
      {"shard", required_argument, 0, O_SHARD}, {"merge", no_argument, 0, O_MERGE},
      {"quiet", no_argument, 0, O_QUIET},    {"kill-after-runs", required_argument, 0, O_KILL},
      {"replicates", required_argument, 0, O_REPLICATES}, {"set", required_argument, 0, O_SET},
      {"reanalyse", no_argument, 0, O_REANALYSE}, LR_CLI_STANDARD_OPTIONS,
      {0, 0, 0, 0}};
  int rank = 0, ranks = 1;
#ifdef LR_WITH_MPI
  if ((use_mpi = launched_by_mpi())) {
    MPI_Init(&argc, &argv);
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &ranks);
  }
#else
  /* under mpirun every rank would run every run */
  const char *mpi_size = getenv("OMPI_COMM_WORLD_SIZE") ? getenv("OMPI_COMM_WORLD_SIZE") : getenv("PMI_SIZE");
  (void)use_mpi;
  if (launched_by_mpi() && mpi_size && atoi(mpi_size) > 1)
    return lr_cli_fail(prog, LR_EXIT_USAGE, "started by mpirun with %s ranks, but built without MPI: "
                       "./configure --with-mpi, or run it without mpirun", mpi_size);
#endif
  const char *dir = NULL;
  long ncpu = sysconf(_SC_NPROCESSORS_ONLN);
  unsigned long jobs = ncpu > 0 ? (unsigned long)ncpu : 1;
  int shard_k = 1, shard_n = 1, merge = 0, quiet = 0, reanalyse = 0, c, seen_jobs = 0, seen_shard = 0,
      seen_replicates = 0, nsets = 0;
  unsigned long replicates = 0;
  const char *sets[16];
  lr_error err = {""};
  lr_heap_keep(); /* as rheo-sim */
  opterr = 0;
  while ((c = getopt_long(argc, argv, ":o:h", longopts, NULL)) != -1) {
    switch (c) {
    case 'o':
      if (dir)
        return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "-o given twice"));
      dir = optarg;
      break;
    case O_JOBS:
      if (seen_jobs++ || lr_cli_ulong("--jobs", optarg, &jobs, &err) || jobs < 1 || jobs > 4096)
        return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "option --jobs: '%s' %s", optarg,
                                  seen_jobs > 1 ? "given twice" : "is not an integer in [1, 4096]"));
      break;
    case O_SHARD:
      if (seen_shard++ || parse_shard(optarg, &shard_k, &shard_n))
        return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "option --shard: '%s' %s", optarg,
                                  seen_shard > 1 ? "given twice" : "is not K/N with 1 <= K <= N"));
      break;
    case O_MERGE: merge = 1; break;
    case O_KILL:
      if (lr_cli_ulong("--kill-after-runs", optarg, &kill_after, &err))
        return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "%s", err.msg));
      break;
    case O_QUIET: quiet = 1; break;
    case O_REANALYSE: reanalyse = 1; break;
    case O_REPLICATES:
      if (seen_replicates++ || lr_cli_ulong("--replicates", optarg, &replicates, &err) || replicates < 1 ||
          replicates > 100000)
        return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "option --replicates: '%s' %s", optarg,
                                  seen_replicates > 1 ? "given twice" : "is not an integer in [1, 100000]"));
      break;
    case O_SET:
      if (nsets == 16)
        return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "at most 16 --set options"));
      sets[nsets++] = optarg;
      break;
    default: return finish(lr_cli_standard_option(prog, c, argv, usage));
    }
  }
  if (argc - optind != 1)
    return finish(lr_cli_fail(prog, LR_EXIT_USAGE, argc == optind ? "give one SWEEP.ini (try --help)"
                                                                   : "unexpected argument '%s'", argv[optind + 1]));
  if (!dir)
    return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "give the output directory with -o DIR"));
  if (merge && seen_shard)
    return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "--merge writes the tables of all shards: give no --shard"));
  if (merge && reanalyse)
    return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "--merge runs nothing: give --reanalyse to the shards"));
  static lr_sweep sw;
  int st = lr_sweep_read(argv[optind], &sw, &err);
  if (st)
    return finish(lr_cli_fail(prog, lr_cli_exit_code(st), "%s", err.msg));
  for (int k = 0; k < nsets; k++) {
    char key[64];
    const char *eq = strchr(sets[k], '=');
    if (!eq || eq == sets[k] || (size_t)(eq - sets[k]) >= sizeof key)
      return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "option --set: '%s' is not KEY=VALUE", sets[k]));
    snprintf(key, sizeof key, "%.*s", (int)(eq - sets[k]), sets[k]);
    if (lr_sweep_set(&sw, key, eq + 1, &err))
      return finish(lr_cli_fail(prog, LR_EXIT_USAGE, "option --set: %s", err.msg));
  }
  if (replicates)
    sw.replicates = (int)replicates;
  sw.reanalyse = reanalyse;
  char runs[4200];
  snprintf(runs, sizeof runs, "%s/runs", dir);
  if (rank == 0 && lr_mkdir_p(runs, &err))
    return finish(lr_cli_fail(prog, LR_EXIT_IO, "%s", err.msg));
#ifdef LR_WITH_MPI
  if (use_mpi)
    MPI_Barrier(MPI_COMM_WORLD); /* the directories exist */
#endif

  int nruns = lr_sweep_nruns(&sw);
  lr_sweep_result *res = calloc((size_t)nruns, sizeof *res);
  int *todo = malloc((size_t)nruns * sizeof *todo);
  int code = !res || !todo ? lr_cli_fail(prog, LR_EXIT_DATA, "out of memory for %d runs", nruns)
                           : sweep(&sw, dir, (int)jobs, shard_k, shard_n, merge, quiet, rank, ranks, res, todo);
  free(res), free(todo);
  return finish(code);
}
