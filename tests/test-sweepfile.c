/* Sweep files: grid and zip expansion, ranges, seeds and ids, the base file's path, and bad
   files (each error names the file, the line and the key). */
#include "sweep/sweepfile.h"
#include "tap.h"
#include "textfile.h"

#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

static char dir[] = "/tmp/test-sweepfile-XXXXXX";

/* Writes text to dir/name and returns the path (static). */
static const char *file(const char *name, const char *text) { return text_file(dir, name, text); }

static void bad(const char *name, const char *text, const char *want)
{
  lr_sweep sw;
  lr_error err = {""};
  int st = lr_sweep_read(file("bad.ini", text), &sw, &err);
  if (!tap_ok(st != LR_OK && strstr(err.msg, want) != NULL, name))
    printf("#   got '%s', want '%s'\n", err.msg, want);
}

static int values_are(const lr_sweep_axis *a, const char *const *want, int n)
{
  if (a->nvalues != n)
    return 0;
  for (int k = 0; k < n; k++)
    if (strcmp(a->values[k], want[k]))
      return 0;
  return 1;
}

int main(void)
{
  if (!mkdtemp(dir))
    return 1;
  lr_sweep sw;
  lr_error err = {""};
  lr_params p;
  int idx[LR_SWEEP_MAXKEYS];

  /* a full grid: 3 x 2 points, the last axis fastest */
  int st = lr_sweep_read(file("grid.ini", "[sweep]\nreplicates = 4\nseed = 10\n[vary]\n"
                                          "shape_index = 3.7, 3.8, 3.9\neta = 0.1, 0.3  # wet\n"
                                          "[set]\nt_end_h = 2\n"), &sw, &err);
  tap_ok(st == LR_OK, "a grid sweep reads");
  tap_ok(sw.npoints == 6 && lr_sweep_nruns(&sw) == 24, "grid: 3 x 2 points, 24 runs");
  lr_sweep_point_index(&sw, 3, idx);
  tap_ok(idx[0] == 1 && idx[1] == 1, "grid: point 3 is (3.8, 0.3)");
  tap_ok(lr_sweep_point_params(&sw, 3, &p, &err) == LR_OK && p.shape_index == 3.8 && p.eta == 0.3 &&
             p.t_end_h == 2, "grid: point 3's parameters, with [set] applied");
  tap_ok(lr_sweep_seed(&sw, 0) == 10 && lr_sweep_seed(&sw, 23) == 33, "seed: base seed + run index");
  char id[32];
  lr_sweep_run_id(&sw, 13, id, sizeof id);
  tap_ok(!strcmp(id, "p003-r001"), "run 13 of 4 replicates is p003-r001");
  tap_ok(!strcmp(sw.axis[1].values[1], "0.3"), "an inline comment is not part of the value");

  /* zipped lists: the k-th values together */
  st = lr_sweep_read(file("zip.ini", "[sweep]\ncombine = zip\n[vary]\nv_a_um_per_h = 20, 30, 40\n"
                                     "mu_a_per_h = 0.5, 1, 2\n"), &sw, &err);
  tap_ok(st == LR_OK && sw.npoints == 3 && sw.replicates == 1 && lr_sweep_seed(&sw, 0) == 1,
         "zip: 3 points, 1 replicate and seed 1 by default");
  tap_ok(lr_sweep_point_params(&sw, 2, &p, &err) == LR_OK && p.v_a_um_per_h == 40 && p.mu_a_per_h == 2,
         "zip: point 2 is (40, 2)");

  /* ranges: stop included, no drift in the text */
  st = lr_sweep_read(file("range.ini", "[vary]\neta = 0:1:0.25\nshape_index = 3.6:3.9:0.1\n"), &sw, &err);
  tap_ok(st == LR_OK, "ranges read");
  static const char *const etas[] = {"0", "0.25", "0.5", "0.75", "1"};
  static const char *const p0s[] = {"3.6", "3.7", "3.8", "3.9"};
  tap_ok(values_are(&sw.axis[0], etas, 5), "0:1:0.25 is 0, 0.25, 0.5, 0.75, 1");
  tap_ok(values_are(&sw.axis[1], p0s, 4), "3.6:3.9:0.1 is 3.6, 3.7, 3.8, 3.9 (0.1 steps do not drift)");
  tap_ok(sw.npoints == 20, "grid of the ranges: 20 points");

  /* the base file is relative to the sweep file */
  char sub[600];
  snprintf(sub, sizeof sub, "%s/params", dir);
  mkdir(sub, 0777);
  file("params/base.ini", "eta = 0.7\n");
  st = lr_sweep_read(file("based.ini", "[sweep]\nbase = params/base.ini\n"), &sw, &err);
  tap_ok(st == LR_OK && lr_sweep_point_params(&sw, 0, &p, &err) == LR_OK && p.eta == 0.7,
         "base = params/base.ini is read beside the sweep file");
  tap_ok(sw.naxes == 0 && sw.npoints == 1, "no [vary]: one point");
  /* kinematics options */
  st = lr_sweep_read(file("kin.ini", "[kinematics]\nfrom_h = 24\nsigma_cells = 1.5\nintercept = 1\n"), &sw, &err);
  tap_ok(st == LR_OK && sw.kin.from_h == 24 && isnan(sw.kin.to_h) && sw.kin.sigma_cells == 1.5 &&
             sw.kin.cutoff_sigmas == 3 && sw.kin.intercept == 1 && sw.kin.frame_links == 0,
         "[kinematics]: given keys and defaults");
  st = lr_sweep_read(file("kin2.ini", "[kinematics]\nframe_links = 2\n"), &sw, &err);
  tap_ok(st == LR_OK && sw.kin.frame_links == 2, "[kinematics]: frame_links = 2");

  bad("unknown key in [sweep]", "[sweep]\nreplicate = 3\n", "bad.ini:2: key 'replicate': unknown key");
  bad("unknown parameter", "[vary]\n\neta = 0.1\nr_inner_um = 1, 2\n", "bad.ini:4: key 'r_inner_um': unknown parameter key (did you mean 'r_in_um'?)");
  bad("empty list", "[vary]\neta =\n", "bad.ini:2: key 'eta': an empty list");
  bad("empty value in a list", "[vary]\neta = 0.1,,0.2\n", "bad.ini:2: key 'eta': an empty value");
  bad("zip of unequal lengths names the second list's line", "[sweep]\ncombine = zip\n[vary]\neta = 0.1, 0.2\n\nshape_index = 3.7\n",
      "bad.ini:6: key 'shape_index': 1 values, but 'eta' has 2");
  bad("value out of range", "[vary]\neta = 0.1, -1\n", "bad.ini:2: key 'eta': -1 is outside the allowed range");
  bad("range with the wrong sign", "[vary]\neta = 1:0:0.5\n", "bad.ini:2: key 'eta': range '1:0:0.5' has no values");
  bad("malformed range", "[vary]\neta = 0:1\n", "is not a range start:stop:step");
  bad("replicates 0", "[sweep]\nreplicates = 0\n", "bad.ini:2: key 'replicates'");
  bad("a key in [vary] and [set]", "[vary]\neta = 0.1\n[set]\neta = 0.2\n", "bad.ini:4: key 'eta': given twice");
  bad("unknown section", "[sweeps]\nseed = 1\n", "bad.ini:2: section [sweeps]: unknown section");
  bad("bad combine", "[sweep]\ncombine = all\n", "key 'combine': 'all' is not grid or zip");
  bad("missing base file", "[sweep]\nbase = nope.ini\n", "bad.ini:2: base:");
  file("params/worse.ini", "eta = x\n");
  bad("bad base file names its line", "[sweep]\nbase = params/worse.ini\n", "worse.ini:1: key 'eta'");
  bad("bad kinematics key", "[kinematics]\nsigma = 1\n", "bad.ini:2: key 'sigma': unknown key in [kinematics]");
  bad("frame_links not a whole number", "[kinematics]\nframe_links = 1.5\n",
      "bad.ini:2: key 'frame_links': '1.5' is out of range");

  char cmd[700];
  snprintf(cmd, sizeof cmd, "rm -rf '%s'", dir);
  if (system(cmd)) {
  }
  return tap_done();
}
