#!/bin/sh
# parameters/poiseuille.prm runs as shipped (from another working
# directory: its output directory is relative to the file) and its last
# row of outlets.csv gives the Poiseuille pressure drop 8 mu L Q/(pi R^4) =
# 6.519 dyn/cm^2 within 2 %, with the flows balanced.
set -e
kessel=$1
source_dir=$(dirname "$0")/../..
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cp "$source_dir/parameters/poiseuille.prm" "$work/"
cd /
"$kessel" run "$work/poiseuille.prm" > "$work/log.txt"
tail -1 "$work/poiseuille-results/outlets.csv" | awk -F, '{
  drop = $3 - $5; error = (drop - 6.5190) / 6.5190;
  if (error < -0.02 || error > 0.02) { print "pressure drop " drop " off by " error; exit 1 }
  if ($2 + $4 > 1e-9 || $2 + $4 < -1e-9) { print "flows do not balance: " $2 " " $4; exit 1 }
  print "pressure drop " drop " dyn/cm^2, relative error " error }'
test -f "$work/poiseuille-results/solution.pvd"
