# Shared helpers for the shell tests: TAP output, a scratch directory, numeric comparison.
set -eu
LC_ALL=C
export LC_ALL
: "${top_srcdir:=.}" "${top_builddir:=.}"
bin="$top_builddir/src"
data="$top_srcdir/tests/data"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
n=0
failed=0

ok() { n=$((n + 1)); echo "ok $n - $1"; }
not_ok() { n=$((n + 1)); failed=$((failed + 1)); echo "not ok $n - $1"; }
check() { # check NAME COMMAND...: passes when the command succeeds
  name=$1; shift
  if "$@" >/dev/null 2>&1; then ok "$name"; else not_ok "$name"; fi
}
# close NAME GOT WANT REL: |got - want| <= rel * max(1, |want|)
close() {
  if awk -v g="$2" -v w="$3" -v r="$4" 'BEGIN { d = g - w; if (d < 0) d = -d; a = w < 0 ? -w : w;
       exit !(g != "" && d <= r * (a > 1 ? a : 1)) }'; then ok "$1"
  else not_ok "$1"; echo "#   got '$2', want '$3'"; fi
}
# field FILE ROW COLNAME: the value in data row ROW (1-based) of the TSV column named COLNAME
field() {
  awk -F'\t' -v row="$2" -v col="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
       NR == row + 1 { print $c }' "$1"
}
# fails NAME PATTERN COMMAND...: the command fails, prints nothing on stdout and one line on
# stderr matching PATTERN (the project's rule for bad input)
fails() {
  name=$1 pat=$2; shift 2
  if "$@" > "$tmp/out" 2> "$tmp/err"; then not_ok "$name (exit 0)"; return 0; fi
  if [ -s "$tmp/out" ] || [ "$(wc -l < "$tmp/err")" -ne 1 ] || ! grep -q -- "$pat" "$tmp/err"; then
    not_ok "$name"; sed 's/^/#   /' "$tmp/err"; else ok "$name"; fi
}
done_testing() { echo "1..$n"; [ "$failed" -eq 0 ]; }
