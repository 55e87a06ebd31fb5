#!/bin/sh
# rheo-fit end to end. References as in tests/test-ringfit.c (R 4.2.2 optim/nls and scipy 1.10.1
# curve_fit on tests/data/v1-noisy.tsv).
. "${top_srcdir:-.}/tests/lib.sh"

"$bin/rheo-fit" v1 "$data/v1-noisy.tsv" --r r --v v --ci wald --band "$tmp/band.tsv" \
  --diagnostics "$tmp/diag.tsv" > "$tmp/fit.tsv"
close "v_a estimate" "$(field "$tmp/fit.tsv" 1 estimate)" 34.54939756807109 1e-8
close "mu_a se" "$(field "$tmp/fit.tsv" 2 se)" 0.016700932877798 1e-7
check "method column says wald" test "$(field "$tmp/fit.tsv" 1 method)" = wald
check "level defaults to 0.8" test "$(field "$tmp/fit.tsv" 1 level)" = 0.8
check "band has r fit low high" test "$(head -1 "$tmp/band.tsv" | cut -f1-4)" = "$(printf 'r\tfit\tlow\thigh')"
check "band has 101 points" test "$(awk 'NR > 1' "$tmp/band.tsv" | wc -l)" -eq 101
check "the band spans the data's radii, 40 to 220 um" \
  test "$(awk 'NR == 2 { a = $1 } END { print a "-" $1 }' "$tmp/band.tsv")" = "40-220"
"$bin/rheo-fit" v1 "$data/v1-noisy.tsv" --r r --v v --band "$tmp/band2.tsv" --band-range 100:200:3 > /dev/null 2>&1
check "--band-range 100:200:3: radii 100, 150, 200" test "$(awk 'NR > 1 { printf "%s ", $1 }' "$tmp/band2.tsv")" = "100 150 200 "
printf 'r\tv\n50\t10\n50\t11\n50\t9\n' > "$tmp/oner.tsv"
fails "a V1 fit at one radius is refused" "every point is at one radius (50 um)" "$bin/rheo-fit" v1 "$tmp/oner.tsv" --r r --v v
fails "a repeated option is an error" "option --v given twice" "$bin/rheo-fit" v1 "$data/v1-noisy.tsv" --r r --v v --v v
close "diagnostics rss" "$(field "$tmp/diag.tsv" 1 rss)" 63.439945432329 1e-9

# the rms radius from R_in, R_out: R_in = 0, R_out = r sqrt(2) gives sqrt((0 + 2 r^2) / 2) = r
awk -F'\t' 'BEGIN { print "r_in,r_out,v" } NR > 1 { printf "0,%.17g,%s\n", $1 * sqrt(2), $2 }' \
  "$data/v1-noisy.tsv" > "$tmp/rings.csv"
"$bin/rheo-fit" v1 "$tmp/rings.csv" --r-in r_in --r-out r_out --v v --ci wald > "$tmp/fit2.tsv" 2>/dev/null
close "--r-in/--r-out use the rms radius" "$(field "$tmp/fit2.tsv" 1 estimate)" 34.54939756807109 1e-6

"$bin/rheo-fit" synth --va 32.9 --mua 0.265 --radii 3000,5000,8000 --per-radius 5 --noise 0.5 --seed 2 > "$tmp/big.tsv"
"$bin/rheo-fit" v1 "$tmp/big.tsv" --r r --v v > "$tmp/fit3.tsv" 2> "$tmp/err3"
check "unidentifiable mu_a is said in words" grep -q "mu_a is not identifiable" "$tmp/err3"
check "... with an unbounded interval" test "$(field "$tmp/fit3.tsv" 2 ci_high)" = inf

"$bin/rheo-fit" synth --va 32.9 --mua 0.265 --radii 40,90,220 --per-radius 2 --noise 1 --seed 4 > "$tmp/s1"
"$bin/rheo-fit" synth --va 32.9 --mua 0.265 --radii 40,90,220 --per-radius 2 --noise 1 --seed 4 > "$tmp/s2"
check "synth: same seed, same bytes" cmp "$tmp/s1" "$tmp/s2"
check "synth: 6 points" test "$(awk 'NR > 1' "$tmp/s1" | wc -l)" -eq 6

printf 'r,v,mode\n100,20,ODR\n120,21,ODR\n140,22,ODR\n100,15,SDR\n120,16,SDR\n140,17,SDR\n' > "$tmp/dr.csv"
"$bin/rheo-fit" v2 "$tmp/dr.csv" --r r --v v --by mode --va 32.9 --mua 0.265 > "$tmp/v2.tsv" 2>/dev/null
check "v2 names B_ODR and B_SDR" test "$(field "$tmp/v2.tsv" 1 param),$(field "$tmp/v2.tsv" 2 param)" = "B_ODR,B_SDR"
check "v2: B_ODR > B_SDR for faster ODR rings" awk -v a="$(field "$tmp/v2.tsv" 1 estimate)" -v b="$(field "$tmp/v2.tsv" 2 estimate)" 'BEGIN { exit !(a > b) }'

# bad input: one line, non-zero exit, nothing on stdout
printf 'r,v\n50,10\n-3,12\n90,15\n120,18\n' > "$tmp/neg.csv"
fails "negative radius names file:line" "neg.csv:3: column 'r'" "$bin/rheo-fit" v1 "$tmp/neg.csv" --r r --v v
printf 'r,v\n50,10\n0,12\n90,15\n120,18\n' > "$tmp/zero.csv"
fails "zero radius" "radius 0 is not > 0" "$bin/rheo-fit" v1 "$tmp/zero.csv" --r r --v v
printf 'r,v\n50,10\n60,nan\n90,15\n' > "$tmp/nan.csv"
fails "NaN velocity" "nan.csv:3: column 'v'" "$bin/rheo-fit" v1 "$tmp/nan.csv" --r r --v v
printf 'r,v\n50,10\n60,12\n' > "$tmp/few.csv"
fails "fewer points than parameters" "needs at least 3" "$bin/rheo-fit" v1 "$tmp/few.csv" --r r --v v
fails "unknown --ci" "unknown method" "$bin/rheo-fit" v1 "$tmp/few.csv" --r r --v v --ci magic
# a joint fit whose single-ring table has its own column names gives the fit of the same table
# under the double-ring table's names
sed '1s/.*/rad\tspeed/' "$data/v1-noisy.tsv" > "$tmp/own.tsv"
"$bin/rheo-fit" v2 "$tmp/dr.csv" --r r --v v --by mode --joint "$data/v1-noisy.tsv" --ci wald > "$tmp/j1.tsv" 2>/dev/null
"$bin/rheo-fit" v2 "$tmp/dr.csv" --r r --v v --by mode --joint "$tmp/own.tsv" --joint-r rad --joint-v speed \
  --ci wald > "$tmp/j2.tsv" 2>/dev/null
check "--joint-r/--joint-v: the same joint fit as with the same names" cmp "$tmp/j1.tsv" "$tmp/j2.tsv"
check "... which fits v_a too" grep -q '^v_a' "$tmp/j2.tsv"
fails "v2 without activity" "either --va" "$bin/rheo-fit" v2 "$tmp/dr.csv" --r r --v v --by mode
check "--help" "$bin/rheo-fit" --help
done_testing
