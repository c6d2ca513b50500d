#!/bin/sh
# The default demo, parameters/pipeline-aorta.prm (built-in aorta-like
# model, four RCR outlets with tau/T = 2; its mesh coarser), through `kessel pipeline` with
# Initial condition = compare. Asserts (Pfaller et al. 2021; the issue's
# bounds, not exact counts):
# - the 1D-mapped start reaches an asymptotic error <= 1 % in at most 2
#   cycles and the steady start needs more (measured: 1 and 2, with the 1D
#   model's walls 10 times stiffer than Olufsen's, the default for a rigid
#   3D model: see doc/initial.md); 1d+stokes (the mapped velocity made
#   divergence free) and 1d+calibrated (capacitors charged for the 3D
#   steady flow split) in no more cycles than 1d; the zero start at least
#   as many as the
#   steady one, and within 40 % of -(tau/T) ln 0.01 = 9.2 cycles;
# - with the surrogate-Newton outlet step, zero+newton and 1d+newton
#   within 1 % in at most 2 cycles and steady+newton in at most 3 (its
#   first step starts from a cycle off the periodic cycle map), and
#   zero+newton at least twice as fast as zero (measured: 2 against 10);
# - an independent `kessel periodicity` of each run's outlets.csv with its
#   outlet_bcs.json agrees on the first converged cycle;
# - the report (convergence.csv, cycles.csv, stages.csv, summary.md) is
#   complete, and the plots exist when matplotlib is installed.
set -e
kessel=$1
source_dir=$(dirname "$0")/../..
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
# The demo's model on a coarser mesh (1,724 instead of 3,255 nodes), so
# that the suite stays within its time: the same cycle counts as the demo
# (doc/verification.md) in about half the time.
sed -e 's/^  set Edge size           = 0.35$/  set Edge size           = 0.5/' \
    -e 's/^  set Elements per circle = 10$/  set Elements per circle = 8/' \
    "$source_dir/parameters/pipeline-aorta.prm" > "$work/pipeline-aorta.prm"
grep -q "Edge size           = 0.5" "$work/pipeline-aorta.prm" &&
  grep -q "Elements per circle = 8" "$work/pipeline-aorta.prm" ||
  { echo "could not coarsen the demo's mesh"; exit 1; }
cp "$source_dir/parameters/pipe_inflow.flow" "$work/"
"$kessel" pipeline "$work/pipeline-aorta.prm" > "$work/log.txt" 2>&1 ||
  { tail -30 "$work/log.txt"; exit 1; }
results="$work/pipeline-aorta-results"
report="$results/report"
cat "$report/convergence.csv"
for f in cycles.csv stages.csv summary.md; do test -s "$report/$f"; done
awk -F, 'NR > 1 { n[$1] = $2 }
  END {
    if (n["1d"] < 1 || n["1d"] > 2) { print "1d: " n["1d"] " cycles"; exit 1 }
    for (c in n) if (c ~ /^1d\+(stokes|calibrated)$/ && (n[c] < 1 || n[c] > n["1d"])) {
      print c ": " n[c] " cycles, 1d " n["1d"]; exit 1 }
    if (n["steady"] <= n["1d"]) { print "steady not slower than 1d"; exit 1 }
    if (n["zero"] < n["steady"]) { print "zero faster than steady"; exit 1 }
    bound = 2.0 * log(100.)
    if (n["zero"] < 0.6 * bound || n["zero"] > 1.4 * bound) {
      print "zero: " n["zero"] " cycles, -(tau/T) ln 0.01 = " bound; exit 1 }
    for (c in n) if (c ~ /newton/ && (n[c] < 1 || n[c] > (c ~ /steady/ ? 3 : 2))) {
      print c ": " n[c] " cycles"; exit 1 }
    if (2 * n["zero+newton"] > n["zero"]) {
      print "zero+newton " n["zero+newton"] " vs zero " n["zero"]; exit 1 }
    print "ordering and bounds hold: zero " n["zero"] ", steady " n["steady"] \
          ", 1d " n["1d"] ", 1d+stokes " n["1d+stokes"] \
          ", 1d+calibrated " n["1d+calibrated"] \
          ", zero+newton " n["zero+newton"] \
          ", steady+newton " n["steady+newton"] ", 1d+newton " n["1d+newton"] \
          " cycles (-(tau/T) ln 0.01 = " bound ")" }' \
  "$report/convergence.csv"
test "$(awk -F, 'NR > 1' "$report/convergence.csv" | wc -l)" -eq 8 ||
  { echo "compare ran $(awk -F, 'NR > 1' "$report/convergence.csv" | wc -l) starts, not 8"; exit 1; }
for c in $(awk -F, 'NR > 1 { print $1 }' "$report/convergence.csv"); do
  "$kessel" periodicity "$results/$c/outlets.csv" \
    "$results/$c/outlet_bcs.json" --output "$work/check-$c" > /dev/null
  # First cycle with every outlet's asymptotic error <= 1 %, from the
  # independent analysis.
  first=$(awk -F, 'NR > 1 { if ($8 > 0.01) bad[$2] = 1; seen[$2] = 1 }
    END { for (k = 0; k in seen; ++k) if (!(k in bad)) { print k + 1; exit }
          print -1 }' "$work/check-$c/periodicity.csv")
  mine=$(awk -F, -v c="$c" '$1 == c { print $2 }' "$report/convergence.csv")
  if [ "$first" != "$mine" ]; then
    echo "$c: kessel periodicity says $first cycles, the pipeline $mine"
    exit 1
  fi
done
echo "kessel periodicity agrees on every run"
if /usr/bin/python3 -c 'import matplotlib' 2> /dev/null; then
  for f in asymptotic_error.png outlet_pressures.png convergence.png; do
    test -s "$report/$f"
  done
  echo "plots written"
fi
