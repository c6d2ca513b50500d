#!/bin/sh
# `kessel mesh` and `kessel network` end to end on the built-in cylinder:
# the mesh directory has what the 3D solver reads (mesh.vtu, one .vtp per
# face, a summary naming wall/inlet/outlet with the exact cap area), the
# generated 0D model runs, and bad input fails with a message.
# usage: mesh_and_network.sh KESSEL
set -u
kessel=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

cat > "$dir/p.prm" <<'PRM'
subsection Built-in model
  set Radius = 0.5
  set Length = 2
end
subsection Meshing
  set Elements per circle = 64
end
subsection Reduced models
  set Inflow file = steady.flow
  set Outlet conditions = outlet: RCR 100 1e-4 1000
end
PRM
printf '0 5\n1 5\n' > "$dir/steady.flow"

"$kessel" mesh cylinder --edge-size 0.3 --parameters "$dir/p.prm" \
  --output "$dir/mesh" > "$dir/log" 2>&1 || { cat "$dir/log"; fail "kessel mesh"; }
for f in mesh.vtu mesh_summary.json faces.txt centerline.vtp \
         mesh-surfaces/wall.vtp mesh-surfaces/inlet.vtp mesh-surfaces/outlet.vtp; do
  [ -s "$dir/mesh/$f" ] || fail "kessel mesh did not write $f"
done
# Cap area against pi r^2 = 0.785398 cm^2 (64 edges: 0.16 % small).
python3 - "$dir/mesh/mesh_summary.json" <<'PY' || fail "mesh summary"
import json, math, sys
s = json.load(open(sys.argv[1]))
assert set(s["faces"]) == {"wall", "inlet", "outlet"}, s["faces"].keys()
for cap in ("inlet", "outlet"):
    a = s["faces"][cap]["area"]
    assert abs(a / (math.pi * 0.25) - 1) < 5e-3, (cap, a)
    assert s["faces"][cap]["type"] == "cap"
assert abs(s["volume"] / (math.pi * 0.25 * 2) - 1) < 5e-3, s["volume"]
PY
echo "ok: kessel mesh cylinder"

"$kessel" network cylinder --parameters "$dir/p.prm" --output "$dir/net" \
  > "$dir/log" 2>&1 || { cat "$dir/log"; fail "kessel network"; }
grep -q "inlet inlet, 1 segments" "$dir/log" || { cat "$dir/log"; fail "network summary"; }
"$kessel" run "$dir/net/model_0d.json" "$dir/out.csv" > "$dir/log" 2>&1 \
  || { cat "$dir/log"; fail "the generated 0D model does not run"; }
"$kessel" run "$dir/net/model.in" --output "$dir/run1d" > "$dir/log" 2>&1 \
  || { cat "$dir/log"; fail "the generated 1D model does not run"; }
echo "ok: kessel network cylinder, 0D and 1D models run"

if "$kessel" mesh "$dir/none.vtp" --output "$dir/m2" > "$dir/log" 2>&1; then
  fail "meshing a missing surface succeeded"
fi
grep -q "does not exist" "$dir/log" || { cat "$dir/log"; fail "no message"; }
if "$kessel" network cylinder --parameters "$dir/p.prm" --output "$dir/n2" \
     --caps > "$dir/log" 2>&1; then
  fail "an option without value was accepted"
fi
echo "ok: bad input fails with a message"
