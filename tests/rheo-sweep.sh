#!/bin/sh
# rheo-sweep end to end on data/sweeps/smoke.ini (2 points x 3 replicates): the tables do not
# depend on --jobs, on a kill -9 and a resume, on a truncated run file, on shards or MPI; a run
# alone with its command from commands.sh gives the same file; impossible points are recorded;
# the per-point statistics agree with rheo-stats on summary.tsv.
. "${top_srcdir:-.}/tests/lib.sh"

smoke="$top_srcdir/data/sweeps/smoke.ini"
sweep() { "$bin/rheo-sweep" "$@" --quiet; }
same_tables() { # same_tables NAME DIR: DIR's tables are those of the --jobs 1 sweep, byte for byte
  if cmp -s "$tmp/j1/summary.tsv" "$2/summary.tsv" && cmp -s "$tmp/j1/points.tsv" "$2/points.tsv"; then ok "$1"
  else not_ok "$1"; diff "$tmp/j1/summary.tsv" "$2/summary.tsv" | sed 's/^/#   /' | head -5; fi
}

sweep "$smoke" -o "$tmp/j1" --jobs 1
sweep "$smoke" -o "$tmp/j2" --jobs 2
check "six runs, six rows and a header" test "$(wc -l < "$tmp/j1/summary.tsv")" -eq 7
check "every run ok" test "$(awk -F'\t' 'NR > 1 && $6 != "ok"' "$tmp/j1/summary.tsv" | wc -l)" -eq 0
sweep "$smoke" -o "$tmp/deep/er/dir" --jobs 2
same_tables "-o DIR creates its missing parents (the same tables)" "$tmp/deep/er/dir"
check "two points" test "$(wc -l < "$tmp/j1/points.tsv")" -eq 3
check "seeds 1..6 in run order (base seed 1 plus the run index)" \
  test "$(cut -f4 "$tmp/j1/summary.tsv" | tail -n +2 | tr '\n' ' ')" = "1 2 3 4 5 6 "
check "eta 0.2 for point 0, 0.5 for point 1" \
  test "$(cut -f5 "$tmp/j1/summary.tsv" | tail -n +2 | tr '\n' ' ')" = "0.2 0.2 0.2 0.5 0.5 0.5 "
same_tables "--jobs 2 gives the tables of --jobs 1" "$tmp/j2"
check "the run files hold /analysis" h5dump -a /analysis/tau_min "$tmp/j1/runs/p000-r000.h5"

# a run alone: the command commands.sh gives for run p001-r002 makes the sweep's file
line=$(grep -- '-o p001-r002.h5' "$tmp/j1/commands.sh")
(cd "$tmp" && PATH="$OLDPWD/$bin:$PATH" sh -c "$line")
check "commands.sh redoes run p001-r002 alone, the same file (h5diff)" h5diff "$tmp/p001-r002.h5" "$tmp/j1/runs/p001-r002.h5"
# the summary row is rheo-kin's on the file with the sweep's window
"$bin/rheo-kin" "$tmp/j1/runs/p001-r002.h5" --from 1 > "$tmp/kin.tsv"
close "the summary's tau_min is rheo-kin's on the run file" "$(field "$tmp/j1/summary.tsv" 6 tau_min)" "$(field "$tmp/kin.tsv" 1 tau_min)" 1e-10
close "... and its v_mean" "$(field "$tmp/j1/summary.tsv" 6 v_mean)" "$(field "$tmp/kin.tsv" 1 v_mean)" 1e-10

# killed by SIGKILL, process group and all, after two runs (the other job mid-run), then resumed
rc=0
setsid -w "$bin/rheo-sweep" "$smoke" -o "$tmp/k" --jobs 2 --quiet --kill-after-runs 2 2>/dev/null || rc=$?
check "the killed sweep died by SIGKILL" test "$rc" -eq 137
check "... leaving no table" test ! -e "$tmp/k/summary.tsv"
whole=0
for f in "$tmp"/k/runs/*.h5; do
  h5dump -a /complete "$f" 2>/dev/null | grep -q '(0): 1' && h5dump -a /analysis/tau_min "$f" >/dev/null 2>&1 &&
    whole=$((whole + 1))
done
check "... and only whole run files under their final names (2 or more)" \
  test "$whole" -eq "$(ls "$tmp"/k/runs/*.h5 | wc -l)" -a "$whole" -ge 2
sweep "$smoke" -o "$tmp/k" --jobs 2 2> "$tmp/k.err" || true
"$bin/rheo-sweep" "$smoke" -o "$tmp/k" --jobs 2 2> "$tmp/k2.err"
same_tables "resumed after kill -9: the same tables" "$tmp/k"
check "a second resume redoes nothing" grep -q '(0 run now, 6 finished before)' "$tmp/k2.err"

# a truncated run file is redone
cp -r "$tmp/j1" "$tmp/t"
rm "$tmp/t/summary.tsv"
head -c 20000 "$tmp/j1/runs/p000-r001.h5" > "$tmp/t/runs/p000-r001.h5"
"$bin/rheo-sweep" "$smoke" -o "$tmp/t" 2> "$tmp/t.err"
check "a truncated run file is redone (1 run now)" grep -q '(1 run now, 5 finished before)' "$tmp/t.err"
same_tables "... and the tables are those of the whole sweep" "$tmp/t"

# a run file of other parameters is an error, not reused
sed 's/^seed = 1 /seed = 2 /' "$smoke" > "$tmp/seed2.ini"
sed -i "s|^base = \.\./|base = $(cd "$top_srcdir" && pwd)/data/|" "$tmp/seed2.ini"
fails "a run file of another seed is an error naming it" "p000-r000.h5: seed 1 in the file, 2 in the sweep" \
  "$bin/rheo-sweep" "$tmp/seed2.ini" -o "$tmp/j1"

# shards of a job array, then --merge
for k in 1 2 3; do sweep "$smoke" -o "$tmp/s" --shard $k/3 --jobs 1; done
check "a shard writes no table" test ! -e "$tmp/s/summary.tsv"
sweep "$smoke" -o "$tmp/s" --merge
same_tables "three shards merged: the same tables" "$tmp/s"
sweep "$smoke" -o "$tmp/s2" --shard 1/2 --jobs 1
fails "--merge before every shard is done says how many are missing" "3 of 6 runs are not finished" \
  "$bin/rheo-sweep" "$smoke" -o "$tmp/s2" --merge

# the worked Slurm script, its tasks run by hand as Slurm would
for k in 1 2 3; do
  SLURM_ARRAY_TASK_ID=$k SLURM_ARRAY_TASK_COUNT=3 SLURM_CPUS_PER_TASK=1 PATH="$bin:$PATH" \
    bash "$top_srcdir/data/sweeps/slurm-array.sh" "$smoke" "$tmp/slurm" 2>/dev/null
done
sweep "$smoke" -o "$tmp/slurm" --merge
same_tables "data/sweeps/slurm-array.sh's three tasks, merged: the same tables" "$tmp/slurm"

# MPI, where it was built
if "$bin/rheo-sweep" --version >/dev/null && [ -n "${MPIRUN:-}" ] && [ -x "$MPIRUN" ]; then
  "$MPIRUN" --allow-run-as-root --oversubscribe -n 2 "$bin/rheo-sweep" "$smoke" -o "$tmp/m" --quiet
  same_tables "mpirun -n 2: the same tables" "$tmp/m"
else
  echo "ok $((n = n + 1)) - mpirun -n 2: the same tables # SKIP not built with --with-mpi"
fi

# an impossible point: its runs fail with the reason, the others go on, exit 1
cat > "$tmp/bad.ini" <<EOT
[sweep]
replicates = 2
[vary]
r_in_um = 80, 150   # r_out_um is 100
[set]
t_end_h = 0.5
EOT
rc=0
sweep "$tmp/bad.ini" -o "$tmp/b" 2> "$tmp/b.err" || rc=$?
check "a sweep with an impossible point exits 1" test "$rc" -eq 1
check "... its two runs say why" test "$(grep -c 'must be smaller than r_out_um' "$tmp/b/summary.tsv")" -eq 2
check "... the other point's two runs are ok" test "$(awk -F'\t' '$6 == "ok"' "$tmp/b/summary.tsv" | wc -l)" -eq 2
check "... and each failure is reported on stderr" test "$(grep -c 'failed: r_in_um = 150' "$tmp/b.err")" -eq 2

# an explicit step past its limit: the warning counts the runs whose dt_lambda > 2
printf '[sweep]\nreplicates = 2\nseed = 1\n[set]\nt_end_h = 0.3\nt_out_h = 0.1\ndt_h = 0.003\nsemi_implicit = 0\n' > "$tmp/stiff.ini"
sweep "$tmp/stiff.ini" -o "$tmp/stiff" 2> "$tmp/stiff.err"
past=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $c["status"] == "ok" && $c["dt_lambda"] > 2' "$tmp/stiff/summary.tsv" | wc -l)
check "runs past the stability limit: warned, with summary.tsv's count ($past of 2)" \
  grep -q "warning: $past of 2 runs ended past the step's stability limit" "$tmp/stiff.err"
check "... and there are some" test "$past" -gt 0
check "... which points.tsv counts" test "$(field "$tmp/stiff/points.tsv" 1 n_past_limit)" = "$past"
check "a stable sweep gives no such warning" sh -c "! '$bin/rheo-sweep' '$smoke' -o '$tmp/j1' 2>&1 | grep -q 'stability limit'"
printf '[sweep]\nreplicates = 1\nseed = 1\n[set]\nt_end_h = 0.02\nt_out_h = 0.005\nt_relax_h = 0\n[vary]\nt1_length_um = 0.5, 0.1, 0.2\n' > "$tmp/t1.ini"
sweep "$tmp/t1.ini" -o "$tmp/t1" 2> "$tmp/t1.err"
check "points with a T1 length below the contact range: one warning, counting them, naming the first" \
  sh -c "[ \$(wc -l < '$tmp/t1.err') -eq 1 ] && grep -q 'warning: 2 of 3 points (the first: point 1): t1_length_um = 0.1 is below' '$tmp/t1.err'"

# points.tsv against rheo-stats on summary.tsv's rows of the same point (an independent path:
# the table reader and describe), and the ODR fraction against rheo-stats fraction
awk -F'\t' 'NR == 1 || $2 == 1' "$tmp/j1/summary.tsv" > "$tmp/p1.tsv"
"$bin/rheo-stats" describe "$tmp/p1.tsv" --value tau_min > "$tmp/d.tsv" 2>/dev/null
close "point 1: tau_min mean as rheo-stats describe" "$(field "$tmp/j1/points.tsv" 2 tau_min_mean)" "$(field "$tmp/d.tsv" 1 mean)" 1e-9
close "point 1: tau_min sd as rheo-stats describe" "$(field "$tmp/j1/points.tsv" 2 tau_min_sd)" "$(field "$tmp/d.tsv" 1 sd)" 1e-9
close "point 1: tau_min n as rheo-stats describe" "$(field "$tmp/j1/points.tsv" 2 tau_min_n)" "$(field "$tmp/d.tsv" 1 n)" 0
"$bin/rheo-stats" describe "$tmp/p1.tsv" --value n_t1 > "$tmp/t1.tsv" 2>/dev/null
close "point 1: the mean T1 count as rheo-stats describe" "$(field "$tmp/j1/points.tsv" 2 n_t1_mean)" "$(field "$tmp/t1.tsv" 1 mean)" 1e-9
"$bin/rheo-stats" describe "$tmp/p1.tsv" --value elongation --by mode > "$tmp/e.tsv"
want=$(awk -F'\t' '$1 == "ODR" { print $3 }' "$tmp/e.tsv")
close "point 1: ODR elongation mean as rheo-stats describe --by mode" "$(field "$tmp/j1/points.tsv" 2 elongation_ODR_mean)" "$want" 1e-9
k=$(awk -F'\t' 'NR > 1 && $7 == "ODR"' "$tmp/p1.tsv" | wc -l)
"$bin/rheo-stats" fraction "$k" 3 > "$tmp/f.tsv"
close "point 1: ODR fraction as rheo-stats fraction" "$(field "$tmp/j1/points.tsv" 2 frac_ODR)" "$(field "$tmp/f.tsv" 1 fraction)" 1e-12
close "point 1: ODR Wilson low as rheo-stats fraction" "$(field "$tmp/j1/points.tsv" 2 frac_ODR_low)" "$(field "$tmp/f.tsv" 1 wilson_low)" 1e-12
close "point 1: ODR fraction sd as rheo-stats fraction" "$(field "$tmp/j1/points.tsv" 2 frac_ODR_sd)" "$(field "$tmp/f.tsv" 1 sd)" 1e-12
check "rheo-stats ttest reads summary.tsv as it is" \
  "$bin/rheo-stats" ttest "$tmp/j1/summary.tsv" --value v_mean --by point --groups 0,1

# the sweep's report: its numbers against rheo-stats on summary.tsv, its figures rendered
"$bin/rheo-report" sweep "$tmp/j1" --out "$tmp/rep" 2> "$tmp/rep.err"
"$bin/rheo-stats" describe "$tmp/j1/summary.tsv" --value tau_min --by mode 2>/dev/null > "$tmp/dm.tsv"
want=$(awk -F'\t' '$1 == "ODR" { print $3 }' "$tmp/dm.tsv")
got=$(awk -F'\t' '$1 == "tau_min" { print $3 }' "$tmp/rep/sweep-table.tsv")
close "report: ODR tau mean as rheo-stats describe --by mode" "$got" "$want" 1e-9
"$bin/rheo-stats" fraction "$tmp/j1/summary.tsv" --value mode --count ODR > "$tmp/share.tsv"
got=$(awk -F'\t' '$1 == "ODR share" { print $3 }' "$tmp/rep/sweep-table.tsv")
close "report: the ODR share as rheo-stats fraction --count ODR" "$got" "$(field "$tmp/share.tsv" 1 fraction)" 1e-12
# the snapshot: a closed outline (first vertex repeated) per cell of the run, n_cells blocks
id=$(awk -F'\t' '$7 == "SDR" { print $1; exit }' "$tmp/j1/summary.tsv")
[ -n "$id" ] || id=$(awk -F'\t' '$7 == "ODR" { print $1; exit }' "$tmp/j1/summary.tsv")
ncells=$(h5dump -a /n_cells "$tmp/j1/runs/$id.h5" | awk '/\(0\)/ { print $2 }')
check "report: the snapshot has one block per cell of run $id ($ncells)" \
  test "$(awk '!/^#/ && NF == 0' "$tmp/rep/snapshot.dat" | wc -l)" -eq "$ncells"
check "report: each outline is closed" awk '!/^#/ && NF { if (!have) { fx = $1; fy = $2; have = 1 } lx = $1; ly = $2; next }
  /^$/ { if (have && (lx != fx || ly != fy)) bad = 1; have = 0 } END { exit bad }' "$tmp/rep/snapshot.dat"
check "report: a standalone LaTeX document with a booktabs table" \
  sh -c "grep -q 'documentclass' '$tmp/rep/sweep-table.tex' && grep -q 'toprule' '$tmp/rep/sweep-table.tex'"
for fig in tau-by-mode omega-over-time maxwell snapshot; do
  check "report: $fig.gp and $fig.dat" test -s "$tmp/rep/$fig.gp" -a -s "$tmp/rep/$fig.dat"
  if command -v gnuplot >/dev/null; then
    check "report: $fig.png rendered" sh -c "head -c 4 '$tmp/rep/$fig.png' | grep -q PNG"
  else
    echo "ok $((n = n + 1)) - report: $fig.png rendered # SKIP no gnuplot"
  fi
done
# a sweep without ODR or SDR runs (as ShIIB's): an oscillating and an unstable run stand in for them
mkdir -p "$tmp/osc" && ln -s "$tmp/j1/runs" "$tmp/osc/runs"
awk -F'\t' 'BEGIN { OFS = "\t" } NR == 1 { print; next } { $7 = NR % 2 ? "oscillating" : "unstable"; print }' \
  "$tmp/j1/summary.tsv" > "$tmp/osc/summary.tsv"
"$bin/rheo-report" sweep "$tmp/osc" --out "$tmp/osc-rep" 2>/dev/null
check "no ODR or SDR run: omega-over-time shows the first oscillating and the first unstable run" \
  test "$(grep '^# ' "$tmp/osc-rep/omega-over-time.dat" | cut -d' ' -f2-4 | tr '\n' ';')" = \
  "oscillating run p000-r001:;unstable run p000-r000:;"
check "... and tau-by-mode says that no run has a tau" grep -q "no ODR or SDR run has a tau" "$tmp/osc-rep/tau-by-mode.gp"
check "... and the snapshot is of the first oscillating run" grep -q "^# .*/p000-r001.h5 at t = " "$tmp/osc-rep/snapshot.dat"
if command -v gnuplot >/dev/null; then
  check "... and both render" sh -c "head -c 4 '$tmp/osc-rep/tau-by-mode.png' | grep -q PNG && \
    head -c 4 '$tmp/osc-rep/omega-over-time.png' | grep -q PNG"
else
  echo "ok $((n = n + 1)) - ... and both render # SKIP no gnuplot"
fi
# the sweep against the paper's experiments: Welch's p as rheo-stats ttest --summary gives it
"$bin/rheo-report" sweep "$tmp/j1" --out "$tmp/rep3" --against "exp WT" --data "$top_srcdir/data/paper" 2>/dev/null
row=$(awk -F'\t' '$1 == "exp WT" && $2 == "tau_min" && $3 == "ODR"' "$tmp/rep3/sweep-vs-paper.tsv")
ours=$(echo "$row" | awk -F'\t' '{ print $4 "," $5 "," $6 }')
"$bin/rheo-stats" ttest --summary "$ours" 98,19,11 > "$tmp/tt.tsv"
close "against 'exp WT': ODR tau's p as rheo-stats ttest --summary" "$(echo "$row" | cut -f12)" "$(field "$tmp/tt.tsv" 1 p)" 1e-6
check "... beside the paper's 98 +- 19 (n 11)" test "$(echo "$row" | cut -f7-9 | tr '\t' ' ')" = "98 19 11"
row=$(awk -F'\t' '$1 == "exp WT" && $2 == "odr_share"' "$tmp/rep3/sweep-vs-paper.tsv")
k=$(awk -F'\t' '$6 == "ok" && $7 == "ODR"' "$tmp/j1/summary.tsv" | wc -l)
m=$(awk -F'\t' '$6 == "ok" && ($7 == "ODR" || $7 == "SDR")' "$tmp/j1/summary.tsv" | wc -l)
"$bin/rheo-stats" fraction "$k" "$m" 47 93 > "$tmp/fr.tsv"
close "against 'exp WT': the ODR share's Fisher p as rheo-stats fraction $k $m 47 93 (Fig. 1D's counts)" \
  "$(echo "$row" | cut -f12)" "$(field "$tmp/fr.tsv" 1 p_fisher)" 1e-12
check "... with a verdict column" test -n "$(echo "$row" | cut -f13)"
check "sweep-vs-paper.tex compiles" sh -c "! command -v pdflatex >/dev/null || (cd '$tmp/rep3' && pdflatex -interaction=nonstopmode -halt-on-error sweep-vs-paper.tex)"
# trend figure: the data file carries points.tsv's means, sorted by the varied key
"$bin/rheo-report" trend "$tmp/j1" --x eta --out "$tmp/trend" 2>/dev/null
check "trend: writes trend-eta.gp and .dat" test -s "$tmp/trend/trend-eta.gp" -a -s "$tmp/trend/trend-eta.dat"
got=$(awk '!/^#/ && NF && $1 == 0.5 { print $8 }' "$tmp/trend/trend-eta.dat")
close "trend: tau's mean at eta 0.5 is points.tsv's" "$got" "$(field "$tmp/j1/points.tsv" 2 tau_min_mean)" 1e-12
got=$(awk '!/^#/ && NF && $1 == 0.5 { print $24 }' "$tmp/trend/trend-eta.dat")
close "trend: the unstable share at eta 0.5 is points.tsv's" "$got" "$(field "$tmp/j1/points.tsv" 2 frac_unstable)" 1e-12
col=$(awk 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "frac_unstable") print 2 * (i - 7) }' "$tmp/trend/trend-eta.dat")
check "trend: the figure plots the unstable share's column ($col)" grep -q "using 1:$col with" "$tmp/trend/trend-eta.gp"
if command -v gnuplot > /dev/null; then check "trend: gnuplot renders it" test -s "$tmp/trend/trend-eta.png"
else ok "# SKIP gnuplot is not installed"; fi
# the slopes table: tau's slope and its standard error on eta, the closed forms Sxy / Sxx and
# sqrt(SSR / (n - 2) / Sxx) over summary.tsv's stable runs
# (ols MODE: over MODE's runs alone; "nan nan n" where no line fits)
ols() {
  awk -F'\t' -v want="$1" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  (want == "" ? $c["mode"] == "ODR" || $c["mode"] == "SDR" : $c["mode"] == want) &&
    $c["tau_min"] != "nan" && $c["tau_min"] != "NaN" { n++; x[n] = $c["eta"]; y[n] = $c["tau_min"] }
  END { for (i = 1; i <= n; i++) { mx += x[i] / n; my += y[i] / n }
        for (i = 1; i <= n; i++) { sxx += (x[i] - mx) ^ 2; sxy += (x[i] - mx) * (y[i] - my) }
        if (n < 3 || sxx == 0) { printf "nan nan %d\n", n; exit }
        b = sxy / sxx; for (i = 1; i <= n; i++) ssr += (y[i] - my - b * (x[i] - mx)) ^ 2
        printf "%.15g %.15g %d\n", b, sqrt(ssr / (n - 2) / sxx), n }' "$tmp/j1/summary.tsv"
}
ols=$(ols "")
row=$(awk -F'\t' '$3 == "tau_min" { print $6, $7, $5, $9 }' "$tmp/trend/trend-eta.tsv")
close "trend slopes: tau's slope on eta is the closed form's (${ols%% *})" "${row%% *}" "${ols%% *}" 1e-9
close "trend slopes: its standard error" "$(echo "$row" | cut -d' ' -f2)" "$(echo "$ols" | cut -d' ' -f2)" 1e-9
check "trend slopes: over the stable runs ($(echo "$ols" | cut -d' ' -f3))" test "$(echo "$row" | cut -d' ' -f3)" = "$(echo "$ols" | cut -d' ' -f3)"
check "trend slopes: a verdict" sh -c "echo '$row' | grep -Eq ' (rises|falls|no trend)\$'"
for m in ODR SDR; do
  want=$(ols $m) row=$(awk -F'\t' -v q="tau_min_$m" '$3 == q { print $6, $7, $5 }' "$tmp/trend/trend-eta.tsv")
  if [ "${want%% *}" = nan ]; then
    check "trend slopes: no line for the $m tau over ${want##* } runs" test "$row" = "$want"
  else
    close "trend slopes: the $m tau's slope, the closed form over its runs alone" "${row%% *}" "${want%% *}" 1e-9
  fi
  check "trend slopes: ... over the ${want##* } $m runs" test "${row##* }" = "${want##* }"
done
check "trend slopes: the LaTeX table" grep -q 'verdict' "$tmp/trend/trend-eta.tex"
check "trend slopes: the table compiles" sh -c "! command -v pdflatex >/dev/null || (cd '$tmp/trend' && pdflatex -interaction=nonstopmode -halt-on-error trend-eta.tex)"
check "trend: a linear x axis by default" sh -c "! grep -q 'set logscale x' '$tmp/trend/trend-eta.gp'"
"$bin/rheo-report" trend "$tmp/j1" --x eta --log-x --out "$tmp/trend-log" 2>/dev/null
check "trend --log-x: a logarithmic x axis" grep -q '^set logscale x$' "$tmp/trend-log/trend-eta.gp"
fails "--log-x outside trend" "belong to trend" "$bin/rheo-report" sweep "$tmp/j1" --log-x --out "$tmp/x"
fails "trend: an unknown key" "column 'etaa'" "$bin/rheo-report" trend "$tmp/j1" --x etaa --out "$tmp/trend"
fails "trend without --x" "trend needs --x KEY" "$bin/rheo-report" trend "$tmp/j1" --out "$tmp/trend"
# --range keeps the points in it (the smoke sweep's eta are 0.2 and 0.5)
"$bin/rheo-report" trend "$tmp/j1" --x eta --range 0.4:1 --out "$tmp/trend" 2>/dev/null
check "trend --range 0.4:1: trend-eta-0.4-1.dat holds eta 0.5 alone" \
  test "$(awk '!/^#/ && NF { print $1 }' "$tmp/trend/trend-eta-0.4-1.dat")" = 0.5
k=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  ($c["mode"] == "ODR" || $c["mode"] == "SDR") && $c["eta"] == 0.5 && $c["tau_min"] + 0 == $c["tau_min"]' \
  "$tmp/j1/summary.tsv" | wc -l)
check "... its tau line over the $k stable runs at eta 0.5, and no slope from one x" \
  test "$(awk -F'\t' '$3 == "tau_min" { print $5, $6 }' "$tmp/trend/trend-eta-0.4-1.tsv")" = "$k nan"
"$bin/rheo-report" trend "$tmp/j1" --x eta --range 0:1 --out "$tmp/trend" 2>/dev/null
check "trend --range 0:1, both points: the whole sweep's slopes" \
  test "$(cut -f3,5- "$tmp/trend/trend-eta-0-1.tsv")" = "$(cut -f3,5- "$tmp/trend/trend-eta.tsv")"
fails "trend --range: LO above HI" "is not LO:HI" "$bin/rheo-report" trend "$tmp/j1" --x eta --range 1:0 --out "$tmp/trend"
fails "trend --range: one number is not a range" "is not LO:HI" "$bin/rheo-report" trend "$tmp/j1" --x eta --range 0 --out "$tmp/trend"
fails "trend --range: no HI" "is not LO:HI" "$bin/rheo-report" trend "$tmp/j1" --x eta --range 0: --out "$tmp/trend"
fails "trend --range: no point in it" "no point has eta in 2 to 3" \
  "$bin/rheo-report" trend "$tmp/j1" --x eta --range 2:3 --out "$tmp/trend"
fails "--range outside trend" "belong to trend" "$bin/rheo-report" sweep "$tmp/j1" --range 0:1 --out "$tmp/x"
# rings: a small single-ring assay (3 concentric runs of 4 rings, 6 h); the fit is rheo-fit v1's
# on the plotted rings, which are rheo-kin --rings' rows of the steadily rotating rings
printf '[sweep]\nreplicates = 3\nseed = 1\n[set]\ngeometry = concentric\nn_rings = 4\nr_in_um = 30\nr_out_um = 40\ncell_area_um2 = 100\nt_end_h = 6\n' > "$tmp/conc.ini"
sweep "$tmp/conc.ini" -o "$tmp/conc" --jobs 2
"$bin/rheo-report" rings WT="$tmp/conc" --out "$tmp/rings" 2>/dev/null
awk 'NR > 1 && /^$/ { exit } !/^#/ && NF { print $1 "\t" $2 }' "$tmp/rings/v1-bands.dat" | { printf 'r\tv\n'; cat; } > "$tmp/rv.tsv"
"$bin/rheo-fit" v1 "$tmp/rv.tsv" --r r --v v 2>/dev/null > "$tmp/rvfit.tsv"
close "rings: v_a is rheo-fit v1's on the plotted rings" "$(field "$tmp/rings/rings-fit.tsv" 1 estimate)" "$(field "$tmp/rvfit.tsv" 1 estimate)" 1e-6
close "rings: mu_a is rheo-fit v1's on the plotted rings" "$(field "$tmp/rings/rings-fit.tsv" 2 estimate)" "$(field "$tmp/rvfit.tsv" 2 estimate)" 1e-6
check "rings: the input column holds the set's v_a (39.2, the default)" test "$(field "$tmp/rings/rings-fit.tsv" 1 input)" = 39.2
"$bin/rheo-kin" "$tmp/conc/runs/p000-r000.h5" --rings "$tmp/kr.tsv" > /dev/null 2>&1
want=$(awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next } $c["stable_share"] >= 0.8 { printf "%.10g ", $c["v_um_per_h"] }' "$tmp/kr.tsv")
got=$(awk 'NR > 1 && /^$/ { exit } !/^#/ && NF { printf "%s ", $2 }' "$tmp/rings/v1-bands.dat" | cut -d' ' -f1-$(echo "$want" | wc -w))
# the figure's data carry 8 digits: equal to 1e-6 (a digit-by-digit match could round twice)
check "rings: the first run's plotted speeds are rheo-kin --rings' stable rings ($want)" \
  awk -v got="$got" -v want="$want" 'BEGIN { n = split(got, g, " "); m = split(want, w, " ")
    for (i = 1; i <= m; i++) if (!(i <= n && (g[i] - w[i])^2 <= (1e-6 * w[i])^2)) exit 1; exit !(m > 0 && n == m) }'
fails "rings: double rings (one radius) cannot be fitted" "the V1 fit failed: every point is at one radius" "$bin/rheo-report" rings X="$tmp/j1" --out "$tmp/rings2"
# [kinematics] frame_links: rheo-kin --frame-links in commands.sh and in the summary
params=$(cd "$top_srcdir/data/params" && pwd)
{ sed "s|^base = .*|base = $params/default.ini|" "$smoke"; printf 'frame_links = 2\n'; } > "$tmp/fl.ini"
sweep "$tmp/fl.ini" -o "$tmp/fl" --replicates 1 --jobs 2
check "frame_links = 2: commands.sh analyses with --frame-links 2" grep -q -- '--frame-links 2 ' "$tmp/fl/commands.sh"
"$bin/rheo-kin" "$tmp/fl/runs/p001-r000.h5" --from 1 --frame-links 2 > "$tmp/kinfl.tsv"
close "... and the summary's tau_min is rheo-kin --frame-links 2's" "$(field "$tmp/fl/summary.tsv" 2 tau_min)" "$(field "$tmp/kinfl.tsv" 1 tau_min)" 1e-10
# finished runs analysed otherwise than the sweep file says are not taken as they are
sed "s|^base = .*|base = $params/default.ini|" "$smoke" > "$tmp/fl0.ini"
fails "a finished run analysed with other [kinematics]: an error that names it and how to redo it" \
  "p000-r000.h5: analysed with other \[kinematics\] than the sweep's: frame_links 2 in the file, 0 in the sweep (--reanalyse or rheo-kin .* --write-h5 --from 1 --sigma 0.75 --cutoff 3 analyses it again" \
  "$bin/rheo-sweep" "$tmp/fl0.ini" -o "$tmp/fl" --replicates 1 --quiet
sed 's/^from_h = 1 /from_h = 2 /' "$tmp/fl.ini" > "$tmp/fl2.ini"
fails "... and with another window" "the window 1 to 3 h in the file, 2 to 3 h in the sweep" \
  "$bin/rheo-sweep" "$tmp/fl2.ini" -o "$tmp/fl" --replicates 1 --quiet
cp "$tmp/fl/runs/p001-r000.h5" "$tmp/before.h5"
{ cat "$tmp/fl0.ini"; printf 'frame_links = 1000\n'; } > "$tmp/fl1000.ini"
fails "--reanalyse with kinematics the runs cannot give: the sweep stops first" \
  "p000-r000.h5: with the sweep's \[kinematics\]: link changes every 1000 frames: the window holds only 21 frames" \
  "$bin/rheo-sweep" "$tmp/fl1000.ini" -o "$tmp/fl" --replicates 1 --quiet --reanalyse
check "... and the runs are as they were (h5diff)" h5diff "$tmp/before.h5" "$tmp/fl/runs/p001-r000.h5"
sweep "$tmp/fl0.ini" -o "$tmp/fl" --replicates 1 --reanalyse
"$bin/rheo-kin" "$tmp/fl/runs/p001-r000.h5" --from 1 > "$tmp/kin0.tsv"
close "--reanalyse: the runs analysed with the sweep's kinematics (tau_min as rheo-kin's)" "$(field "$tmp/fl/summary.tsv" 2 tau_min)" "$(field "$tmp/kin0.tsv" 1 tau_min)" 1e-10
check "... their simulations kept (h5diff /frames)" h5diff "$tmp/before.h5" "$tmp/fl/runs/p001-r000.h5" /frames /frames
check "... and /analysis says frame_links 0" sh -c "h5dump -a /analysis/frame_links '$tmp/fl/runs/p001-r000.h5' | grep -q '(0): 0\$'"
fails "--reanalyse with --merge" "give --reanalyse to the shards" "$bin/rheo-sweep" "$tmp/fl0.ini" -o "$tmp/fl" --merge --reanalyse
if [ -n "${MPIRUN:-}" ] && [ -x "$MPIRUN" ]; then # the same under MPI: the ranks analyse again
  sweep "$tmp/fl.ini" -o "$tmp/flm" --replicates 1 --jobs 2
  "$MPIRUN" --allow-run-as-root --oversubscribe -n 2 "$bin/rheo-sweep" "$tmp/fl0.ini" -o "$tmp/flm" --replicates 1 --quiet --reanalyse
  check "mpirun -n 2 --reanalyse: the local --reanalyse's summary, byte for byte" cmp "$tmp/fl/summary.tsv" "$tmp/flm/summary.tsv"
else
  echo "ok $((n = n + 1)) - mpirun -n 2 --reanalyse: the local --reanalyse's summary, byte for byte # SKIP not built with --with-mpi"
fi
# command-line overrides: --replicates and --set (as [set]), in the tables and in commands.sh
sweep "$smoke" -o "$tmp/ov" --replicates 1 --set cell_area_um2=90 --jobs 2
check "--replicates 1: two runs" test "$(wc -l < "$tmp/ov/summary.tsv")" -eq 3
check "--set reaches the runs: commands.sh sets cell_area_um2=90" grep -q -- '--set cell_area_um2=90' "$tmp/ov/commands.sh"
check "--set reaches the runs: the run file's cell_area_um2 is 90" \
  sh -c "h5dump -a /parameters/cell_area_um2 '$tmp/ov/runs/p000-r000.h5' | grep -q '(0): 90'"
fails "--set of a varied key" "key 'eta': the sweep varies it" "$bin/rheo-sweep" "$smoke" -o "$tmp/ov2" --set eta=1
fails "--set of an unknown key" "did you mean 'eta'" "$bin/rheo-sweep" "$smoke" -o "$tmp/ov2" --set etta=1
fails "--replicates 0" "option --replicates" "$bin/rheo-sweep" "$smoke" -o "$tmp/ov2" --replicates 0
# document: the report's tables and figures in one LaTeX file
parts="$tmp/rep/sweep-table.tex $tmp/rep3/sweep-vs-paper.tex"
! command -v gnuplot > /dev/null || parts="$parts $tmp/rep/tau-by-mode.png"
"$bin/rheo-report" document --out "$tmp/doc/all.tex" --title "smoke" $parts 2>/dev/null
check "document: holds the sweep table's rows" grep -q 'ODR share & - &' "$tmp/doc/all.tex"
check "document: one preamble" test "$(grep -c 'documentclass' "$tmp/doc/all.tex")" -eq 1
if command -v pdflatex > /dev/null; then check "document: compiled (all.pdf)" test -s "$tmp/doc/all.pdf"
else ok "# SKIP pdflatex is not installed"; fi
fails "document: a part that is neither .tex nor .png" "a part is a generated .tex table or a .png figure" \
  "$bin/rheo-report" document --out "$tmp/doc/bad.tex" "$tmp/j1/summary.tsv"
check "document: nothing written after a bad part" test ! -e "$tmp/doc/bad.tex"
fails "an unknown condition is named" "no velocity, tau or elongation row of condition 'exp XX'" \
  "$bin/rheo-report" sweep "$tmp/j1" --out "$tmp/rep4" --against "exp XX" --data "$top_srcdir/data/paper"
mkdir "$tmp/nognuplot"
for p in sh awk sed grep cat head; do ln -s "$(command -v $p)" "$tmp/nognuplot/$p"; done
PATH="$tmp/nognuplot" "$bin/rheo-report" sweep "$tmp/j1" --out "$tmp/rep2" 2> "$tmp/rep2.err"; rc=$?
check "report without gnuplot: exit 0, the scripts written, one line says so" \
  sh -c "[ $rc -eq 0 ] && [ -s '$tmp/rep2/maxwell.gp' ] && grep -q 'gnuplot is not installed' '$tmp/rep2.err'"

# usage and sweep-file errors
fails "no -o" "give the output directory" "$bin/rheo-sweep" "$smoke"
fails "--jobs 0" "option --jobs" "$bin/rheo-sweep" "$smoke" -o "$tmp/x" --jobs 0
fails "--shard 3/2" "option --shard" "$bin/rheo-sweep" "$smoke" -o "$tmp/x" --shard 3/2
fails "--jobs twice" "given twice" "$bin/rheo-sweep" "$smoke" -o "$tmp/x" --jobs 1 --jobs 2
fails "a missing sweep file" "nope.ini" "$bin/rheo-sweep" "$tmp/nope.ini" -o "$tmp/x"
done_testing
