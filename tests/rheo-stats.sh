#!/bin/sh
# rheo-stats against R 4.2.2 on its sleep and PlantGrowth data sets (values computed once in R:
# t.test, anova(lm()), oneway.test, binom.test, prop.test, p.adjust).
. "${top_srcdir:-.}/tests/lib.sh"

"$bin/rheo-stats" describe "$data/sleep.csv" --value extra --by group > "$tmp/d"
close "describe mean group 1" "$(field "$tmp/d" 1 mean)" 0.75 1e-9
close "describe sd group 1" "$(field "$tmp/d" 1 sd)" 1.78900965775916 1e-9
close "describe sem group 1" "$(field "$tmp/d" 1 sem)" 0.565734527455728 1e-9
close "describe median group 1" "$(field "$tmp/d" 1 median)" 0.35 1e-9
close "describe n group 2" "$(field "$tmp/d" 2 n)" 10 0

"$bin/rheo-stats" ttest "$data/sleep.csv" --value extra --by group > "$tmp/t"
check "default test is welch" test "$(field "$tmp/t" 1 test)" = welch
close "welch p" "$(field "$tmp/t" 1 p)" 0.0793941401873582 1e-9
close "welch df" "$(field "$tmp/t" 1 df)" 17.7764735161785 1e-9
close "welch ci_low" "$(field "$tmp/t" 1 ci_low)" -3.36548323071171 1e-9
"$bin/rheo-stats" ttest "$data/sleep.csv" --value extra --by group --student > "$tmp/t"
close "student p" "$(field "$tmp/t" 1 p)" 0.0791867142159382 1e-9
"$bin/rheo-stats" ttest "$data/sleep.csv" --value extra --by group --paired > "$tmp/t"
close "paired p" "$(field "$tmp/t" 1 p)" 0.00283289019738427 1e-9
"$bin/rheo-stats" ttest "$data/sleep.csv" --value extra --by group --groups 2,1 > "$tmp/t"
close "--groups orders the difference" "$(field "$tmp/t" 1 diff)" 1.58 1e-9

# src/DESIGN.md section 5: ShIIA tau 149+-38 (46) vs WT 100.1+-17.7 (23), Student: t = 5.85, df = 67, p = 1.6e-7
"$bin/rheo-stats" ttest --summary 149,38,46 100.1,17.7,23 --student > "$tmp/t"
close "summary student t" "$(field "$tmp/t" 1 t)" 5.84633282674 1e-9
close "summary student p" "$(field "$tmp/t" 1 p)" 1.63775911852e-07 1e-9
check "p printed with >= 6 significant digits" grep -Eq '1\.637759[0-9]*e-07' "$tmp/t"

"$bin/rheo-stats" anova "$data/plantgrowth.tsv" --value weight --by group > "$tmp/a"
close "anova F" "$(field "$tmp/a" 1 F)" 4.84608786238014 1e-9
close "anova p" "$(field "$tmp/a" 1 p)" 0.0159099583256229 1e-9
"$bin/rheo-stats" anova "$data/plantgrowth.tsv" --value weight --by group --welch > "$tmp/a"
check "welch anova named" test "$(field "$tmp/a" 1 test)" = welch-anova
close "welch anova p" "$(field "$tmp/a" 1 p)" 0.01739282149017 1e-9

"$bin/rheo-stats" fraction 47 93 > "$tmp/f"
close "47/93 sd" "$(field "$tmp/f" 1 sd)" 0.05184458733 1e-8
close "47/93 wilson low" "$(field "$tmp/f" 1 wilson_low)" 0.405585095721904 1e-9
close "47/93 cp high" "$(field "$tmp/f" 1 cp_high)" 0.610714536922649 1e-9
"$bin/rheo-stats" fraction 18 33 > "$tmp/f"
close "18/33 sd" "$(field "$tmp/f" 1 sd)" 0.0866784172 1e-8
close "18/33 binomial p" "$(field "$tmp/f" 1 p_binom)" 0.728332480881364 1e-9

"$bin/rheo-stats" pool 98,19,11 102,17,12 > "$tmp/p"
close "pool mean" "$(field "$tmp/p" 1 mean)" 100.086956521739 1e-10
close "pool sd" "$(field "$tmp/p" 1 sd)" 17.685158244539 1e-10

printf 'name,p\na,0.01\nb,0.04\nc,0.03\nd,0.005\n' > "$tmp/p.csv"
"$bin/rheo-stats" adjust "$tmp/p.csv" --p p --method bh > "$tmp/adj"
# R: p.adjust(c(0.01, 0.04, 0.03, 0.005), "BH") = 0.02 0.04 0.04 0.02
close "bh adjusted" "$(field "$tmp/adj" 2 p_bh)" 0.04 1e-12
close "bh adjusted first" "$(field "$tmp/adj" 1 p_bh)" 0.02 1e-12
"$bin/rheo-stats" adjust "$tmp/p.csv" --p p > "$tmp/adj"
close "holm is the default" "$(field "$tmp/adj" 4 p_holm)" 0.02 1e-12

"$bin/rheo-stats" bootstrap "$data/sleep.csv" --value extra --by group --groups 2,1 --stat diff \
  --method bca --reps 2000 --seed 11 > "$tmp/b1"
"$bin/rheo-stats" bootstrap "$data/sleep.csv" --value extra --by group --groups 2,1 --stat diff \
  --method bca --reps 2000 --seed 11 > "$tmp/b2"
check "bootstrap: same seed, same bytes" cmp "$tmp/b1" "$tmp/b2"
close "bootstrap diff estimate" "$(field "$tmp/b1" 1 estimate)" 1.58 1e-12
check "bootstrap echoes seed and reps" test "$(field "$tmp/b1" 1 seed),$(field "$tmp/b1" 1 reps)" = "11,2000"
# several grouping columns and row filters (counts and means by hand from the rows)
printf 'cond\tmode\tv\nWT\tODR\t1\nWT\tODR\t3\nWT\tSDR\t5\nShX\tODR\t7\nShX\tSDR\t9\nShX\tSDR\t11\n' > "$tmp/two.tsv"
"$bin/rheo-stats" describe "$tmp/two.tsv" --value v --by cond,mode > "$tmp/d2"
check "--by cond,mode: four groups" test "$(awk 'NR > 1' "$tmp/d2" | cut -f1 | tr '\n' ' ')" = "WT/ODR WT/SDR ShX/ODR ShX/SDR "
close "--by cond,mode: WT/ODR mean (1 + 3) / 2" "$(field "$tmp/d2" 1 mean)" 2 1e-15
close "--by cond,mode: ShX/SDR mean (9 + 11) / 2" "$(field "$tmp/d2" 4 mean)" 10 1e-15
"$bin/rheo-stats" describe "$tmp/two.tsv" --value v --where mode=SDR --by cond > "$tmp/d3"
check "--where mode=SDR --by cond: WT's one SDR row, ShX's two" test "$(field "$tmp/d3" 1 n),$(field "$tmp/d3" 2 n)" = "1,2"
"$bin/rheo-stats" describe "$tmp/two.tsv" --value v --where mode=SDR --where cond=ShX > "$tmp/d4"
close "two --where filters must both hold: mean 10" "$(field "$tmp/d4" 1 mean)" 10 1e-15
"$bin/rheo-stats" fraction 6 20 11 20 > "$tmp/f2"
close "fraction K1 N1 K2 N2: the difference" "$(field "$tmp/f2" 1 diff)" -0.25 1e-15
# Fisher's exact p of 6/20 vs 11/20 in exact rational arithmetic (Python fractions): 299797/1496835
close "fraction K1 N1 K2 N2: Fisher's exact p" "$(field "$tmp/f2" 1 p_fisher)" 0.20028727281230063 1e-10
# fractions counted in a table: of the rows with a mode (a failed run's '-' is none)
printf 'cond\tmode\nWT\tODR\nWT\tSDR\nWT\tODR\nWT\t-\nShX\tSDR\nShX\tODR\n' > "$tmp/modes.tsv"
"$bin/rheo-stats" fraction "$tmp/modes.tsv" --value mode --count ODR --by cond > "$tmp/fr"
check "fraction FILE --count ODR --by cond: WT 2 of 3 (the '-' row left out), ShX 1 of 2" \
  test "$(field "$tmp/fr" 1 k)/$(field "$tmp/fr" 1 n),$(field "$tmp/fr" 2 k)/$(field "$tmp/fr" 2 n)" = "2/3,1/2"
"$bin/rheo-stats" fraction 2 3 > "$tmp/fr1"
close "... with the Wilson interval of fraction 2 3" "$(field "$tmp/fr" 1 wilson_low)" "$(field "$tmp/fr1" 1 wilson_low)" 1e-15
check "--help exits 0" "$bin/rheo-stats" --help
check "--version exits 0" "$bin/rheo-stats" --version
done_testing
