#!/bin/sh
# The reproduction of the paper's statistics. Expected verdicts come from R 4.2.2 computations on
# the printed summaries (see src/DESIGN.md section 5): Student's test gives p = 1.6246e-7 for ShIIA vs
# WT tau (printed 1.6e-7: reproduced) and p = 0.01426 for the simulated ODR vs SDR velocities
# (printed 0.04; even at the printed precision p stays below 0.021: not reproducible);
# sqrt(p(1-p)/n) is 5.18% for 47/93 (printed 5%) and 8.67% for 18/33 (printed 8%).
. "${top_srcdir:-.}/tests/lib.sh"

"$bin/rheo-report" paper-stats --data "$top_srcdir/data/paper" --out "$tmp" 2> "$tmp/err"
check "writes the TSV" test -s "$tmp/paper-statistics.tsv"
# the tally counts the verdicts of the table
n_rep=$(awk -F'\t' 'NR > 1 && $7 == "reproduced"' "$tmp/paper-statistics.tsv" | wc -l)
check "ends with a tally of the verdicts ($n_rep reproduced) and where the files are" \
  sh -c "grep -q ' items:.* $n_rep reproduced' '$tmp/err' && grep -q 'wrote .*paper-statistics.tsv' '$tmp/err'"
check "writes the LaTeX table" grep -q 'end{tabular}' "$tmp/paper-statistics.tex"
check "no temporary files left" sh -c "! ls '$tmp' | grep -q '\.tmp\.'"
verdict() { awk -F'\t' -v id="$1" '$1 == id { print $7 }' "$tmp/paper-statistics.tsv"; }
testused() { awk -F'\t' -v id="$1" '$1 == id { print $6 }' "$tmp/paper-statistics.tsv"; }
check "ShIIA vs WT tau reproduced" test "$(verdict exp_tau_shiia_vs_wt)" = reproduced
check "... by Student's test" test "$(testused exp_tau_shiia_vs_wt)" = student
check "sim ODR vs SDR velocity not reproducible" test "$(verdict sim_vel_odr_vs_sdr)" = "not reproducible from the summaries"
check "47/93 +- 5% reproduced" test "$(verdict exp_wt_odr)" = reproduced
check "18/33 +- 8% not reproduced (8.67%)" test "$(verdict sim_wt_odr)" = "not reproducible from the summaries"
check "exp ODR vs SDR velocity within rounding" test "$(verdict exp_vel_odr_vs_sdr)" = "within rounding"
check "pooled WT tau is 100.1 +- 17.69" grep -q 'exp_wt_tau.*100\.1 +- 17\.69 (n = 23)' "$tmp/paper-statistics.tsv"
check "every reported p-value has a verdict" sh -c "awk -F'\t' 'NR > 1 && \$7 == \"\"' '$tmp/paper-statistics.tsv' | grep -q . && exit 1 || exit 0"
rows=$(awk 'NR > 1' "$tmp/paper-statistics.tsv" | wc -l)
want=$(cat "$top_srcdir"/data/paper/fractions.tsv "$top_srcdir"/data/paper/pooled.tsv \
  "$top_srcdir"/data/paper/tests.tsv "$top_srcdir"/data/paper/fits.tsv | grep -v '^#' | grep -cv '^id\|^condition')
check "one row per reported item ($rows)" test "$rows" -eq "$want"
if "$bin/rheo-report" paper-stats --data "$tmp/none" --out "$tmp/x" 2> "$tmp/err"; then
  not_ok "missing data dir fails"; else check "missing data dir names the file" grep -q 'none/groups.tsv' "$tmp/err"; fi
check "comparisons are labelled by condition and group" \
  grep -q 'p-value, velocity: exp WT ODR vs exp WT SDR' "$tmp/paper-statistics.tsv"
check "... pooled ones by their parts" grep -q 'p-value, tau: exp ShIIA .* vs exp WT (ODR + SDR)' "$tmp/paper-statistics.tsv"
check "... and one without summaries says so" grep -q 'p-value, t_c - t_f (the paper prints no group summaries)' "$tmp/paper-statistics.tsv"
check "fit ids are plain words (WT (Fig. 4) -> fit_wt_fig_4_v_a)" grep -q '^fit_wt_fig_4_v_a	' "$tmp/paper-statistics.tsv"
# a user's own comparison with no reported p: computed, with no verdict on it
cp -r "$top_srcdir/data/paper" "$tmp/mine"
chmod -R u+w "$tmp/mine"
awk -F'\t' -v OFS='\t' '$1 == "exp_tau_shiia_vs_wt" { $1 = "my_tau"; $7 = "-"; print }' "$top_srcdir/data/paper/tests.tsv" >> "$tmp/mine/tests.tsv"
"$bin/rheo-report" paper-stats --data "$tmp/mine" --out "$tmp/mine-out" 2>/dev/null
verdict_in() { awk -F'\t' -v id="$2" '$1 == id { print $7 }' "$1/paper-statistics.tsv"; }
check "reported_p '-': computed, no verdict" test "$(verdict_in "$tmp/mine-out" my_tau)" = "computed (no value reported)"
done_testing
