#!/bin/sh
# `kessel mesh` and `kessel network` end to end on the built-in cylinder:
# the mesh directory has what the 3D solver reads (mesh.vtu, one .vtp per
# face, a summary naming wall/inlet/outlet with the exact cap area), the
# generated 0D model runs, and bad input fails with a message; an LPN
# outlet (an svZeroDSolver network FLOW -> vessel (R = 0) -> RCR) merged
# into the 0D model of the built-in bifurcation gives the pressures and
# flows of the same model with that RCR as the outlet condition (within
# 1e-10 relative), and svOneDSolver's model.in is left out with a warning.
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

# An LPN outlet merged into the 0D model.
cat > "$dir/rcr.prm" <<'PRM'
subsection Reduced models
  set Inflow file = pulse.flow
  set Outlet conditions = outlet_left: RCR 500 2e-4 5000; outlet_right: RCR 700 1.5e-4 6000 1000
end
PRM
sed 's|outlet_right: RCR 700 1.5e-4 6000 1000|outlet_right: LPN net.json CAP|' \
  "$dir/rcr.prm" > "$dir/lpn.prm"
awk 'BEGIN { for (k = 0; k <= 20; ++k)
  printf "%.3f %.6f\n", k / 20, 10 + 8 * sin(6.283185307 * k / 20) }' > "$dir/pulse.flow"
cat > "$dir/net.json" <<'JSON'
{"simulation_parameters": {"number_of_cardiac_cycles": 1,
  "number_of_time_pts_per_cardiac_cycle": 11},
 "boundary_conditions": [
  {"bc_name": "CAP", "bc_type": "FLOW", "bc_values": {"Q": [0.0, 0.0], "t": [0.0, 1.0]}},
  {"bc_name": "R1", "bc_type": "RCR",
   "bc_values": {"Rp": 700.0, "C": 1.5e-4, "Rd": 6000.0, "Pd": 1000.0}}],
 "vessels": [{"vessel_id": 7, "vessel_name": "zero",
  "zero_d_element_type": "BloodVessel", "zero_d_element_values": {"R_poiseuille": 0.0},
  "boundary_conditions": {"inlet": "CAP", "outlet": "R1"}}]}
JSON
for m in rcr lpn; do
  "$kessel" network bifurcation --parameters "$dir/$m.prm" --output "$dir/$m" \
    > "$dir/$m.log" 2>&1 || { cat "$dir/$m.log"; fail "kessel network ($m)"; }
  "$kessel" run "$dir/$m/model_0d.json" "$dir/$m.csv" > "$dir/log" 2>&1 ||
    { cat "$dir/log"; fail "the 0D model ($m) does not run"; }
done
grep -q "model.in (svOneDSolver) is not written" "$dir/lpn.log" && [ ! -e "$dir/lpn/model.in" ] ||
  fail "no warning for the svOneDSolver model with an LPN outlet"
python3 - "$dir/rcr.csv" "$dir/lpn.csv" <<'PY' || fail "the merged LPN outlet"
import csv, sys
def by_name(f):
    rows = {}
    for r in csv.DictReader(open(f)):
        rows.setdefault(r["name"], []).append(r)
    return rows
a, b = by_name(sys.argv[1]), by_name(sys.argv[2])
assert "outlet_right:zero" in b, sorted(b)
worst = 0.
for name in a:
    assert len(a[name]) == len(b[name]), name
    for x, y in zip(a[name], b[name]):
        for k in ("pressure_in", "pressure_out", "flow_in", "flow_out"):
            u, v = float(x[k]), float(y[k])
            worst = max(worst, abs(u - v) / max(abs(u), 1.))
assert worst < 1e-10, worst
print("ok: the LPN outlet merged into the 0D model equals the RCR outlet "
      "(largest relative difference %.0e)" % max(worst, 1e-16))
PY
