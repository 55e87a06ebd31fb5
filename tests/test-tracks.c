/* Tracked cells by construction: four cells on a unit square (pixels) translated by one pixel a
   frame, linked along the sides and one diagonal; between frames 0 and 1 the diagonal A-D gives
   way to B-C (a T1). Expected: three frames at t = f dt; the diagonal's ends with three
   neighbours, the others with two; two link
   changes, the lost A-D (vector D - A) and the gained B-C (C - B), each at its midpoint; cell
   velocities 1 px per frame in um/h; a duplicated link counts once; bad tables are refused
   with the file, the line and the column. */
#include "kin/tracks.h"
#include "tap.h"
#include "textfile.h"

#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

static char cells[64], links[64];

int main(void)
{
  snprintf(cells, sizeof cells, "/tmp/test-tracks-cells-%d.csv", (int)getpid());
  snprintf(links, sizeof links, "/tmp/test-tracks-links-%d.csv", (int)getpid());
  /* A(0,0) B(1,0) C(0,1) D(1,1), moving +1 px in x per frame; ids 10, 11, 12, 13 */
  char text[2048] = "frame,cell,x,y\n";
  for (int f = 0; f < 3; f++) {
    char row[256];
    snprintf(row, sizeof row, "%d,10,%d,0\n%d,11,%d,0\n%d,12,%d,1\n%d,13,%d,1\n", f, f, f, 1 + f, f, f, f, 1 + f);
    strcat(text, row);
  }
  write_text(cells, text);
  write_text(links, "frame,cell_a,cell_b\n0,10,11\n0,10,12\n0,11,13\n0,12,13\n0,10,13\n0,13,10\n"
               "1,10,11\n1,10,12\n1,11,13\n1,12,13\n1,11,12\n"
               "2,10,11\n2,10,12\n2,11,13\n2,12,13\n2,11,12\n");
  double dt_min = 10, um = 0.5; /* 10 min a frame, 0.5 um a pixel */
  lr_tracks t;
  lr_error err;
  TAP_OK(lr_tracks_read(cells, links, dt_min, um, &t, &err) == LR_OK);
  TAP_OK(t.nf == 3);
  tap_close(t.time[2], 2 * dt_min / 60, 1e-15, "frame 2 at t = 2 dt");
  /* neighbours: A, D three and B, C two in frame 0 (the diagonal A-D, its duplicate 13-10
     counted once); the other way round after the T1 */
  static const int degree[2][4] = {{3, 2, 2, 3}, {2, 3, 3, 2}};
  int same = 1;
  for (int f = 0; f < 3; f++)
    for (int c = 0; c < 4; c++)
      same &= t.frame[f].nb_ptr[c + 1] - t.frame[f].nb_ptr[c] == degree[f > 0][c];
  tap_ok(same, "neighbour counts: A, D three and B, C two, then the other way round after the T1");
  TAP_OK(t.nlink == 2);
  int lost = t.link[0].appeared ? 1 : 0, gained = 1 - lost;
  tap_close(t.link[lost].lx, um, 1e-15, "the lost link A-D: D - A = (1, 1) px, x");
  tap_close(t.link[lost].ly, um, 1e-15, "the lost link A-D: y");
  tap_close(t.link[lost].x, 0.5 * um, 1e-15, "the lost link at its midpoint in frame 0, x");
  tap_close(fabs(t.link[gained].lx), um, 1e-15, "the gained link B-C: |x| = 1 px");
  tap_close(t.link[gained].lx * t.link[gained].ly, -um * um, 1e-15, "the gained link B-C: (-1, 1) px up to sign");
  tap_close(t.link[gained].x, 1.5 * um, 1e-15, "the gained link at its midpoint in frame 1, x");
  tap_close(t.link_time[0], dt_min / 60, 1e-15, "both changes dated at frame 1");
  double v = um / (dt_min / 60);
  tap_close(t.frame[1].v[0], v, 1e-12, "velocity: 1 px a frame = 3 um/h (central difference)");
  tap_close(t.frame[0].v[0], v, 1e-12, "velocity at the first frame (one-sided)");
  tap_close(t.frame[1].v[1], 0, 0, "no motion in y");
  lr_tracks_free(&t);

  write_text(links, "frame,cell_a,cell_b\n0,10,99\n");
  tap_ok(lr_tracks_read(cells, links, dt_min, um, &t, &err) != LR_OK && strstr(err.msg, ":2: column 'cell_b'") &&
             strstr(err.msg, "unknown cell 99"),
         "a link to an unknown cell: FILE:2: column 'cell_b'");
  write_text(links, "frame,cell_a,cell_b\n0,10,11\n");
  write_text(cells, "frame,cell,x,y\n1,10,0,0\n0,11,1,0\n");
  tap_ok(lr_tracks_read(cells, links, dt_min, um, &t, &err) != LR_OK && strstr(err.msg, ":3: column 'frame'"),
         "frames out of order: FILE:3: column 'frame'");
  write_text(cells, "frame,cell,x,y\n0,10,0,0\n0,10,1,0\n");
  tap_ok(lr_tracks_read(cells, links, dt_min, um, &t, &err) != LR_OK && strstr(err.msg, "cell 10 is listed twice"),
         "a cell listed twice in a frame");
  write_text(cells, "frame,cell,x,y\n0,10,zero,0\n");
  tap_ok(lr_tracks_read(cells, links, dt_min, um, &t, &err) != LR_OK && strstr(err.msg, ":2: column 'x'"),
         "a position that is not a number: FILE:2: column 'x'");
  remove(cells), remove(links);
  return tap_done();
}
