#!/bin/sh
# rheo-calibrate: it recovers a known parameter from targets simulated with it (single rings,
# 3 replicates of 4 h: v_a = 32.9 um/h searched in 20-45); step 1's activity is rheo-fit v1's;
# a second run retraces the search; a limit adds its penalty (a median's, a share of runs past a max, the failed runs' share); a failed evaluation stops it; bad
# calibration files stop it with FILE:LINE and the key.
. "${top_srcdir:-.}/tests/lib.sh"

bin=$(cd "$bin" && pwd) top_srcdir=$(cd "$top_srcdir" && pwd)
cd "$tmp"
printf 'geometry = single\nv_a_um_per_h = 32.9\nmu_a_per_h = 0.265\ncell_area_um2 = 100\n' > single.ini
printf '[sweep]\nbase = single.ini\nreplicates = 3\nseed = 1\n[set]\nt_end_h = 4\n' > truth.ini
"$bin/rheo-sweep" truth.ini -o truth --quiet
"$bin/rheo-stats" describe truth/summary.tsv --value v_mean > truth.tsv 2>/dev/null
target="$(field truth.tsv 1 mean), $(field truth.tsv 1 sd), 3"
cal() { # cal FILE [EXTRA [calibration] LINES] [PARAMETERS LINE] [TARGETS LINE]
  printf '[calibration]\nbase = single.ini\nreplicates = 3\nt_end_h = 4\nseed = 1\nevaluations = 12\n%s\n[parameters]\n%s\n[targets]\n%s\n' \
    "${2:-}" "${3:-v_a_um_per_h = 20:45}" "${4:-v_mean = $target}" > "$1"
}
cal c.ini
check "the calibration runs" "$bin/rheo-calibrate" c.ini -o c1 --jobs 2 --quiet
best=$(awk '$1 == "v_a_um_per_h" { print $3 }' c1/best.ini)
close "it recovers v_a = 32.9 um/h (the set the targets were simulated with) to 1%: $best" "$best" 32.9 0.01
check "targets.tsv: the best ensemble is consistent with the target" \
  test "$(field c1/targets.tsv 1 verdict)" = consistent
check "history.tsv: one row per search evaluation, at most the budget of 12" \
  sh -c "n=\$(tail -n +2 c1/history.tsv | wc -l); [ \$n -ge 3 ] && [ \$n -le 12 ]"
check "neighbours.tsv: best +- 10% of the range, both further from the targets" \
  awk -F'\t' 'NR > 1 && $1 != "seed" { n++; if (!($4 > 0)) bad = 1 } END { exit bad || n != 2 }' c1/neighbours.tsv
check "neighbours.tsv: a last row, the best at the next seeds (4, after 3 replicates from 1)" \
  awk -F'\t' 'END { exit !($1 == "seed" && $2 == 4 && $3 >= 0) }' c1/neighbours.tsv
last=$(ls c1/evals/*.ini | tail -n 1)
check "... simulated with the best's v_a from seed 4" sh -c "grep -q '^seed = 4\$' $last &&
  grep -q '^v_a_um_per_h = $(awk '$1 == "v_a_um_per_h" { print substr($3, 1, 8) }' c1/best.ini)' $last"
check "rheo-sim reads best.ini" "$bin/rheo-sim" c1/best.ini --set t_end_h=0.2 --quiet -o b.h5
cp c1/history.tsv history-1.tsv
check "run again: the same search, reusing the runs" "$bin/rheo-calibrate" c.ini -o c1 --jobs 2 --quiet
check "... the same history, byte for byte" cmp history-1.tsv c1/history.tsv
first=$(ls c1/evals/e000/runs/*.h5 | head -n 1)
"$bin/rheo-kin" "$first" --write-h5 --sigma 1.5 > /dev/null 2>&1
check "a run analysed otherwise (rheo-kin --sigma 1.5): the rerun analyses it again" "$bin/rheo-calibrate" c.ini -o c1 --jobs 2 --quiet
check "... and retraces the same search" cmp history-1.tsv c1/history.tsv
# limits: a median past its limit adds 1e4 median / max to the distance; one within adds nothing
median() { # median FILE COLUMN: over the data rows, by sort (not the library's median)
  awk -F'\t' -v col="$2" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next } { print $c }' "$1" |
    sort -g | awk '{ x[NR] = $1 } END { print NR % 2 ? x[(NR + 1) / 2] : (x[NR / 2] + x[NR / 2 + 1]) / 2 }'
}
cal l1.ini "evaluations = 2" "v_a_um_per_h = 20:45" "v_mean = $target
[limits]
n_t1 = 1e9
elongation = 1e-6"
sed -i 's/^evaluations = 12/evaluations = 2/' l1.ini
"$bin/rheo-calibrate" l1.ini -o l1 --jobs 2 --quiet 2> l1.err
el=$(median c1/evals/e000/summary.tsv elongation)
close "limits: the history gives the median elongation over the first candidate's runs ($el)" \
  "$(field l1/history.tsv 1 median_elongation)" "$el" 1e-9
close "... and its median T1 count" "$(field l1/history.tsv 1 median_n_t1)" "$(median c1/evals/e000/summary.tsv n_t1)" 1e-9
want=$(awk -v d="$(field c1/history.tsv 1 distance)" -v m="$el" 'BEGIN { printf "%.12g", d + 1e4 * m / 1e-6 }')
close "... past elongation <= 1e-6, its distance is the limitless one + 1e4 median / 1e-6 ($want); n_t1 <= 1e9 adds nothing" \
  "$(field l1/history.tsv 1 distance)" "$want" 1e-9
check "... best.ini says the best is past that limit" grep -q "^# limit elongation <= 1e-06: median .*(past it" l1/best.ini
check "... and a warning says no candidate kept it" grep -q "warning: no candidate kept elongation <= 1e-06" l1.err
# a share of the runs past a max: COLUMN = MAX, SHARE; the share counted here from the first
# candidate's summary (runs whose elongation is above its median)
past=$(awk -F'\t' -v m="$el" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "elongation") c = i; next }
  { n++; p += $c > m } END { printf "%.12g", p / n }' c1/evals/e000/summary.tsv)
cal sh1.ini "evaluations = 1" "v_a_um_per_h = 20:45" "v_mean = $target
[limits]
elongation = $el, 0.25"
sed -i 's/^evaluations = 12/evaluations = 1/' sh1.ini
"$bin/rheo-calibrate" sh1.ini -o sh1 --jobs 2 --quiet 2> sh1.err
close "share limit: history.tsv's past_elongation is the share of the runs past the max ($past)" \
  "$(field sh1/history.tsv 1 past_elongation)" "$past" 1e-12
want=$(awk -v d="$(field c1/history.tsv 1 distance)" -v s="$past" 'BEGIN { printf "%.12g", (s > 0.25 ? d + 1e4 * s / 0.25 : d) }')
close "... past a share of 0.25 it adds 1e4 share / 0.25 to the distance ($want)" "$(field sh1/history.tsv 1 distance)" "$want" 1e-9
elg=$(awk -v x="$el" 'BEGIN { printf "%g", x }')
check "... best.ini names the limit's form" grep -q "^# limit elongation <= $elg in all but 0.25 of the runs: past " sh1/best.ini
cal sh2.ini "evaluations = 1" "v_a_um_per_h = 20:45" "v_mean = $target
[limits]
elongation = $el, 0.9"
sed -i 's/^evaluations = 12/evaluations = 1/' sh2.ini
"$bin/rheo-calibrate" sh2.ini -o sh2 --jobs 2 --quiet 2> sh2.err
close "... within a share of 0.9 it adds nothing" "$(field sh2/history.tsv 1 distance)" "$(field c1/history.tsv 1 distance)" 1e-12
# the failed-runs limit: a candidate whose every run fails (r_in_um past the base's r_out_um,
# 100) has share 1 of failed runs, so 1e4 * 1 / 0.5 plus 100 for its missing target
cal f1.ini "evaluations = 1" "r_in_um = 95:120:110" "v_mean = $target
[limits]
failed = 0.5"
sed -i 's/^evaluations = 12/evaluations = 1/' f1.ini
"$bin/rheo-calibrate" f1.ini -o f1 --jobs 2 --quiet 2> f1.err
check "failed limit: history.tsv's share_failed is 1 when every run fails" test "$(field f1/history.tsv 1 share_failed)" = 1
close "... and the distance is 100 (the missing target) + 1e4 * 1 / 0.5" "$(field f1/history.tsv 1 distance)" 20100 1e-12
check "... best.ini says so" grep -q "^# limit failed <= 0.5: share 1 over its runs (past it" f1/best.ini
check "... and the warning names the share" grep -q "warning: no candidate kept failed <= 0.5 (the best's share is 1)" f1.err
# step 1: the single-ring fit gives the activity of every candidate
cp "$top_srcdir/data/examples/mutant/rings.csv" rings.csv
cal s1.ini "single_ring = rings.csv" "shape_index = 3.7:4.0" "v_mean = $target"
sed -i 's/^evaluations = 12/evaluations = 2/' s1.ini
"$bin/rheo-calibrate" s1.ini -o s1 --quiet
"$bin/rheo-fit" v1 rings.csv --r-in r_in_um --r-out r_out_um --v v_um_per_h > fit.tsv 2>/dev/null
check "step 1: best.ini's v_a is rheo-fit v1's on the single rings" \
  test "$(awk '$1 == "v_a_um_per_h" { print substr($3, 1, 10) }' s1/best.ini)" = "$(field fit.tsv 1 estimate | cut -c1-10)"
check "step 1: the candidates were simulated with it" grep -q "^v_a_um_per_h = $(field fit.tsv 1 estimate | cut -c1-8)" s1/evals/e000.ini
# an evaluation that cannot write its runs stops the search with that error
mkdir -p e1/evals && : > e1/evals/e001
fails "a failed evaluation stops the search, naming what failed" "e1/evals/e001" "$bin/rheo-calibrate" c.ini -o e1 --quiet
check "... after the one evaluation before it" test "$(tail -n +2 e1/history.tsv | wc -l)" -eq 1
# bad files
bad() { fails "$1" "$2" "$bin/rheo-calibrate" "$3" -o badout; }
cal b1.ini "" "etaa = 0:1"
bad "an unknown parameter, with its nearest key" "b1.ini:9: key 'etaa': unknown parameter key (did you mean 'eta'?)" b1.ini
cal b2.ini "" "eta = 1:0"
bad "bounds out of order" "b2.ini:9: key 'eta': '1:0' is not LOW:HIGH" b2.ini
cal b3.ini "" "eta = -1:1"
bad "bounds outside the key's range" "b3.ini:9: key 'eta': bounds -1:1 leave the key's range" b3.ini
cal b4.ini "" "" "speed = 1, 1, 3"
bad "an unknown target" "b4.ini:11: key 'speed': not a target" b4.ini
cal b5.ini "" "" "v_mean = 13, 2"
bad "a target without n" "b5.ini:11: key 'v_mean': '13, 2' is not MEAN, SD, N" b5.ini
cal b6.ini "replicate = 3"
bad "an unknown [calibration] key" "b6.ini:7: key 'replicate': unknown key in \[calibration\]" b6.ini
cal b7.ini "single_ring = gone.csv"
bad "a missing single-ring table" "gone.csv" b7.ini
cal b9.ini "" "" "v_mean = $target
[limits]
t1_count = 100"
bad "an unknown limit" "b9.ini:13: key 't1_count': not a limit" b9.ini
cal b10.ini "" "" "v_mean = $target
[limits]
n_t1 = 0"
bad "a limit that is not > 0" "b10.ini:13: key 'n_t1': '0' is not MAX > 0 or MAX, SHARE" b10.ini
cal b11.ini "" "" "v_mean = $target
[limits]
n_t1 = 5000, 1.5"
bad "a share of runs past the limit outside (0, 1)" "b11.ini:13: key 'n_t1': the share of runs past 5000, 1.5, is not in (0, 1)" b11.ini
cal b12.ini "" "" "v_mean = $target
[limits]
failed = 0.5, 0.1"
bad "a share given to the failed-runs limit" "b12.ini:13: key 'failed': '0.5, 0.1' is not a number > 0" b12.ini
printf '[calibration]\nreplicates = 3\n[parameters]\neta = 0:1\n' > b8.ini
bad "no targets" "needs at least one \[parameters\] key and one \[targets\] key" b8.ini
check "nothing was simulated for a bad file" test ! -e badout/evals
fails "no -o" "give the output directory" "$bin/rheo-calibrate" c.ini
done_testing
