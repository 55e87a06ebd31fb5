#!/bin/sh
# Benchmark of rheo-sweep: parallel efficiency of --jobs 2 (and of mpirun -n 2, where built)
# against --jobs 1; the cost of a run in the sweep beyond rheo-sim plus rheo-kin on their own,
# in instructions (callgrind: this machine's speed changes by 30-40% within minutes, so wall
# times of short runs compare poorly) and in the best of 15 interleaved wall times; the wall time of
# data/sweeps/wt.ini (33 x 48 h). Prints numbers only.
set -eu
: "${top_srcdir:=.}" "${top_builddir:=.}"
bin=$(cd "$top_builddir/src" && pwd)
src=$(cd "$top_srcdir" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
# best NAME COMMAND...: the least wall time of 3 runs of COMMAND, into the variable NAME
best() {
  name=$1; shift
  b=""
  for i in 1 2 3; do
    rm -rf "$tmp/out"
    t0=$(now); "$@"; t1=$(now)
    b=$(awk -v a="$t0" -v c="$t1" -v b="$b" 'BEGIN { d = c - a; print (b == "" || d < b) ? d : b }')
  done
  eval "$name=$b"
}
pct() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.0f", 100 * a / (2 * b) }'; }
printf '[sweep]\nbase = %s/data/params/default.ini\nreplicates = 8\n[set]\nt_end_h = 12\n' "$src" > "$tmp/eight.ini"
best j1 "$bin/rheo-sweep" "$tmp/eight.ini" -o "$tmp/out" --jobs 1 --quiet
best j2 "$bin/rheo-sweep" "$tmp/eight.ini" -o "$tmp/out" --jobs 2 --quiet
printf 'sweep of 8 x 12 h WT double rings (best of 3): --jobs 1 %.2f s, --jobs 2 %.2f s, parallel efficiency %s%%\n' \
  "$j1" "$j2" "$(pct "$j1" "$j2")"
if [ -n "${MPIRUN:-}" ] && [ -x "$MPIRUN" ]; then
  best m "$MPIRUN" --allow-run-as-root -n 2 "$bin/rheo-sweep" "$tmp/eight.ini" -o "$tmp/out" --quiet
  printf 'mpirun -n 2: %.2f s, parallel efficiency %s%% (with mpirun'\''s start)\n' "$m" "$(pct "$j1" "$m")"
fi

# one 12 h run: in a sweep, and as rheo-sim then rheo-kin --write-h5
printf '[sweep]\nbase = %s/data/params/default.ini\n[set]\nt_end_h = 12\n' "$src" > "$tmp/one.ini"
alone() { "$bin/rheo-sim" "$src/data/params/default.ini" --set t_end_h=12 --seed 1 --quiet -o "$tmp/a.h5" &&
          "$bin/rheo-kin" "$tmp/a.h5" --write-h5 >/dev/null; }
s1="" a1=""
for i in 1 2 3 4 5; do # interleaved: the machine's speed drifts
  best t "$bin/rheo-sweep" "$tmp/one.ini" -o "$tmp/out" --jobs 1 --quiet
  s1=$(awk -v a="$t" -v b="$s1" 'BEGIN { print (b == "" || a < b) ? a : b }')
  best t alone
  a1=$(awk -v a="$t" -v b="$a1" 'BEGIN { print (b == "" || a < b) ? a : b }')
done
printf 'one 12 h run (best of 15, interleaved): in a sweep %.3f s, rheo-sim + rheo-kin %.3f s\n' "$s1" "$a1"
if command -v valgrind >/dev/null; then
  ir() { valgrind --tool=callgrind --trace-children=yes --callgrind-out-file="$tmp/cg.%p" "$@" >/dev/null 2>"$tmp/cg.err";
         awk '/Collected/ { s += $NF } END { printf "%.0f\n", s }' "$tmp/cg.err"; rm -f "$tmp"/cg.*; }
  rm -rf "$tmp/out"
  is=$(ir "$bin/rheo-sweep" "$tmp/one.ini" -o "$tmp/out" --jobs 1 --quiet)
  ia=$(( $(ir "$bin/rheo-sim" "$src/data/params/default.ini" --set t_end_h=12 --seed 1 --quiet -o "$tmp/a.h5") +
         $(ir "$bin/rheo-kin" "$tmp/a.h5" --write-h5) ))
  awk -v s="$is" -v a="$ia" 'BEGIN { printf "instructions of that run: in a sweep %.4g, rheo-sim + rheo-kin %.4g: the sweep %+.2f%%\n", s, a, 100 * (s - a) / a }'
fi

t0=$(now); "$bin/rheo-sweep" "$src/data/sweeps/wt.ini" -o "$tmp/wt" --jobs 2 --quiet || true; t1=$(now)
awk -v a="$t0" -v b="$t1" 'BEGIN { printf "data/sweeps/wt.ini (33 x 48 h) on 2 jobs: %.1f s wall\n", b - a }'
