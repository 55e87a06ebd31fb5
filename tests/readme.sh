#!/bin/sh
# Every example command of the README's Programs and Sweeps sections runs as written (from a
# directory where data/ is the repository's), one after the other, and succeeds. The WT
# ensemble and the mutant pipeline (65 double rings of 48 h, about 9 minutes on 2 cores) and
# the commands that read their output run only with LIVERHEO_SLOW=1 (.ci/run sets it); without
# it they are skipped, and counted as skipped.
. "${top_srcdir:-.}/tests/lib.sh"

src=$(cd "$top_srcdir" && pwd)
bindir=$(cd "$bin" && pwd)
mkdir "$tmp/work"
ln -s "$src/data" "$tmp/work/data"
awk '/^## Programs/ { on = 1 } /^## Run times/ { on = 0 }
     on && /^```sh/ { code = 1; next } on && /^```/ { code = 0 } code && NF' "$src/README.md" > "$tmp/examples"
check "the README has examples to run" test "$(wc -l < "$tmp/examples")" -ge 15
slow=${LIVERHEO_SLOW:-0}
skip() { n=$((n + 1)); echo "ok $n - $1 # SKIP slow: LIVERHEO_SLOW=1 runs it"; }
while IFS= read -r line; do
  cmd=${line%%#*} # the command, without its comment
  case "$cmd" in
  *data/sweeps/wt.ini* | *" wt/"* | *ShX.ini* | *" shx/"*)
    if [ "$slow" != 1 ]; then skip "README: $cmd"; continue; fi ;;
  esac
  if (cd "$tmp/work" && PATH="$bindir:$PATH" sh -c "$cmd") > "$tmp/out" 2> "$tmp/err"; then
    ok "README: $cmd"
  else
    not_ok "README: $cmd"
    sed 's/^/#   /' "$tmp/err" | tail -3
  fi
done < "$tmp/examples"
# the example table is the toolkit's own output (regenerate it when the defaults change:
# rheo-sweep data/sweeps/wt.ini -o wt && cp wt/summary.tsv data/examples/wt-summary.tsv)
if [ "$slow" = 1 ]; then
  check "data/examples/wt-summary.tsv is what rheo-sweep data/sweeps/wt.ini writes" \
    cmp "$tmp/work/wt/summary.tsv" "$src/data/examples/wt-summary.tsv"
  check "the run redone from commands.sh has the bits of the sweep's" \
    h5diff "$tmp/work/p000-r004.h5" "$tmp/work/wt/runs/p000-r004.h5"
else
  skip "data/examples/wt-summary.tsv is what rheo-sweep data/sweeps/wt.ini writes"
  skip "the run redone from commands.sh has the bits of the sweep's"
fi
done_testing
