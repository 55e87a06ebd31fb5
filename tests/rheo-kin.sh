#!/bin/sh
# rheo-kin on simulated runs: the single-ring speed follows V1 (paper Eq. vfinal) within 5%; a
# kernel far wider than the tissue gives the plain average (equal fields at distant points);
# bad input gets a one-line error.
. "${top_srcdir:-.}/tests/lib.sh"

# the single-ring assays run at the Results' activity on the paper's 10 um ring, with cells of
# 100 um^2 (and the stiffness of cells that size): the ring then holds a train one cell wide
results="--set r_in_um=90 --set cell_area_um2=100 --set k_area_per_um2_h=3 --set k_perimeter_per_h=10
  --set shape_index=3.9 --set v_a_um_per_h=32.9 --set mu_a_per_h=0.265"
"$bin/rheo-sim" --quiet $results --set geometry=single --set eta=0 --set polarity_tangential=1 \
  --set t_end_h=20 --set t_out_h=0.2 -o "$tmp/ring.h5"
"$bin/rheo-kin" "$tmp/ring.h5" -o "$tmp/s.tsv" --fields "$tmp/f.tsv" 2> "$tmp/err"
check "single ring: mode column says single" test "$(field "$tmp/s.tsv" 1 mode)" = single
# V1 at the rms radius sqrt((90^2 + 100^2)/2) = 95.13 with v_a 32.9, mu_a 0.265: 20.1048 um/h
close "single ring speed within 5% of V1" "$(field "$tmp/s.tsv" 1 v1)" 20.1048 0.05
check "no T1 in a one-cell train: tau is NaN" test "$(field "$tmp/s.tsv" 1 tau_min)" = NaN
check "... with the reason on stderr" grep -q "no topological change" "$tmp/err"
check "fields: 3 components per default point" test "$(awk 'NR > 1' "$tmp/f.tsv" | wc -l)" -eq 48
check "the default window is the last half" test "$(field "$tmp/s.tsv" 1 from_h)" = 10
# the flow at the rms radius on the y axis: tangential, at the V1 speed, within 5%
"$bin/rheo-kin" "$tmp/ring.h5" --at 0,95.13 --flow "$tmp/v.tsv" > /dev/null 2>&1
check "flow: a header and one row per point" test "$(head -n 1 "$tmp/v.tsv")" = "$(printf 'x\ty\tvx\tvy')" -a "$(wc -l < "$tmp/v.tsv")" -eq 2
close "flow: |vx| at (0, r_rms) within 5% of V1" "$(awk -F'\t' 'NR == 2 { print ($3 < 0 ? -$3 : $3) }' "$tmp/v.tsv")" 20.1048 0.05
check "flow: |vy| there below 5% of V1" awk -F'\t' 'NR == 2 { exit !(($4 < 0 ? -$4 : $4) < 0.05 * 20.1048) }' "$tmp/v.tsv"

# concentric rings (not a double ring, though two): 16 points on each ring's mid-radius, all
# inside the tissue, so every field value is a number
"$bin/rheo-sim" --quiet --set geometry=concentric --set n_rings=2 --set t_end_h=3 -o "$tmp/conc.h5"
"$bin/rheo-kin" "$tmp/conc.h5" --fields "$tmp/cf.tsv" > "$tmp/cs.tsv" 2>/dev/null
check "two concentric rings: 2 x 16 points x 3 components" test "$(awk 'NR > 1' "$tmp/cf.tsv" | wc -l)" -eq 96
check "... every eps_cell_dev and epsdot_r_dev finite" \
  test "$(awk -F'\t' 'NR > 1 && ($4 == "NaN" || $5 == "NaN")' "$tmp/cf.tsv" | wc -l)" -eq 0
check "... and points on both rings" test "$(awk -F'\t' 'NR > 1 { r = sqrt($1 * $1 + $2 * $2); print (r > 120) }' "$tmp/cf.tsv" | sort -u | wc -l)" -eq 2

"$bin/rheo-kin" "$tmp/ring.h5" --write-h5 > /dev/null 2>&1
close "--write-h5 stores the summary in the run file" \
  "$(h5dump -a /analysis/v1 "$tmp/ring.h5" | awk '/\(0\)/ { print $2 }')" "$(field "$tmp/s.tsv" 1 v1)" 1e-5
check "... and the fields (16 points x 3 components, 7 columns)" sh -c "h5dump -H -d /analysis/fields '$tmp/ring.h5' | grep -q '( 48, 7 )'"
# a run file that cannot grow (a file size limit, as on a full disk) is a one-line error, not a
# segfault in HDF5's exit handler
cp "$tmp/ring.h5" "$tmp/full.h5"
rc=0
sh -c "trap '' XFSZ; ulimit -f 1; exec '$bin/rheo-kin' '$tmp/full.h5' --write-h5" > /dev/null 2> "$tmp/ferr" || rc=$?
if [ "$rc" -ne 0 ] && [ "$rc" -lt 128 ] && tail -n 1 "$tmp/ferr" | grep -q "full.h5: cannot write the analysis group"; then
  ok "--write-h5 on a full disk ends with a one-line error"
else
  not_ok "--write-h5 on a full disk ends with a one-line error (exit $rc)"
fi
"$bin/rheo-kin" "$tmp/ring.h5" --sigma 1e6 --cutoff 10 --at 0,95 --at 95,0 --fields "$tmp/g.tsv" > /dev/null 2>&1
a=$(awk -F'\t' 'NR == 2 { print $4 }' "$tmp/g.tsv"); b=$(awk -F'\t' 'NR == 5 { print $4 }' "$tmp/g.tsv")
close "a kernel wider than the tissue is the plain average" "$a" "$b" 1e-9

# the high-throughput single-ring assay: three concentric rings on both sides of
# r_c = v_a / mu_a = 124 um; each ring's speed against V1 at its rms radius (closed form, here),
# and rheo-fit v1 on the per-ring table gives back the v_a = 32.9, mu_a = 0.265 of the run
"$bin/rheo-sim" --quiet $results --set geometry=concentric --set n_rings=3 --set eta=0 --set polarity_tangential=1 \
  --set t_end_h=20 --set t_out_h=0.2 -o "$tmp/conc.h5"
"$bin/rheo-kin" "$tmp/conc.h5" --rings "$tmp/rings.tsv" -o "$tmp/cs.tsv" > /dev/null 2>&1
check "concentric: one row per ring" test "$(awk 'NR > 1' "$tmp/rings.tsv" | wc -l)" -eq 3
check "concentric: mode column says concentric" test "$(field "$tmp/cs.tsv" 1 mode)" = concentric
# two concentric rings do not touch: no double-ring mode (ODR/SDR) for them
"$bin/rheo-sim" --quiet --set geometry=concentric --set n_rings=2 --set t_end_h=2 --set t_relax_h=0.1 -o "$tmp/conc2.h5"
"$bin/rheo-kin" "$tmp/conc2.h5" -o "$tmp/cs2.tsv" > /dev/null 2>&1
check "two concentric rings: no ODR/SDR mode" test "$(field "$tmp/cs2.tsv" 1 mode)" = concentric
for k in 1 2 3; do
  r=$(field "$tmp/rings.tsv" $k r_um)
  v1=$(awk -v r="$r" 'BEGIN { va = 32.9; mu = 0.265; print va * mu * r / sqrt(mu * mu * r * r + va * va) }')
  close "concentric ring $k (r = $r um): speed within 5% of V1 = $v1" "$(field "$tmp/rings.tsv" $k v_um_per_h)" "$v1" 0.05
done
"$bin/rheo-fit" v1 "$tmp/rings.tsv" --r-in r_in_um --r-out r_out_um --v v_um_per_h > "$tmp/fit.tsv" 2>/dev/null
close "rheo-fit v1 on the rings gives back v_a within 5%" "$(field "$tmp/fit.tsv" 1 estimate)" 32.9 0.05
close "... and mu_a within 5% (0.05 x 0.265 absolute)" "$(field "$tmp/fit.tsv" 2 estimate)" 0.265 0.01325
# --frame-links: the rearrangements between frames (test-analysis checks the counting)
"$bin/rheo-kin" "$tmp/conc.h5" --frame-links 1 > "$tmp/cs1.tsv" 2>/dev/null
check "--frame-links 1: n_t1 stays the logged count" test "$(field "$tmp/cs1.tsv" 1 n_t1)" = "$(field "$tmp/cs.tsv" 1 n_t1)"
fails "--frame-links past the window's 51 frames (10-20 h every 0.2 h)" "link changes every 60 frames: the window holds only 51 frames" \
  "$bin/rheo-kin" "$tmp/conc.h5" --frame-links 60
fails "--frame-links 0" "option --frame-links: 0 is not a whole number" "$bin/rheo-kin" "$tmp/conc.h5" --frame-links 0
fails "--frame-links with tracked cells" "--frame-links needs a run file" "$bin/rheo-kin" --cells "$top_srcdir/data/examples/tracked-cells.csv" \
  --links "$top_srcdir/data/examples/tracked-links.csv" --dt-min 10 --um-per-px 1 --m0-um 30 --frame-links 2
fails "--rings with tracked cells" "needs a run file" "$bin/rheo-kin" --cells "$top_srcdir/data/examples/tracked-cells.csv" \
  --links "$top_srcdir/data/examples/tracked-links.csv" --dt-min 10 --um-per-px 1 --m0-um 30 --rings "$tmp/x.tsv"

# tracked cells (data/examples): one exchange losing a link along x and gaining one along y
ex="$top_srcdir/data/examples"
"$bin/rheo-kin" --cells "$ex/tracked-cells.csv" --links "$ex/tracked-links.csv" --dt-min 10 \
  --um-per-px 1 --m0-um 30 --at 200,200 --fields "$tmp/tf.tsv" > "$tmp/ts.tsv" 2>/dev/null
check "tracked cells: the x-to-y exchange gives epsdot_r,xx > 0" \
  awk -F'\t' 'NR == 2 { exit !($3 == "xx" && $5 > 0) }' "$tmp/tf.tsv"
check "tracked cells: one link lost and one gained" test "$(field "$tmp/ts.tsv" 1 n_t1)" = 2
check "tracked cells: no rings, no mode" test "$(field "$tmp/ts.tsv" 1 mode)" = "-"
# an affine shear flow x += g y t (g = 0.5 1/h, frames 1 h apart): the flow's strain rate has
# xy = g/2 exactly (the least-squares gradient of a linear field is exact)
awk -F, 'NR == 1 { print; next } { printf "%s,%s,%.9f,%s\n", $1, $2, $3 + 0.5 * ($4 - 200) * $1, $4 }' \
  "$ex/tracked-cells.csv" > "$tmp/shear.csv"
"$bin/rheo-kin" --cells "$tmp/shear.csv" --links "$ex/tracked-links.csv" --dt-min 60 --um-per-px 1 \
  --m0-um 30 --at 200,200 --fields "$tmp/sf.tsv" > /dev/null 2>&1
close "shear flow: epsdot_total,xy = g/2" "$(awk -F'\t' '$3 == "xy" { print $6 }' "$tmp/sf.tsv")" 0.25 1e-9
printf 'frame,cell,x,y\n0,1,0,0\n0,2,30,0\n' > "$tmp/c.csv"
printf 'frame,cell_a,cell_b\n0,1,2\n0,1,7\n' > "$tmp/l.csv"
fails "a link to an unknown cell names file:line" "l.csv:3: column 'cell_b': link to an unknown cell 7 in frame 0" \
  "$bin/rheo-kin" --cells "$tmp/c.csv" --links "$tmp/l.csv" --dt-min 10 --um-per-px 1 --m0-um 30
printf 'frame,cell,x,y\n1,1,0,0\n0,2,30,0\n' > "$tmp/c2.csv"
fails "frames out of order" "c2.csv:3: column 'frame'" \
  "$bin/rheo-kin" --cells "$tmp/c2.csv" --links "$tmp/l.csv" --dt-min 10 --um-per-px 1 --m0-um 30
printf 'frame,id,x,y\n0,1,0,0\n' > "$tmp/c3.csv"
fails "a missing column" "no column 'cell'" \
  "$bin/rheo-kin" --cells "$tmp/c3.csv" --links "$tmp/l.csv" --dt-min 10 --um-per-px 1 --m0-um 30
fails "tracked cells need every option" "need --cells, --links" "$bin/rheo-kin" --cells "$tmp/c.csv"

fails "missing file: no such file" "nope.h5: No such file or directory" "$bin/rheo-kin" "$tmp/nope.h5"
printf 'not hdf5\n' > "$tmp/bad.h5"
fails "a CSV: not an HDF5 file" "bad.h5: not an HDF5 file" "$bin/rheo-kin" "$tmp/bad.h5"
head -c 4000 "$tmp/ring.h5" > "$tmp/cut.h5"
fails "a truncated run file says so" "cut.h5: a damaged or truncated HDF5 file" "$bin/rheo-kin" "$tmp/cut.h5"
h5copy -i "$tmp/ring.h5" -o "$tmp/part.h5" -s /frames -d /frames
fails "an HDF5 file of something else: not a run file" "part.h5: an HDF5 file, but not a rheo-sim run file" \
  "$bin/rheo-kin" "$tmp/part.h5"
"$bin/rheo-sim" --set geometry=single --set t_end_h=5 --set t_relax_h=0.1 --quiet --kill-at-frame 20 \
  -o "$tmp/killed.h5" 2>/dev/null || true
"$bin/rheo-kin" "$tmp/killed.h5" > /dev/null 2> "$tmp/killed.err" || true
check "an incomplete run: a warning with the hours it holds" \
  grep -q "warning: .*killed.h5 is marked incomplete (the run stopped before t_end_h): it holds 0 to " "$tmp/killed.err"
fails "an empty window" "holds fewer than 2 frames" "$bin/rheo-kin" "$tmp/ring.h5" --from 100
fails "bad --at" "is not X,Y" "$bin/rheo-kin" "$tmp/ring.h5" --at 3
check "--help" "$bin/rheo-kin" --help
done_testing
