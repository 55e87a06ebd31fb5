#!/bin/sh
# rheo-pipeline end to end on a tiny copy of data/examples/mutant (3 replicates of 3 h): the fit
# is rheo-fit's and holds the values the data were made with, the comparison rows are what
# rheo-stats computes from the sweeps' summaries, Holm's adjustment is recomputed here, the
# report compiles; every bad input stops it before any simulation.
. "${top_srcdir:-.}/tests/lib.sh"

ex="$top_srcdir/data/examples/mutant"
mkdir "$tmp/in"
cp "$ex/rings.csv" "$ex/doubles.csv" "$tmp/in/"
tiny() { # tiny FILE [EXTRA LINES]: a mutant file of 3 replicates of 3 h
  printf '[mutant]\nname = ShX\nsingle_ring = rings.csv\ndouble_ring = doubles.csv\n%s\n[simulation]\nreplicates = 3\nt_end_h = 3\nseed = 1\n' "${2:-}" > "$1"
}
tiny "$tmp/in/ShX.ini"
pipe() { "$bin/rheo-pipeline" "$@" --quiet; }

check "the pipeline runs end to end" pipe "$tmp/in/ShX.ini" -o "$tmp/res" --jobs 2
o="$tmp/res"
for f in fit.tsv fit-band.tsv mutant.ini sweep-mutant.ini sweep-base.ini mutant/summary.tsv base/summary.tsv \
         comparison.tsv sweep-table.tsv report.tex v1-fit.gp v1-fit.dat tau-by-mode.gp; do
  check "it writes $f" test -s "$o/$f"
done
"$bin/rheo-fit" v1 "$tmp/in/rings.csv" --r-in r_in_um --r-out r_out_um --v v_um_per_h > "$tmp/fit.tsv" 2>/dev/null
check "fit.tsv is what rheo-fit v1 writes for the same table" cmp "$tmp/fit.tsv" "$o/fit.tsv"
# make-example.sh drew the rings from V1 with v_a = 27 um/h, mu_a = 0.7 1/h
check "the 80% interval of v_a holds 27 (the value the rings were made with)" \
  awk -F'\t' '$1 == "v_a" && !($4 <= 27 && 27 <= $5) { exit 1 }' "$o/fit.tsv"
check "the 80% interval of mu_a holds 0.7" awk -F'\t' '$1 == "mu_a" && !($4 <= 0.7 && 0.7 <= $5) { exit 1 }' "$o/fit.tsv"
check "mutant.ini holds the fitted v_a" \
  test "$(awk '$1 == "v_a_um_per_h" { print $3 }' "$o/mutant.ini" | cut -c1-6)" = "$(field "$o/fit.tsv" 1 estimate | cut -c1-6)"
check "rheo-sim reads mutant.ini" "$bin/rheo-sim" "$o/mutant.ini" --set t_end_h=0.2 --quiet -o "$tmp/m.h5"
check "the base set is simulated with the mutant's seeds" \
  test "$(cut -f4 "$o/mutant/summary.tsv" | tr '\n' ' ')" = "$(cut -f4 "$o/base/summary.tsv" | tr '\n' ' ')"
check "nine comparison rows with measured double rings" test "$(wc -l < "$o/comparison.tsv")" -eq 10

# the rows against rheo-stats: the stable runs of both sweeps (or the measured rings) as one table
stable() { # stable GROUP SUMMARY COLUMN: rows "GROUP<TAB>value" of the ODR and SDR runs
  awk -F'\t' -v g="$1" -v col="$3" 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
    $c["mode"] == "ODR" || $c["mode"] == "SDR" { print g "\t" $c[col] }' "$2"
}
row() { awk -F'\t' -v q="$1" -v b="$2" '$1 == q && $6 == b { print $'"$3"' }' "$o/comparison.tsv"; }
for q in v_mean:velocity_um_per_h tau_min:tau_min tau_r2:tau_r2 elongation:elongation; do
  col=${q%%:*} name=${q#*:}
  { printf 'group\tx\n'; stable a "$o/mutant/summary.tsv" "$col"; stable b "$o/base/summary.tsv" "$col"; } > "$tmp/q.tsv"
  want=$("$bin/rheo-stats" ttest "$tmp/q.tsv" --value x --by group --groups a,b 2>/dev/null | field /dev/stdin 1 p)
  close "$name, mutant against WT: Welch's p is rheo-stats ttest's" "$(row "$name" "sim WT" 11)" "$want" 1e-9
done
tr ',' '\t' < "$tmp/in/doubles.csv" > "$tmp/d.tsv"
{ printf 'group\tx\n'; stable a "$o/mutant/summary.tsv" tau_min; awk -F'\t' 'NR > 1 { print "b\t" $3 }' "$tmp/d.tsv"; } > "$tmp/q.tsv"
want=$("$bin/rheo-stats" ttest "$tmp/q.tsv" --value x --by group --groups a,b 2>/dev/null | field /dev/stdin 1 p)
close "tau, simulated against measured ShX: Welch's p is rheo-stats ttest's" "$(row tau_min "exp ShX" 11)" "$want" 1e-9
modes() { awk -F'\t' 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "mode") c = i; next } { print $c }' "$1"; }
k1=$(modes "$o/mutant/summary.tsv" | grep -c '^ODR$') n1=$(modes "$o/mutant/summary.tsv" | grep -c '^[OS]DR$')
k2=$(modes "$o/base/summary.tsv" | grep -c '^ODR$') n2=$(modes "$o/base/summary.tsv" | grep -c '^[OS]DR$')
want=$("$bin/rheo-stats" fraction "$k1" "$n1" "$k2" "$n2" 2>/dev/null | field /dev/stdin 1 p_fisher)
close "the ODR share: Fisher's p is rheo-stats fraction's" "$(row ODR_share "sim WT" 11)" "$want" 1e-12
# Holm (R's p.adjust): sort the m defined p ascending, q_(i) = max_{j <= i} min(1, (m - j + 1) p_(j))
awk -F'\t' 'NR > 1 && $11 != "NaN" { print NR "\t" $11 "\t" $12 }' "$o/comparison.tsv" | sort -t"$(printf '\t')" -k2,2g |
  awk -F'\t' '{ p[NR] = $2; got[NR] = $3 } END { m = NR; run = 0
    for (i = 1; i <= m; i++) { q = (m - i + 1) * p[i]; if (q > 1) q = 1; if (q > run) run = q
      d = run - got[i]; if (d < 0) d = -d; if (d > 1e-9 * (run > 1e-300 ? run : 1)) bad = 1 }
    exit bad }' > /dev/null
check "p_adjusted is Holm's adjustment of the defined p-values, recomputed here" test $? -eq 0
# the LaTeX table shows the TSV's numbers: the first row's mean of the mutant to 3 digits
m3=$(awk -v x="$(row velocity_um_per_h "sim WT" 3)" 'BEGIN { printf "%.3g", x }')
check "report.tex shows comparison.tsv's numbers (velocity, mutant mean $m3)" grep -q "sim ShX: \$$m3 " "$o/report.tex"

if command -v gnuplot > /dev/null; then
  for f in v1-fit tau-by-mode omega-over-time maxwell; do check "gnuplot rendered $f.png" test -s "$o/$f.png"; done
else
  ok "# SKIP gnuplot is not installed: the figures are not rendered"
fi
if command -v pdflatex > /dev/null; then
  check "report.tex compiles with pdflatex (report.pdf)" test -s "$o/report.pdf"
  check "the mutant's sweep table compiles with pdflatex" \
    sh -c "cd '$o' && pdflatex -interaction=nonstopmode -halt-on-error sweep-table.tex"
else
  ok "# SKIP pdflatex is not installed: the report is not compiled"
fi
# rheo-report groups on the same two sweeps: the rows of comparison.tsv against WT (the values
# now read back from summary.tsv's text)
"$bin/rheo-report" groups WT="$o/base" ShX="$o/mutant" --out "$tmp/groups" --data "$top_srcdir/data/paper" 2>/dev/null
for q in velocity_um_per_h tau_min tau_r2 elongation ODR_share; do
  got=$(awk -F'\t' -v q=$q '$1 == q { print $11 }' "$tmp/groups/groups.tsv")
  close "groups: $q's p is comparison.tsv's" "$got" "$(row $q "sim WT" 11)" 1e-9
done
if command -v pdflatex > /dev/null; then
  check "groups.tex compiles" sh -c "cd '$tmp/groups' && pdflatex -interaction=nonstopmode -halt-on-error groups.tex"
else ok "# SKIP pdflatex is not installed"; fi
fails "groups: one group is not a comparison" "groups needs 2 to 8" "$bin/rheo-report" groups WT="$o/base" --out "$tmp/groups"
fails "groups: NAME=DIR" "is not NAME=SWEEP_DIR" "$bin/rheo-report" groups WT="$o/base" "$o/mutant" --out "$tmp/groups"
cp "$o/comparison.tsv" "$tmp/comparison-1.tsv"
check "run again, it reuses the runs and gives the same comparison" pipe "$tmp/in/ShX.ini" -o "$o"
check "the same comparison.tsv, byte for byte" cmp "$tmp/comparison-1.tsv" "$o/comparison.tsv"
first=$(ls "$o"/mutant/runs/*.h5 | head -n 1)
"$bin/rheo-kin" "$first" --write-h5 --sigma 1.5 > /dev/null 2>&1
check "a run analysed otherwise (rheo-kin --sigma 1.5): the rerun analyses it again" pipe "$tmp/in/ShX.ini" -o "$o"
check "... and gives the same comparison.tsv" cmp "$tmp/comparison-1.tsv" "$o/comparison.tsv"

# bad inputs: one line naming the file and what is wrong, and nothing simulated
bad() { # bad NAME PATTERN MUTANT.ini
  rm -rf "$tmp/bad"
  fails "$1" "$2" "$bin/rheo-pipeline" "$3" -o "$tmp/bad"
  if [ -e "$tmp/bad/mutant" ]; then not_ok "$1: nothing simulated"; else ok "$1: nothing simulated"; fi
}
bad "a missing mutant file" "nothere.ini: No such file" "$tmp/in/nothere.ini"
tiny "$tmp/in/key.ini" "replicate = 3"
bad "an unknown key" "key.ini:5: key 'replicate': unknown key in \[mutant\]" "$tmp/in/key.ini"
printf '[mutant]\nsingle_ring = rings.csv\n' > "$tmp/in/noname.ini"
bad "no name" "noname.ini: \[mutant\] needs name" "$tmp/in/noname.ini"
sed 's/rings.csv/gone.csv/' "$tmp/in/ShX.ini" > "$tmp/in/gone.ini"
bad "a missing single-ring file" "gone.csv" "$tmp/in/gone.ini"
sed 's/v_um_per_h/speed/' "$tmp/in/rings.csv" > "$tmp/in/nocol.csv"
sed 's/rings.csv/nocol.csv/' "$tmp/in/ShX.ini" > "$tmp/in/nocol.ini"
bad "a missing column" "nocol.csv.*v_um_per_h" "$tmp/in/nocol.ini"
sed '5s/^50,/fifty,/' "$tmp/in/rings.csv" > "$tmp/in/nan.csv"
sed 's/rings.csv/nan.csv/' "$tmp/in/ShX.ini" > "$tmp/in/nan.ini"
bad "a radius that is not a number" "nan.csv:5: column 'r_in_um': 'fifty' is not a finite number" "$tmp/in/nan.ini"
sed '2s/^ODR/clockwise/' "$tmp/in/doubles.csv" > "$tmp/in/mode.csv"
sed 's/doubles.csv/mode.csv/' "$tmp/in/ShX.ini" > "$tmp/in/mode.ini"
bad "a measured mode that is not a mode" "mode.csv:2: column 'mode': 'clockwise'" "$tmp/in/mode.ini"
head -4 "$tmp/in/rings.csv" | sed '3,4s/^[0-9]*,[0-9]*,/30,40,/' > "$tmp/in/one.csv"
sed 's/rings.csv/one.csv/' "$tmp/in/ShX.ini" > "$tmp/in/one.ini"
bad "single rings of one radius cannot be fitted" "one.csv: the V1 fit failed" "$tmp/in/one.ini"
printf '[mutant]\nname = ShX\nsingle_ring = rings.csv\n[simulation]\nbase = nobase.ini\n' > "$tmp/in/nobase.ini"
bad "a missing base set" "nobase.ini" "$tmp/in/nobase.ini"
printf '[mutant]\nname = Sh X\nsingle_ring = rings.csv\n' > "$tmp/in/space.ini"
bad "a name with a space" "space.ini:2: key 'name'" "$tmp/in/space.ini"
fails "no -o" "give the output directory" "$bin/rheo-pipeline" "$tmp/in/ShX.ini"
fails "--jobs 0" "option --jobs" "$bin/rheo-pipeline" "$tmp/in/ShX.ini" -o "$tmp/bad" --jobs 0
done_testing
