/* Parameter files: a file's values over the defaults, sections that only group, overrides; errors
   that name the file, the line and the key (an unknown key with its nearest name, a value out of
   range, a malformed line); and lr_paramfile_write's file read back to the same values, key for
   key (the round trip the pipeline's mutant.ini relies on). */
#include "runio/paramfile.h"
#include "tap.h"
#include "textfile.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static const char *write_named(const char *name, const char *text)
{
  static char path[4][96];
  static int turn;
  char *out = path[turn++ % 4];
  snprintf(out, sizeof path[0], "/tmp/test-paramfile-%d%s.ini", (int)getpid(), name);
  write_text(out, text);
  return out;
}

static const char *write_file(const char *text) { return write_named("", text); }

int main(void)
{
  lr_params p, q;
  lr_error err;
  lr_params_default(&p);
  const char *path = write_file("# a comment\n[cells]\ncell_area_um2 = 64\n[anything]\neta = 0.7\n");
  TAP_OK(lr_paramfile_read(path, &p, &err) == LR_OK);
  tap_close(p.cell_area_um2, 64, 0, "a value in [cells] is read");
  tap_close(p.eta, 0.7, 0, "sections only group: eta in [anything] is read");
  tap_close(p.v_a_um_per_h, 39.2, 0, "a key not in the file keeps its default (39.2)");
  TAP_OK(lr_paramfile_set("mu_a_per_h=0.33", &p, &err) == LR_OK);
  tap_close(p.mu_a_per_h, 0.33, 0, "an override sets its key");

  path = write_file("[cells]\ncell_area_um2 = 64\ncel_area_um2 = 60\n");
  lr_params_default(&q);
  tap_ok(lr_paramfile_read(path, &q, &err) != LR_OK && strstr(err.msg, ":3: key 'cel_area_um2'") &&
             strstr(err.msg, "cell_area_um2"),
         "an unknown key: FILE:3: key 'cel_area_um2', with the nearest key named");
  path = write_file("eta = -1\n");
  tap_ok(lr_paramfile_read(path, &q, &err) != LR_OK && strstr(err.msg, ":1: key 'eta'"),
         "a value out of range: FILE:1: key 'eta'");
  path = write_file("eta 0.2\n");
  tap_ok(lr_paramfile_read(path, &q, &err) != LR_OK && strstr(err.msg, ":1"), "a line without '=': FILE:1");
  /* inih reads lines into INI_MAX_LINE = 200 bytes (ini.h), newline and NUL included: 198
     characters are read whole; a longer line would be split, so it is refused by its number */
  char longer[512];
  snprintf(longer, sizeof longer, "eta = 0.5\n# %0197d\neta = 0.3\n", 0); /* 199 characters */
  path = write_file(longer);
  lr_params_default(&q);
  double default_eta = q.eta;
  tap_ok(lr_paramfile_read(path, &q, &err) != LR_OK && strstr(err.msg, ":2: line longer than 198 characters") &&
             q.eta == default_eta,
         "a line of 199 characters: FILE:2: line longer than 198 characters, no key read");
  snprintf(longer, sizeof longer, "eta = 0.5\n# %0196d\neta = 0.3\n", 0); /* 198 characters */
  path = write_file(longer);
  tap_ok(lr_paramfile_read(path, &q, &err) == LR_OK && q.eta == 0.3, "a line of 198 characters is read whole");
  tap_ok(lr_paramfile_read("/nonexistent/p.ini", &q, &err) != LR_OK && strstr(err.msg, "/nonexistent/p.ini"),
         "a missing file is named");
  tap_ok(lr_paramfile_set("eta", &q, &err) != LR_OK, "an override without '=' is refused");

  /* base: the named file's keys first, this file's over them, chains relative to each file */
  char text[256], dir[64];
  snprintf(dir, sizeof dir, "/tmp/test-paramfile-%d", (int)getpid());
  write_named("-a", "eta = 2\nk_perimeter_per_h = 7\nv_a_um_per_h = 30\n");
  snprintf(text, sizeof text, "base = %s-a.ini\n[dissipation]\neta = 3\n", dir + 5);
  write_named("-b", text); /* a path relative to /tmp, where the files are */
  snprintf(text, sizeof text, "base = %s-b.ini   # the middle file\nk_perimeter_per_h = 8\n", dir + 5);
  path = write_named("-c", text);
  lr_params_default(&q);
  TAP_OK(lr_paramfile_read(path, &q, &err) == LR_OK);
  tap_close(q.v_a_um_per_h, 30, 0, "base: a key of the base's base is read (v_a 30)");
  tap_close(q.eta, 3, 0, "base: the middle file overrides its base (eta 3)");
  tap_close(q.k_perimeter, 8, 0, "base: the file overrides both bases (K_P 8)");
  tap_close(q.mu_a_per_h, 0.5, 0, "base: a key in no file keeps its default (mu_a 0.5)");
  path = write_named("-d", "eta = 1\nbase = nothing.ini\n");
  tap_ok(lr_paramfile_read(path, &q, &err) != LR_OK && strstr(err.msg, ":2: key 'base'"),
         "base after another key: FILE:2: key 'base'");
  snprintf(text, sizeof text, "base = %s-e.ini\n", dir + 5);
  path = write_named("-e", text);
  tap_ok(lr_paramfile_read(path, &q, &err) != LR_OK && strstr(err.msg, "nested bases"),
         "a file that is its own base is refused (a cycle)");
  write_named("-a", "eta = two\n");
  snprintf(text, sizeof text, "base = %s-a.ini\n", dir + 5);
  path = write_named("-f", text);
  tap_ok(lr_paramfile_read(path, &q, &err) != LR_OK && strstr(err.msg, "-f.ini:1: base: ") &&
             strstr(err.msg, "-a.ini:1: key 'eta'"),
         "an error in the base names both files, their lines and the key");
  for (const char *n = "abcdef"; *n; n++) {
    snprintf(text, sizeof text, "%s-%c.ini", dir, *n);
    remove(text);
  }

  /* the round trip: every key of a changed set, written and read back over the defaults */
  p.geometry = LR_GEOM_CONCENTRIC, p.n_rings = 3, p.dt_h = 0.000123456789012345, p.shape_index = 3.7;
  char buf[1 << 14];
  FILE *fp = fmemopen(buf, sizeof buf, "w");
  lr_paramfile_write(fp, &p);
  fclose(fp);
  path = write_file(buf);
  size_t longest = 0;
  for (const char *line = buf; *line;) {
    size_t n = strcspn(line, "\n");
    longest = n > longest ? n : longest;
    line += n + (line[n] == '\n');
  }
  tap_ok(longest < 200, "lr_paramfile_write: no line reaches inih's 200 characters (INI_MAX_LINE)");
  lr_params_default(&q);
  TAP_OK(lr_paramfile_read(path, &q, &err) == LR_OK);
  int same = 1;
  for (int k = 0; k < lr_param_nkeys; k++) {
    char a[64], b[64];
    lr_paramfile_format(&p, &lr_param_keys[k], a, sizeof a);
    lr_paramfile_format(&q, &lr_param_keys[k], b, sizeof b);
    if (strcmp(a, b)) {
      printf("# %s: wrote %s, read %s\n", lr_param_keys[k].name, a, b);
      same = 0;
    }
  }
  tap_ok(same, "lr_paramfile_write: every key reads back to the value written");
  tap_ok(q.geometry == LR_GEOM_CONCENTRIC && q.n_rings == 3, "... the geometry and an integer key too");
  remove(path);
  return tap_done();
}
