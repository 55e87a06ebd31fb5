#!/bin/sh
# rheo-report targets on two small hand-made sweep summaries. Expected values: the means and
# shares by hand; Welch's p from scipy 1.10.1 (stats.ttest_ind(equal_var=False)): ODR v 20, 22,
# 24 against SDR 17, 18, 19 gives p = 0.0547867660410764, set b's 25-28 against set a's six
# stable runs 0.000931384045260621; the exact binomial test of 3 of 6 against 1/2 is 1 (the
# distribution is symmetric about 3).
. "${top_srcdir:-.}/tests/lib.sh"

mkdir -p "$tmp/a" "$tmp/b"
printf 'id\tstatus\tmode\tv_mean\ttau_min\ttau_indirect_min\n' > "$tmp/a/summary.tsv"
printf '%s\n' "0 ok ODR 20 80 60" "1 ok ODR 22 90 70" "2 ok ODR 24 100 80" "3 ok SDR 17 70 nan" \
  "4 ok SDR 18 80 nan" "5 ok SDR 19 90 nan" "6 ok oscillating 3 nan nan" "7 failed - nan nan nan" |
  tr ' ' '\t' >> "$tmp/a/summary.tsv"
printf 'id\tstatus\tmode\tv_mean\ttau_min\ttau_indirect_min\n' > "$tmp/b/summary.tsv"
printf '%s\n' "0 ok ODR 25 1 1" "1 ok SDR 26 1 1" "2 ok ODR 27 1 1" "3 ok SDR 28 1 1" |
  tr ' ' '\t' >> "$tmp/b/summary.tsv"
{
  printf '# a comment line\nset\ttarget\tquantity\truns\ttest\tlo\thi\tref_set\tref_runs\tref_quantity\n'
  printf '%s\n' "a|balanced|count|ODR|balanced|-|-|-|stable|-" "a|mostly stable|count|stable|range|0.9|-|-|all|-" \
    "a|ODR faster|v_mean|ODR|above|-|-|-|SDR|-" "a|SDR at 0.8|v_mean|SDR|range|0.8|-|-|ODR|-" \
    "a|indirect|tau_indirect_min|ODR|range|0.75|1.25|-|-|tau_min" "a|tau|tau_min|stable|range|60|110|-|-|-" \
    "b|as a|v_mean|stable|same|-|-|a|stable|-" "b|faster than a|v_mean|stable|above|-|-|a|stable|-" \
    "a|oscillating|count|oscillating|range|0.5|-|-|all|-" "c|not given|v_mean|stable|range|0|1|-|-|-"
} | tr '|' '\t' > "$tmp/targets.tsv"

"$bin/rheo-report" targets a="$tmp/a" b="$tmp/b" --targets "$tmp/targets.tsv" --out "$tmp/res" 2> "$tmp/err"
t="$tmp/res/targets.tsv"
check "writes the TSV and the LaTeX table" test -s "$t" -a -s "$tmp/res/targets.tex"
check "a row per target of the sets given (9)" test "$(awk 'NR > 1' "$t" | wc -l)" -eq 9
check "the tally: 5 met, 4 missed, the row of set c left out" \
  grep -q '5 targets met, 4 missed, 0 without data (1 rows of other sets left out)' "$tmp/err"
close "3 of 6 stable runs ODR" "$(field "$t" 1 value)" 0.5 1e-12
close "... the exact binomial p" "$(field "$t" 1 p)" 1 1e-12
check "... balanced: met" test "$(field "$t" 1 verdict)" = met
close "6 of the 7 finished runs stable (the failed run is not counted)" "$(field "$t" 2 value)" 0.857142857143 1e-9
check "... below 0.9: missed" test "$(field "$t" 2 verdict)" = missed
close "ODR against SDR velocity: Welch p (scipy)" "$(field "$t" 3 p)" 0.0547867660410764 1e-5
check "... faster, but p above 0.05: missed" test "$(field "$t" 3 verdict)" = missed
close "SDR over ODR speed 18 / 22" "$(field "$t" 4 value)" 0.818181818182 1e-9
check "... at least 0.8: met" test "$(field "$t" 4 verdict)" = met
close "tau_indirect over tau, 70 / 90 (NaN left out)" "$(field "$t" 5 value)" 0.777777777778 1e-9
check "... within 25%: met" test "$(field "$t" 5 verdict)" = met
close "the stable runs' mean tau" "$(field "$t" 6 value)" 85 1e-12
check "... in 60-110: met" test "$(field "$t" 6 verdict)" = met
close "set b against set a: Welch p (scipy)" "$(field "$t" 7 p)" 0.000931384045260621 1e-5
check "... not the same: missed" test "$(field "$t" 7 verdict)" = missed
check "... faster: met" test "$(field "$t" 8 verdict)" = met
close "1 of 7 runs oscillating" "$(field "$t" 9 value)" 0.142857142857 1e-9
check "... below half: missed" test "$(field "$t" 9 verdict)" = missed
if command -v pdflatex > /dev/null 2>&1; then
  check "the LaTeX table compiles" sh -c "cd '$tmp/res' && pdflatex -interaction=nonstopmode -halt-on-error targets.tex"
else
  ok "# SKIP pdflatex not installed"
fi

bad() { # bad NAME PATTERN LINE: the targets file with its last row replaced by LINE fails
  { sed '$d' "$tmp/targets.tsv"; echo "$3" | tr '|' '\t'; } > "$tmp/bad.tsv"
  fails "$1" "$2" "$bin/rheo-report" targets a="$tmp/a" b="$tmp/b" --targets "$tmp/bad.tsv" --out "$tmp/bad"
}
bad "an unknown test names the file, line and column" "bad.tsv:12: column 'test'" "a|x|v_mean|ODR|more|-|-|-|SDR|-"
bad "an unknown mode" "bad.tsv:12: column 'runs'" "a|x|v_mean|fast|range|0|1|-|-|-"
bad "a reference set not given" "bad.tsv:12: column 'ref_set': not among the sweeps given" \
  "a|x|v_mean|ODR|same|-|-|c|ODR|-"
bad "a bound that is not a number" "bad.tsv:12: column 'lo'" "a|x|v_mean|ODR|range|low|-|-|-|-"
bad "a comparison with the runs themselves" "column 'ref_runs'" "a|x|v_mean|ODR|same|-|-|-|-|-"
bad "balanced on a mean" "column 'test': balanced takes the quantity count" "a|x|v_mean|ODR|balanced|-|-|-|SDR|-"
bad "a quantity the summaries lack names the summary and the column" "a/summary.tsv.*elong" \
  "a|x|elong|ODR|range|0|1|-|-|-"
check "... and nothing is written" test ! -e "$tmp/bad/targets.tsv"
fails "no sweep is a usage error" "targets needs 1 to" "$bin/rheo-report" targets --targets "$tmp/targets.tsv"
fails "--targets belongs to targets" "belongs to targets" "$bin/rheo-report" groups a="$tmp/a" b="$tmp/b" \
  --targets "$tmp/targets.tsv" --out "$tmp/g"
"$bin/rheo-report" targets a="$tmp/a" --out "$tmp/def" --targets "$top_srcdir/data/params/targets.tsv" 2> "$tmp/err" &&
  check "the shipped targets file parses (no set named a: every row left out)" \
    grep -q ' 0 missed.* left out' "$tmp/err" ||
  not_ok "the shipped targets file parses"

done_testing
