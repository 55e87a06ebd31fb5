/* A finished run of a sweep on disk: taken as finished when its analysis is the sweep's, an
   error that names the file when its analysis lacks an option the sweep's has (an older
   analysis, whose ring velocities counted each cell for the ring it started in) or a summary
   column (rearrangement_share), and taken again with --reanalyse. */
#include "sweep/sweeprun.h"
#include "tap.h"
#include "textfile.h"

#include <hdf5.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[] = "/tmp/test-sweeprun-XXXXXX";

/* Removes attribute attr of the analysis of run file path (NULL: the run failed), then expects
   an error naming the file and why, and --reanalyse to take the run again. */
static void lacking(lr_sweep *sw, const char *path, const char *attr, const char *why, const char *what)
{
  lr_sweep_result res;
  lr_error err = {""};
  hid_t f = path ? H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT) : -1;
  int gone = f >= 0 && H5Adelete_by_name(f, "/analysis", attr, H5P_DEFAULT) >= 0;
  if (f >= 0)
    H5Fclose(f);
  int state = gone ? lr_sweep_run_state(sw, dir, 0, &res, &err) : 0;
  printf("# %s\n", err.msg);
  tap_ok(gone && state == -1 && strstr(err.msg, path) && strstr(err.msg, why), what);
  sw->reanalyse = 1;
  tap_ok(gone && lr_sweep_run_state(sw, dir, 0, &res, &err) == LR_SWEEP_TODO, "... and --reanalyse takes it again");
  sw->reanalyse = 0;
}

int main(void)
{
  if (!mkdtemp(dir)) {
    tap_ok(0, "a temporary directory");
    return tap_done();
  }
  text_file(dir, "base.ini", "[time]\nt_end_h = 3\n");
  const char *ini = text_file(dir, "sweep.ini", "[sweep]\nbase = base.ini\nreplicates = 1\nseed = 1\n"
                                            "[kinematics]\nfrom_h = 1\n");
  char runs[600], path[4200];
  snprintf(runs, sizeof runs, "%s/runs", dir);
  lr_sweep sw;
  lr_sweep_result res;
  lr_error err = {""};
  int st = lr_sweep_read(ini, &sw, &err) || mkdir(runs, 0700) || lr_sweep_run_one(&sw, dir, 0, "test", &res, &err);
  if (st)
    printf("# %s\n", err.msg);
  tap_ok(st == 0 && res.ok, "a sweep's run simulated and analysed");
  lr_sweep_run_path(&sw, dir, 0, ".h5", path, sizeof path);
  tap_ok(!st && lr_sweep_run_state(&sw, dir, 0, &res, &err) == LR_SWEEP_DONE, "... is taken as finished");

  lacking(&sw, st ? NULL : path, "ring_velocity_by_band",
          "no ring_velocity_by_band in the file (an older analysis), 1 in the sweep",
          "an analysis without ring_velocity_by_band: an error that names the file and the option");
  unlink(path);
  st = st || lr_sweep_run_one(&sw, dir, 0, "test", &res, &err);
  lacking(&sw, st ? NULL : path, "rearrangement_share", "no rearrangement_share in the file (an older analysis)",
          "an analysis without the summary's rearrangement_share: an error that names the file and the column");

  unlink(path);
  rmdir(runs);
  const char *names[] = {"base.ini", "sweep.ini"};
  for (int k = 0; k < 2; k++) {
    snprintf(path, sizeof path, "%s/%s", dir, names[k]);
    unlink(path);
  }
  rmdir(dir);
  return tap_done();
}
