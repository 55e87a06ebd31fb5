#!/bin/sh
# Benchmark of rheo-sweep: parallel efficiency of --jobs 2 (and of mpirun -n 2, where built)
# against --jobs 1, the sweep's cost per run beyond rheo-sim alone and beyond rheo-sim plus
# rheo-kin, and the wall time of data/sweeps/wt.ini (33 x 48 h). Prints numbers only.
set -eu
: "${top_srcdir:=.}" "${top_builddir:=.}"
bin=$(cd "$top_builddir/src" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
now() { date +%s.%N; }
elapsed() { awk -v a="$1" -v b="$2" 'BEGIN { printf "%.2f", b - a }'; }
cat > "$tmp/bench.ini" <<EOT
[sweep]
base = $(cd "$top_srcdir" && pwd)/data/params/default.ini
replicates = 8
[set]
t_end_h = 12
EOT
runs=8
t0=$(now); "$bin/rheo-sweep" "$tmp/bench.ini" -o "$tmp/j1" --jobs 1 --quiet; t1=$(now)
"$bin/rheo-sweep" "$tmp/bench.ini" -o "$tmp/j2" --jobs 2 --quiet; t2=$(now)
j1=$(elapsed "$t0" "$t1") j2=$(elapsed "$t1" "$t2")
echo "sweep of $runs x 12 h WT double rings: --jobs 1 $j1 s, --jobs 2 $j2 s," \
  "parallel efficiency $(awk -v a="$j1" -v b="$j2" 'BEGIN { printf "%.0f", 100 * a / (2 * b) }')%"
if [ -n "${MPIRUN:-}" ] && [ -x "$MPIRUN" ]; then
  t0=$(now); "$MPIRUN" --allow-run-as-root -n 2 "$bin/rheo-sweep" "$tmp/bench.ini" -o "$tmp/m" --quiet; t1=$(now)
  m=$(elapsed "$t0" "$t1")
  echo "mpirun -n 2: $m s, parallel efficiency $(awk -v a="$j1" -v b="$m" 'BEGIN { printf "%.0f", 100 * a / (2 * b) }')% (mpirun's start included)"
fi
# the same runs as separate programs, one after the other
cd "$tmp"
grep '^rheo-sim' j1/commands.sh | sed 's/ && rheo-kin.*//' > sim.sh
grep '^rheo-sim' j1/commands.sh > simkin.sh
t0=$(now); PATH="$bin:$PATH" sh sim.sh; t1=$(now); PATH="$bin:$PATH" sh simkin.sh; t2=$(now)
s=$(elapsed "$t0" "$t1") sk=$(elapsed "$t1" "$t2")
echo "the same runs by rheo-sim alone: $s s; by rheo-sim and rheo-kin: $sk s"
echo "sweep's cost per run beyond rheo-sim alone (its kinematics included):" \
  "$(awk -v a="$j1" -v b="$s" 'BEGIN { printf "%+.1f", 100 * (a - b) / b }')%;" \
  "beyond rheo-sim and rheo-kin: $(awk -v a="$j1" -v b="$sk" 'BEGIN { printf "%+.1f", 100 * (a - b) / b }')%"
cd - >/dev/null
t0=$(now); "$bin/rheo-sweep" "$top_srcdir/data/sweeps/wt.ini" -o "$tmp/wt" --jobs 2 --quiet || true; t1=$(now)
echo "data/sweeps/wt.ini (33 x 48 h) on 2 jobs: $(elapsed "$t0" "$t1") s wall"
