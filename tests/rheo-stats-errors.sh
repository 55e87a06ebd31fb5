#!/bin/sh
# Bad input: one line on stderr naming the file, line and column (or the option), a non-zero
# exit, nothing on stdout.
. "${top_srcdir:-.}/tests/lib.sh"

# expect_fail NAME PATTERN COMMAND...: fails, prints nothing on stdout, one stderr line matching
expect_fail() {
  name=$1 pat=$2; shift 2
  if "$@" > "$tmp/out" 2> "$tmp/err"; then not_ok "$name (exit 0)"; return; fi
  if [ -s "$tmp/out" ]; then not_ok "$name (wrote to stdout)"; return; fi
  if [ "$(wc -l < "$tmp/err")" -ne 1 ]; then not_ok "$name (stderr not one line)"; cat "$tmp/err" | sed 's/^/# /'; return; fi
  if grep -q -- "$pat" "$tmp/err"; then ok "$name"; else not_ok "$name"; sed 's/^/#   /' "$tmp/err"; fi
}

printf 'v,g\n1,A\n2,A\nx,B\n3,B\n' > "$tmp/bad.csv"
expect_fail "non-numeric cell names file:line and column" "bad.csv:4: column 'v'" \
  "$bin/rheo-stats" ttest "$tmp/bad.csv" --value v --by g
printf 'v,g\n1,A\n2,A\nNaN,B\n3,B\n' > "$tmp/nan.csv"
expect_fail "NaN cell" "nan.csv:4: column 'v'" "$bin/rheo-stats" describe "$tmp/nan.csv" --value v
expect_fail "missing column" "no column 'w'" "$bin/rheo-stats" describe "$data/sleep.csv" --value w
printf 'v,g\n1,A\n2,A\n3,B\n' > "$tmp/single.csv"
expect_fail "single-member group" "group 'B' has a single member" \
  "$bin/rheo-stats" ttest "$tmp/single.csv" --value v --by g
expect_fail "unknown group" "no group 'C'" \
  "$bin/rheo-stats" ttest "$data/sleep.csv" --value extra --by group --groups 1,C
printf 'v,g\n' > "$tmp/empty.csv"
expect_fail "empty table" "no data rows" "$bin/rheo-stats" describe "$tmp/empty.csv" --value v
expect_fail "unknown option" "unknown option '--bogus'" "$bin/rheo-stats" describe "$data/sleep.csv" --bogus
expect_fail "unknown command" "unknown command" "$bin/rheo-stats" frobnicate
expect_fail "missing file" "nope.csv" "$bin/rheo-stats" describe "$tmp/nope.csv" --value v
expect_fail "bad summary" "is not MEAN,SD,N" "$bin/rheo-stats" ttest --summary 1,2 3,4,5
expect_fail "bad level" "option --level" "$bin/rheo-stats" fraction 3 10 --level abc
expect_fail "k > n" "larger than n" "$bin/rheo-stats" fraction 11 10
expect_fail "ragged row" "bad2.csv:3" sh -c "printf 'a,b\n1,2\n3\n' > '$tmp/bad2.csv'; '$bin/rheo-stats' describe '$tmp/bad2.csv' --value a"
expect_fail "p out of range" "not a p-value" sh -c "printf 'p\n1.5\n' > '$tmp/p.csv'; '$bin/rheo-stats' adjust '$tmp/p.csv' --p p"
expect_fail "three groups for a t-test" "3 group(s)" "$bin/rheo-stats" ttest "$data/plantgrowth.tsv" --value weight --by group
done_testing
