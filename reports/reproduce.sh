#!/bin/sh
# The paper's reproduction, as `make reproduce` and `make reproduce-quick` run it:
#   reports/reproduce.sh BINDIR SRCDIR OUTDIR [quick]
# the paper's statistics, the sweeps of data/sweeps (WT, dry, ShIIA, ShIIB, their single-ring assays,
# the viscosity, shape-index (dry and wet), activity, onset and neck trends), their tables and figures, each set's
# targets (data/params/targets.tsv), the mutant example through rheo-pipeline, and one document
# OUTDIR/report.tex (report.pdf with pdflatex). quick: 3 replicates (2 for the trends) of 24 h.
# Progress on stderr; the finished runs are reused.
set -eu
bin=$1 src=$(cd "$2" && pwd) out=$3 quick=${4:-}
t0=$(date +%s)
step() { echo "reproduce: $* ($(( $(date +%s) - t0 )) s)" >&2; }
sweep() { # sweep NAME [REPLICATES]: data/sweeps/NAME.ini into OUT/NAME
  if [ -n "$quick" ]; then
    "$bin/rheo-sweep" "$src/data/sweeps/$1.ini" -o "$out/$1" --replicates "${2:-3}" --set t_end_h=24
  else
    "$bin/rheo-sweep" "$src/data/sweeps/$1.ini" -o "$out/$1"
  fi
}
mkdir -p "$out"
step "the paper's statistics"
"$bin/rheo-report" paper-stats --data "$src/data/paper" --out "$out"
for s in wt dry shiia shiib rings-wt rings-shiia rings-shiib; do step "sweep $s"; sweep $s; done
for s in trend-eta trend-eta-paper trend-p0-dry trend-p0 trend-activity trend-activity-paper trend-onset trend-neck; do
  step "sweep $s"; sweep $s 2
done
step "reports"
"$bin/rheo-report" sweep "$out/wt" --out "$out/wt-report" --data "$src/data/paper" --against "exp WT" --against "sim WT"
"$bin/rheo-report" sweep "$out/dry" --out "$out/dry-report" --data "$src/data/paper" --against "sim eta=0"
"$bin/rheo-report" sweep "$out/shiia" --out "$out/shiia-report" --data "$src/data/paper" --against "exp ShIIA" \
  --against "sim ShIIA"
"$bin/rheo-report" sweep "$out/shiib" --out "$out/shiib-report"
"$bin/rheo-report" groups WT="$out/wt" ShIIA="$out/shiia" ShIIB="$out/shiib" --out "$out/groups" --data "$src/data/paper"
"$bin/rheo-report" targets wt="$out/wt" dry="$out/dry" shiia="$out/shiia" shiib="$out/shiib" \
  --targets "$src/data/params/targets.tsv" --out "$out/targets"
"$bin/rheo-report" rings WT="$out/rings-wt" ShIIA="$out/rings-shiia" ShIIB="$out/rings-shiib" --out "$out/rings"
"$bin/rheo-report" trend "$out/trend-eta" --x eta --out "$out/trends"
"$bin/rheo-report" trend "$out/trend-eta-paper" --x eta --out "$out/trends-paper"
"$bin/rheo-report" trend "$out/trend-p0-dry" --x shape_index --out "$out/trends"
for r in 3:3.9 3.9:4.5; do # the dry tau turns at the rigidity transition
  "$bin/rheo-report" trend "$out/trend-p0-dry" --x shape_index --range $r --out "$out/trends"
done
"$bin/rheo-report" trend "$out/trend-p0" --x shape_index --out "$out/trends-wt"
"$bin/rheo-report" trend "$out/trend-activity" --x mu_a_per_h --inverse --by v_a_um_per_h --out "$out/trends"
"$bin/rheo-report" trend "$out/trend-activity" --x v_a_um_per_h --by mu_a_per_h --out "$out/trends"
"$bin/rheo-report" trend "$out/trend-activity-paper" --x mu_a_per_h --inverse --by v_a_um_per_h \
  --out "$out/trends-paper"
"$bin/rheo-report" trend "$out/trend-activity-paper" --x v_a_um_per_h --by mu_a_per_h --out "$out/trends-paper"
"$bin/rheo-report" trend "$out/trend-onset" --x v_a_um_per_h --log-x --by shape_index --out "$out/trends"
"$bin/rheo-report" trend "$out/trend-neck" --x neck_fillet_um --out "$out/trends"
step "the mutant example (rheo-pipeline)"
if [ -n "$quick" ]; then
  sed "s/^replicates = .*/replicates = 4/; s/^t_end_h = .*/t_end_h = 24/; s|^base = ../../|base = $src/data/|" \
    "$src/data/examples/mutant/ShX.ini" > "$out/ShX-quick.ini"
  for f in rings.csv doubles.csv; do cp "$src/data/examples/mutant/$f" "$out/"; done
  "$bin/rheo-pipeline" "$out/ShX-quick.ini" -o "$out/ShX"
else
  "$bin/rheo-pipeline" "$src/data/examples/mutant/ShX.ini" -o "$out/ShX"
fi
step "the document"
parts="$out/paper-statistics.tex $out/targets/targets.tex $out/wt-report/sweep-vs-paper.tex $out/wt-report/sweep-table.tex"
parts="$parts $out/dry-report/sweep-vs-paper.tex $out/shiia-report/sweep-vs-paper.tex $out/groups/groups.tex"
trends="trend-eta trend-shape_index trend-mu_a_per_h-by-v_a_um_per_h trend-v_a_um_per_h-by-mu_a_per_h"
trends="$trends trend-v_a_um_per_h-by-shape_index trend-neck_fillet_um"
paper="trend-eta trend-mu_a_per_h-by-v_a_um_per_h trend-v_a_um_per_h-by-mu_a_per_h"
for f in $trends trend-shape_index-3-3.9 trend-shape_index-3.9-4.5; do parts="$parts $out/trends/$f.tex"; done
for f in $paper; do parts="$parts $out/trends-paper/$f.tex"; done
parts="$parts $out/trends-wt/trend-shape_index.tex"
for f in wt-report/omega-over-time wt-report/tau-by-mode wt-report/maxwell wt-report/snapshot \
         shiib-report/omega-over-time shiib-report/snapshot rings/v1-bands \
         $(for t in $trends; do echo trends/$t; done) $(for t in $paper; do echo trends-paper/$t; done) \
         trends-wt/trend-shape_index ShX/v1-fit; do
  [ ! -s "$out/$f.png" ] || parts="$parts $out/$f.png"
done
"$bin/rheo-report" document --out "$out/report.tex" --title "liverheo: the paper's double rings, reproduced${quick:+ (quick: few, short runs)}" $parts
step "done: $out/report.tex$( [ -s "$out/report.pdf" ] && echo " and $out/report.pdf")"
