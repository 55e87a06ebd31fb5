#!/bin/sh
# Makes the synthetic mutant ShX of this folder (rerun it to check the files are what it makes):
# rings.csv, single rings of width 10 um whose velocities follow V1 with v_a = 27 um/h and
# mu_a = 0.7 1/h plus Gaussian noise of sd 1.5 um/h (rheo-fit synth, seed 7); doubles.csv, ten
# measured double rings drawn from normal laws (velocity 17 +- 3 um/h, tau 130 +- 28 min,
# elongation 0.50 +- 0.06; awk's srand(11)), ODR and SDR in turn.
set -e
cd "$(dirname "$0")"
rheo=${RHEO_FIT:-rheo-fit}
outer="40 60 80 100 150 200 250"
rms=$(for o in $outer; do awk -v o="$o" 'BEGIN { i = o - 10; printf "%.10g\n", sqrt((i * i + o * o) / 2) }'; done | paste -sd, -)
"$rheo" synth --va 27 --mua 0.7 --radii "$rms" --per-radius 3 --noise 1.5 --seed 7 |
  awk -v outer="$outer" 'BEGIN { n = split(outer, o, " "); print "r_in_um,r_out_um,v_um_per_h" }
    NR > 1 { k = int((NR - 2) / 3) + 1; printf "%d,%d,%.2f\n", o[k] - 10, o[k], $2 }' > rings.csv
awk 'function gauss() { return sqrt(-2 * log(1 - rand())) * cos(6.283185307179586 * rand()) }
  BEGIN { srand(11); print "mode,v_um_per_h,tau_min,elongation"
    for (i = 0; i < 10; i++)
      printf "%s,%.1f,%.0f,%.2f\n", i % 2 ? "SDR" : "ODR", 17 + 3 * gauss(), 130 + 28 * gauss(), 0.50 + 0.06 * gauss() }' > doubles.csv
