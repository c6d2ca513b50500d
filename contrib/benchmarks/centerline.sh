#!/bin/sh
# kessel centerline (issue 19): its cost on the built-in aorta meshed at
# 0.1 cm (127,304 nodes), its branches on a tree of 8 outlets with acute
# side branches, and kessel pipeline on the SimVascular demo aorta
# (parameters/pipeline-demo-aorta.prm, its default start) with VMTK's centreline
# and with none (Kessel's own, computed by the run): the cycle counts and
# the 1D outlet mean pressures of the two. The two pipelines run at once,
# one per core (about 8 minutes).
#
#   sh contrib/benchmarks/centerline.sh [build/kessel]
set -e
kessel=$(realpath "${1:-build/kessel}")
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
work=$(mktemp -d)
cd "$work"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

"$kessel" mesh aorta --edge-size 0.1 --output aorta-mesh > /dev/null
/usr/bin/time -f "wall %e s, peak %M KB" "$kessel" centerline aorta-mesh \
  --output aorta-centerline.vtp 2>&1 | grep -E "^Centreline|^wall"

# A tree of 8 outlets with short acute side branches (exact: trunk pieces
# 1.5 cm, side branches 2 cm of area 0.196 cm^2).
cat > tree.prm <<'EOF'
subsection Built-in model
  set Model           = tree
  set Tree outlets    = 8
  set Length          = 12
  set Radius          = 0.5
  set Daughter radius = 0.25
  set Daughter length = 2
  set Angle           = 30
end
EOF
"$kessel" mesh tree --parameters tree.prm --edge-size 0.07 --output tree-mesh > /dev/null
/usr/bin/time -f "wall %e s, peak %M KB" "$kessel" centerline tree-mesh \
  --output tree-centerline.vtp 2>&1 | grep -E "^Centreline|^  branch|^wall"

sed -e "s|\.\./data/|$source_dir/data/|g" \
    -e "s|^set Output directory.*|set Output directory = vmtk|" \
    "$source_dir/parameters/pipeline-demo-aorta.prm" > vmtk.prm
sed -e "s|^set Output directory.*|set Output directory = kessel|" \
    -e "s|set Centerline file.*|set Centerline file =|" vmtk.prm > kessel.prm
"$kessel" pipeline vmtk.prm > vmtk.log 2>&1 &
"$kessel" pipeline kessel.prm > kessel.log 2>&1
wait
for run in vmtk kessel; do
  echo "== $run centreline"
  grep -E "no Centerline file|^1D model:|Periodic after|periodic after|PERIODIC" "$run.log" | head -8
  grep -E "^  cap_(right_iliac|aorta_2) " "$run.log" | head -2
  cat "$run/report/cycles.csv" 2>/dev/null || true
done
rm -rf "$work"
