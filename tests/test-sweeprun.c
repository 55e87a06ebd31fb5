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

  hid_t f = st ? -1 : H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
  int gone = f >= 0 && H5Adelete_by_name(f, "/analysis", "ring_velocity_by_band", H5P_DEFAULT) >= 0;
  if (f >= 0)
    H5Fclose(f);
  err.msg[0] = 0;
  int state = gone ? lr_sweep_run_state(&sw, dir, 0, &res, &err) : 0;
  printf("# %s\n", err.msg);
  tap_ok(gone && state == -1 && strstr(err.msg, path) &&
             strstr(err.msg, "no ring_velocity_by_band in the file (an older analysis), 1 in the sweep"),
         "an analysis without ring_velocity_by_band: an error that names the file and the option");
  sw.reanalyse = 1;
  tap_ok(gone && lr_sweep_run_state(&sw, dir, 0, &res, &err) == LR_SWEEP_TODO, "... and --reanalyse takes it again");

  sw.reanalyse = 0;
  unlink(path);
  st = st || lr_sweep_run_one(&sw, dir, 0, "test", &res, &err);
  f = st ? -1 : H5Fopen(path, H5F_ACC_RDWR, H5P_DEFAULT);
  gone = f >= 0 && H5Adelete_by_name(f, "/analysis", "rearrangement_share", H5P_DEFAULT) >= 0;
  if (f >= 0)
    H5Fclose(f);
  err.msg[0] = 0;
  state = gone ? lr_sweep_run_state(&sw, dir, 0, &res, &err) : 0;
  printf("# %s\n", err.msg);
  tap_ok(gone && state == -1 && strstr(err.msg, path) &&
             strstr(err.msg, "no rearrangement_share in the file (an older analysis)"),
         "an analysis without the summary's rearrangement_share: an error that names the file and the column");
  sw.reanalyse = 1;
  tap_ok(gone && lr_sweep_run_state(&sw, dir, 0, &res, &err) == LR_SWEEP_TODO, "... and --reanalyse takes it again");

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
