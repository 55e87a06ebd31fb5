#!/bin/sh
# Every example command of the README's Programs and Sweeps sections runs as written (from a
# directory where data/ is the repository's), one after the other, and succeeds.
. "${top_srcdir:-.}/tests/lib.sh"

src=$(cd "$top_srcdir" && pwd)
bindir=$(cd "$bin" && pwd)
mkdir "$tmp/work"
ln -s "$src/data" "$tmp/work/data"
awk '/^## Programs/ { on = 1 } /^## Run times/ { on = 0 }
     on && /^```sh/ { code = 1; next } on && /^```/ { code = 0 } code && NF' "$src/README.md" > "$tmp/examples"
check "the README has examples to run" test "$(wc -l < "$tmp/examples")" -ge 15
while IFS= read -r line; do
  cmd=${line%%#*} # the command, without its comment
  if (cd "$tmp/work" && PATH="$bindir:$PATH" sh -c "$cmd") > "$tmp/out" 2> "$tmp/err"; then
    ok "README: $cmd"
  else
    not_ok "README: $cmd"
    sed 's/^/#   /' "$tmp/err" | tail -3
  fi
done < "$tmp/examples"
# the example table is the toolkit's own output (regenerate it when the defaults change:
# rheo-sweep data/sweeps/wt.ini -o wt && cp wt/summary.tsv data/examples/wt-summary.tsv)
check "data/examples/wt-summary.tsv is what rheo-sweep data/sweeps/wt.ini writes" \
  cmp "$tmp/work/wt/summary.tsv" "$src/data/examples/wt-summary.tsv"
check "the run redone from commands.sh has the bits of the sweep's" \
  h5diff "$tmp/work/p000-r004.h5" "$tmp/work/wt/runs/p000-r004.h5"
done_testing
