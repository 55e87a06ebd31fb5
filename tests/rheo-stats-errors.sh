#!/bin/sh
# Bad input: one line on stderr naming the file, line and column (or the option), a non-zero
# exit, nothing on stdout.
. "${top_srcdir:-.}/tests/lib.sh"


printf 'v,g\n1,A\n2,A\nx,B\n3,B\n' > "$tmp/bad.csv"
fails "non-numeric cell names file:line and column" "bad.csv:4: column 'v'" \
  "$bin/rheo-stats" ttest "$tmp/bad.csv" --value v --by g
printf 'v,g\n1,A\n2,A\nNaN,B\n3,B\n' > "$tmp/nan.csv"
check "a NaN value is left out: n of group B is 1" \
  test "$("$bin/rheo-stats" describe "$tmp/nan.csv" --value v --by g 2>/dev/null | awk '$1 == "B" { print $2 }')" = 1
check "a NaN value left out is said on stderr with its line" \
  sh -c "'$bin/rheo-stats' describe '$tmp/nan.csv' --value v 2>&1 >/dev/null | grep -q 'missing v (NaN or NA) left out, the first at line 4'"
fails "missing column" "no column 'w'" "$bin/rheo-stats" describe "$data/sleep.csv" --value w
printf 'v,g\n1,A\n2,A\n3,B\n' > "$tmp/single.csv"
fails "single-member group" "group 'B' has a single member" \
  "$bin/rheo-stats" ttest "$tmp/single.csv" --value v --by g
fails "unknown group" "no group 'C'" \
  "$bin/rheo-stats" ttest "$data/sleep.csv" --value extra --by group --groups 1,C
printf 'v,g\n' > "$tmp/empty.csv"
fails "empty table" "no data rows" "$bin/rheo-stats" describe "$tmp/empty.csv" --value v
fails "unknown option" "unknown option '--bogus'" "$bin/rheo-stats" describe "$data/sleep.csv" --bogus
fails "unknown command" "unknown command" "$bin/rheo-stats" frobnicate
fails "missing file" "nope.csv" "$bin/rheo-stats" describe "$tmp/nope.csv" --value v
fails "bad summary" "is not MEAN,SD,N" "$bin/rheo-stats" ttest --summary 1,2 3,4,5
fails "bad level" "option --level" "$bin/rheo-stats" fraction 3 10 --level abc
fails "k > n" "larger than n" "$bin/rheo-stats" fraction 11 10
fails "ragged row" "bad2.csv:3" sh -c "printf 'a,b\n1,2\n3\n' > '$tmp/bad2.csv'; '$bin/rheo-stats' describe '$tmp/bad2.csv' --value a"
fails "p out of range" "not a p-value" sh -c "printf 'p\n1.5\n' > '$tmp/p.csv'; '$bin/rheo-stats' adjust '$tmp/p.csv' --p p"
fails "three groups for a t-test" "3 group(s)" "$bin/rheo-stats" ttest "$data/plantgrowth.tsv" --value weight --by group
fails "a repeated single-valued option is an error" "option --by given twice" \
  "$bin/rheo-stats" describe "$data/sleep.csv" --value extra --by group --by ID
fails "rheo-sim: a repeated --seed is an error" "option --seed given twice" "$bin/rheo-sim" --seed 1 --seed 2 -o "$tmp/x.h5"
fails "rheo-sim: a repeated -o is an error" "option --output given twice" "$bin/rheo-sim" -o "$tmp/x.h5" -o "$tmp/y.h5"
fails "rheo-kin: a repeated --from is an error" "option --from given twice" "$bin/rheo-kin" "$tmp/x.h5" --from 1 --from 2
fails "--where on an unknown column names the columns" "no column 'nope'" \
  "$bin/rheo-stats" describe "$data/sleep.csv" --value extra --where nope=1
fails "--where no row matches" "no row has group=7" \
  "$bin/rheo-stats" describe "$data/sleep.csv" --value extra --where group=7
fails "--where without =" "is not COL=VALUE" "$bin/rheo-stats" describe "$data/sleep.csv" --value extra --where group
fails "fraction with three numbers" "K1 N1 K2 N2" "$bin/rheo-stats" fraction 1 2 3
# exit status: 1 bad data, 2 a usage error, 3 an unreadable file (README, --help)
status() { # status NAME WANT COMMAND...
  name=$1 want=$2; shift 2
  set +e; "$@" >/dev/null 2>&1; got=$?; set -e
  if [ "$got" -eq "$want" ]; then ok "$name"; else not_ok "$name (exit $got, want $want)"; fi
}
status "a missing FILE is a usage error" 2 "$bin/rheo-stats" ttest
status "a malformed K is a usage error" 2 "$bin/rheo-stats" fraction a 10
status "a malformed summary is a usage error" 2 "$bin/rheo-stats" ttest --summary 1,2 3,4,5
status "an unknown --stat is a usage error" 2 "$bin/rheo-stats" bootstrap "$data/sleep.csv" --value extra --stat mode
status "a missing --value is a usage error" 2 "$bin/rheo-stats" describe "$data/sleep.csv"
status "k > n is bad data" 1 "$bin/rheo-stats" fraction 11 10
status "a non-numeric cell is bad data" 1 "$bin/rheo-stats" ttest "$tmp/bad.csv" --value v --by g
status "a missing file is an I/O error" 3 "$bin/rheo-stats" describe "$tmp/nope.csv" --value v
status "rheo-fit without FILE is a usage error" 2 "$bin/rheo-fit" v1
# the README's promise: 1 bad data, 2 usage, 3 files, for the table reader's errors too
printf 'a,b\n1,2\n3\n' > "$tmp/ragged.csv"
: > "$tmp/empty.csv"
status "a row with the wrong number of fields is bad data" 1 "$bin/rheo-stats" describe "$tmp/ragged.csv" --value a
status "an empty file is bad data" 1 "$bin/rheo-stats" describe "$tmp/empty.csv" --value a
status "rheo-fit: a ragged table is bad data" 1 "$bin/rheo-fit" v1 "$tmp/ragged.csv" --r a --v b
status "rheo-fit: a missing table is a file error" 3 "$bin/rheo-fit" v1 "$tmp/nope.csv" --r a --v b
status "rheo-fit: a missing --v is a usage error" 2 "$bin/rheo-fit" v1 "$data/v1-noisy.tsv" --r r
status "rheo-fit: --r with --r-in is a usage error" 2 "$bin/rheo-fit" v1 "$data/v1-noisy.tsv" --r r --r-in r --r-out r --v v
status "rheo-kin: a missing run file is a file error" 3 "$bin/rheo-kin" "$tmp/nope.h5"
status "rheo-kin: a CSV is bad data" 1 "$bin/rheo-kin" "$tmp/ragged.csv"
status "rheo-sim: a bad --set value is bad data" 1 "$bin/rheo-sim" --set eta=-1 -o "$tmp/x.h5"
status "rheo-sim: no -o is a usage error" 2 "$bin/rheo-sim"
status "rheo-sweep: a bad sweep file is bad data" 1 "$bin/rheo-sweep" "$tmp/ragged.csv" -o "$tmp/sw"
status "rheo-sweep: a missing sweep file is a file error" 3 "$bin/rheo-sweep" "$tmp/nope.ini" -o "$tmp/sw"
done_testing
