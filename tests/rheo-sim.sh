#!/bin/sh
# rheo-sim end to end: parameter errors name file, line and key; the HDF5 output is readable,
# complete and bit-identical for the same seed; a killed run leaves a readable file marked
# incomplete.
. "${top_srcdir:-.}/tests/lib.sh"

short="--set t_end_h=0.5 --set t_out_h=0.1 --set t_relax_h=0.1 --quiet"
"$bin/rheo-sim" $short --seed 3 -o "$tmp/a.h5"
"$bin/rheo-sim" $short --seed 3 -o "$tmp/b.h5"
"$bin/rheo-sim" $short --seed 4 -o "$tmp/c.h5"
check "h5dump reads the run file" h5dump -H "$tmp/a.h5"
check "the run is marked complete" sh -c "h5dump -a /complete '$tmp/a.h5' | grep -q '(0): 1'"
check "same seed, same datasets (h5diff)" h5diff "$tmp/a.h5" "$tmp/b.h5"
check "another seed, other data" sh -c "! h5diff -q '$tmp/a.h5' '$tmp/c.h5'"
check "6 frames: t = 0 and every 0.1 h" sh -c "h5dump -H -d /frames/time '$tmp/a.h5' | grep -q 'DATASPACE  SIMPLE { ( 6 )'"
check "parameters are attributes" sh -c "h5dump -a /parameters/v_a_um_per_h '$tmp/a.h5' | grep -q 39.2"
check "the seed is an attribute" sh -c "h5dump -a /seed '$tmp/a.h5' | grep -q '(0): 3'"
check "/numerics counts the 0.5 h / 0.005 h = 100 steps" sh -c "h5dump -a /numerics/steps '$tmp/a.h5' | grep -q '(0): 100\$'"
# long T1 edges and a fast tissue: some T1s are refused
"$bin/rheo-sim" $short --set t1_length_um=2.5 --set v_a_um_per_h=80 --seed 1 -o "$tmp/w.h5"
check "/numerics: refused_t1 (> 0 here) is the sum of its six reasons" sh -c "for a in refused_t1 refused_wound refused_splits_tissue refused_triangle refused_full refused_adjacent refused_invalid; do h5dump -a /numerics/\$a '$tmp/w.h5' | sed -n 's/.*(0): //p'; done | awk 'NR == 1 { t = \$1; next } { s += \$1 } END { exit !(NR == 7 && t > 0 && s == t) }'"
# the default time step is below the implicit step's limit 2 / lambda of the wet model (the
# hexagon's closed form tests the estimate, test-model); an explicit dry run at dt = 0.002 h
# is not
check "/numerics: dt times the stiffest rate, below 2 at the defaults" sh -c "h5dump -a /numerics/dt_times_stiffest_rate '$tmp/a.h5' | grep -Eq '\(0\): (0|1)\.'"
"$bin/rheo-sim" $short --set eta=0 --set dt_h=0.002 --set semi_implicit=0 --seed 3 -o "$tmp/s.h5"
"$bin/rheo-sim" --set t_end_h=0.5 --set t_relax_h=0.1 --set eta=0 --set dt_h=0.002 --set semi_implicit=0 --seed 3 -o "$tmp/s2.h5" 2> "$tmp/s2.err"
check "... and above 2 for a dry run at dt = 0.002 h" sh -c "h5dump -a /numerics/dt_times_stiffest_rate '$tmp/s.h5' | grep -Eq '\(0\): ([2-9]|[1-9][0-9]+)\.'"
check "... where rheo-sim warns and names a stable dt_h" grep -q "warning: dt_h = 0.002 is past the step's stability limit.*use dt_h <= 0.000" "$tmp/s2.err"
rc=0
"$bin/rheo-sim" --set t_end_h=0.2 --set t_relax_h=0.1 -o "$tmp/s3.h5" 2> "$tmp/s3.err" || rc=$?
check "... and not at the defaults (a run that succeeds)" sh -c "[ $rc -eq 0 ] && ! grep -q warning '$tmp/s3.err'"
# an edge shorter than the outline's range has its ends pushed apart (test-outline's hexagon),
# so a T1 length below the range is valid but warned about, even with --quiet
tiny="--set t_end_h=0.01 --set t_out_h=0.01 --set t_relax_h=0 --quiet"
"$bin/rheo-sim" $tiny --set t1_length_um=0.1 -o "$tmp/t1.h5" 2> "$tmp/t1.err"
check "t1_length_um below contact_range_um: one warning naming both" sh -c "[ \$(wc -l < '$tmp/t1.err') -eq 1 ] && grep -q 'warning: t1_length_um = 0.1 is below contact_range_um = 0.5' '$tmp/t1.err'"
"$bin/rheo-sim" $tiny --set t1_length_um=0.1 --set k_outline_per_h=0 -o "$tmp/t1.h5" 2> "$tmp/t1.err"
check "... none without the outline's self-avoidance" test ! -s "$tmp/t1.err"
"$bin/rheo-sim" $tiny --set t1_length_um=0.5 --set contact_range_um=0.5 -o "$tmp/t1.h5" 2> "$tmp/t1.err"
check "... none at a T1 length equal to the range" test ! -s "$tmp/t1.err"
check "the default ini parses" "$bin/rheo-sim" "$top_srcdir/data/params/default.ini" $short -o "$tmp/d.h5"
check "and matches the built-in defaults" h5diff "$tmp/d.h5" "$tmp/a.h5" /parameters /parameters
printf 'eta = 0.5\n' | "$bin/rheo-sim" /dev/stdin $short -o "$tmp/pipe.h5"
check "a parameter file from a pipe (/dev/stdin) is read (eta 0.5)" sh -c "h5dump -a /parameters/eta '$tmp/pipe.h5' | grep -q '(0): 0.5\$'"

"$bin/rheo-sim" --set t_end_h=5 --set t_relax_h=0.1 --quiet --kill-at-frame 3 -o "$tmp/k.h5" 2>/dev/null && not_ok "killed run exits non-zero" || ok "killed run exits non-zero"
check "a killed run leaves a readable file" h5dump -H "$tmp/k.h5"
check "marked incomplete" sh -c "h5dump -a /complete '$tmp/k.h5' | grep -q '(0): 0'"
# SIGTERM (a batch system's time limit) stops the run cleanly: every frame so far is written,
# with /numerics, the file marked incomplete, exit 128 + 15
"$bin/rheo-sim" --set t_end_h=5000 --set t_relax_h=0.1 --quiet -o "$tmp/term.h5" 2> "$tmp/term.err" &
pid=$!
sleep 1
kill -TERM "$pid"
rc=0
wait "$pid" || rc=$?
check "SIGTERM: exit 143" test "$rc" -eq 143
check "... a one-line message" sh -c "test \$(wc -l < '$tmp/term.err') -eq 1 && grep -q 'stopped by SIGTERM' '$tmp/term.err'"
check "... the file marked incomplete" sh -c "h5dump -a /complete '$tmp/term.h5' | grep -q '(0): 0'"
check "... holding /numerics and the frames so far" sh -c "h5dump -a /numerics/steps '$tmp/term.h5' | grep -q '(0): [1-9]' && h5dump -H -d /frames/time '$tmp/term.h5' | grep -q 'SIMPLE { ( [1-9][0-9]'"
# a full disk (here a file size limit: writes past it fail with EFBIG) is a one-line error
# naming the file and the reason, not a crash (HDF5's exit handler used to segfault after the
# failed close)
fails "a full disk is a one-line error" "full.h5: cannot .*: File too large" \
  sh -c "trap '' XFSZ; ulimit -f 300; exec '$bin/rheo-sim' --set t_end_h=12 --quiet -o '$tmp/full.h5'"

printf '[pattern]\nr_in_um = 90\nbogus_key = 3\n' > "$tmp/bad1.ini"
fails "unknown key names file:line:key" "bad1.ini:3: key 'bogus_key'" "$bin/rheo-sim" "$tmp/bad1.ini" -o "$tmp/x.h5"
printf 'dt_h = fast\n' > "$tmp/bad2.ini"
fails "malformed value" "bad2.ini:1: key 'dt_h'" "$bin/rheo-sim" "$tmp/bad2.ini" -o "$tmp/x.h5"
printf 'dt_h = -1\n' > "$tmp/bad3.ini"
fails "dt <= 0" "bad3.ini:1: key 'dt_h'" "$bin/rheo-sim" "$tmp/bad3.ini" -o "$tmp/x.h5"
printf 'k_perimeter_per_h = -2\n' > "$tmp/bad4.ini"
fails "negative stiffness" "key 'k_perimeter_per_h'" "$bin/rheo-sim" "$tmp/bad4.ini" -o "$tmp/x.h5"
fails "R_in >= R_out" "r_in_um = 120 must be smaller" "$bin/rheo-sim" --set r_in_um=120 -o "$tmp/x.h5"
fails "rings apart" "center_distance_um = 201 leaves the rings apart" "$bin/rheo-sim" --set center_distance_um=201 -o "$tmp/x.h5"
fails "two tissues on overlapping bands" "double_tissues = 2 needs bands that touch without overlapping" \
  "$bin/rheo-sim" --set double_tissues=2 --set center_distance_um=196 -o "$tmp/x.h5"
fails "a misspelt key suggests the nearest" "--set key 'r_inner_um': unknown key (did you mean 'r_in_um'?)" \
  "$bin/rheo-sim" --set r_inner_um=80 -o "$tmp/x.h5"
fails "unknown --set key" "--set key 'nope': unknown key" "$bin/rheo-sim" --set nope=1 -o "$tmp/x.h5"
fails "bad geometry" "not one of single" "$bin/rheo-sim" --set geometry=triangle -o "$tmp/x.h5"
fails "no output" "-o RUN.h5" "$bin/rheo-sim" --quiet
check "no output file after a parameter error" test ! -e "$tmp/x.h5"
fails "output in a missing directory: the reason" "nodir/x.h5: cannot create the HDF5 file: No such file or directory" \
  "$bin/rheo-sim" --quiet --set t_relax_h=0.1 -o "$tmp/nodir/x.h5"
check "--help" "$bin/rheo-sim" --help
done_testing
