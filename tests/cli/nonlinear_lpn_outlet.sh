#!/bin/sh
# A nonlinear 0D network at a 3D outlet (`cap: LPN stenosis.json IN`: an
# svZeroDSolver network FLOW -> vessel with a stenosis term S Q|Q| -> RCR),
# on the 3D pipe of parameters/rcr-pipe.prm, one cardiac cycle of 100 steps
# from rest. The linear outlet theory does not cover it: it is coupled
# through its own 0D blocks (coupling::LumpedOutlet) and its periodic state
# is found by shooting (lumped::NetworkShooting).
# - the network's inlet pressure in outlet_states.csv against Kessel's 0D
#   solver running the same network with the 3D cap flow of outlets.csv as
#   its FLOW table at the same steps: within 1e-8 of the range; the 3D cap
#   pressure (the finite-element pressure's mean over the cap) within 1 %
#   of the range of the network's;
# - 2 ranks against 1: outlets.csv within 1e-6;
# - the newest checkpoint removed and the run resumed: outlets.csv within
#   1e-10 (the network's state is in the checkpoint);
# - `kessel periodicity` of the run's outlet_bcs.json: the network's
#   slowest time constant from the Floquet multipliers of its cycle,
#   tau/T = Rd C / T = 0.182 within 1 % (the inlet flow is prescribed, so
#   the vessel's resistances do not enter it);
# - run until periodic with the surrogate-Newton step asked for: the step
#   is refused with the reason and the run stops by the network's
#   asymptotic error.
# usage: nonlinear_lpn_outlet.sh KESSEL
set -u
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
cp "$source_dir/parameters/pipe_inflow.flow" .
cat > stenosis.json <<'JSON'
{"simulation_parameters": {"number_of_cardiac_cycles": 1,
  "number_of_time_pts_per_cardiac_cycle": 101, "steady_initial": false},
 "boundary_conditions": [
  {"bc_name": "IN", "bc_type": "FLOW", "bc_values": {"Q": [0.0, 0.0], "t": [0.0, 1.0]}},
  {"bc_name": "OUT", "bc_type": "RCR",
   "bc_values": {"Rp": 121.0, "C": 1.5e-4, "Rd": 1212.0, "Pd": 0.0}}],
 "vessels": [{"vessel_id": 0, "vessel_name": "stenosis",
  "zero_d_element_type": "BloodVessel",
  "zero_d_element_values": {"R_poiseuille": 20.0, "stenosis_coefficient": 2.0},
  "boundary_conditions": {"inlet": "IN", "outlet": "OUT"}}]}
JSON
sed -e 's/set Number of time steps   = 300/set Number of time steps = 100/' \
    -e 's/    set Fields every = 25/    set Fields every = 0/' \
    -e 's/set Outlet conditions      = outlet: RCR 121 1.5e-4 1212 0/set Outlet conditions = outlet: LPN stenosis.json IN/' \
    -e 's/^  subsection Mesh$/  subsection Checkpoint\n    set Steps between checkpoints = 20\n  end\n\n  subsection Mesh/' \
    "$source_dir/parameters/rcr-pipe.prm" > lpn.prm
grep -q "LPN stenosis.json" lpn.prm && grep -q "Steps between checkpoints" lpn.prm ||
  { echo "could not edit the prm"; exit 1; }
results=rcr-pipe-results
"$kessel" run lpn.prm > run1.log 2>&1 || { tail -20 run1.log; exit 1; }
cp "$results/outlets.csv" np1.csv
cp "$results/outlet_states.csv" states1.csv
cp "$results/outlet_bcs.json" .

# The 0D solver on the same network, driven by the 3D cap flow.
/usr/bin/python3 - <<'PY' || exit 1
import csv, json
rows = list(csv.DictReader(open("np1.csv")))
net = json.load(open("stenosis.json"))
net["boundary_conditions"][0]["bc_values"] = {
    "Q": [float(r["Q_outlet"]) for r in rows],
    "t": [float(r["time"]) for r in rows]}
net["simulation_parameters"]["number_of_time_pts_per_cardiac_cycle"] = len(rows)
net["simulation_parameters"]["absolute_tolerance"] = 1e-10
json.dump(net, open("zerod.json", "w"))
PY
"$kessel" run zerod.json zerod.csv > zerod.log 2>&1 || { fail "the 0D run failed"; tail zerod.log; }
/usr/bin/python3 - <<'PY' || failures=$((failures + 1))
import csv, sys
zerod = [float(r["pressure_in"]) for r in csv.DictReader(open("zerod.csv"))]
states = list(csv.DictReader(open("states1.csv")))
network = [float(r["pressure:IN:stenosis_outlet"]) for r in states]
cap = [float(r["p_outlet"]) for r in csv.DictReader(open("np1.csv"))]
span = max(network) - min(network)
d0 = max(abs(a - b) for a, b in zip(zerod, network)) / span
d3 = max(abs(a - b) for a, b in zip(cap, network)) / span
ok = len(zerod) == len(network) == 101 and d0 < 1e-8 and d3 < 1e-2
print("%s: the network's pressure equals the 0D solver's driven by the 3D "
      "flow within 1e-8 of its range (%.1e); the 3D cap pressure within 1 %% "
      "(%.1e)" % ("ok" if ok else "FAIL", d0, d3))
sys.exit(0 if ok else 1)
PY

# Resume from the checkpoint before the newest.
newest=$(ls "$results"/checkpoint-*.bin | sed 's/.*checkpoint-\([0-9]*\)\.bin/\1/' | sort -n | tail -1)
rm -f "$results/checkpoint-$newest.bin"
"$kessel" run lpn.prm --resume > resume.log 2>&1 || { fail "the resumed run failed"; tail resume.log; }
if grep -q "Resuming from" resume.log &&
   sh "$source_dir/tests/cli/compare_csv.sh" np1.csv "$results/outlets.csv" 1e-10; then
  echo "ok: resumed from $(grep -o 'checkpoint-[0-9]*' resume.log | head -1) (the newest, checkpoint-$newest, removed): outlets.csv within 1e-10"
else
  fail "the resumed run differs"
fi

mpirun -np 2 --oversubscribe "$kessel" run lpn.prm > run2.log 2>&1 || { tail -20 run2.log; exit 1; }
# Values below 1e-4 of their column's largest (the flows at zero inflow)
# compared relative to that floor.
if sh "$source_dir/tests/cli/compare_csv.sh" np1.csv "$results/outlets.csv" 1e-6 1e-4; then
  echo "ok: 2 ranks equal 1 rank within 1e-6"
else
  fail "2 ranks differ from 1"
fi

"$kessel" periodicity np1.csv outlet_bcs.json --output check > periodicity.log 2>&1 ||
  { fail "kessel periodicity failed"; tail periodicity.log; }
awk -F, 'NR == 1 { for (i = 1; i <= NF; ++i) col[$i] = i; next }
  { tau = $col["tau_over_T"] }
  END { ok = tau > 0.182 * 0.99 && tau < 0.182 * 1.01
        printf "%s: kessel periodicity of the nonlinear network: tau/T %s (Rd C / T 0.182)\n", ok ? "ok" : "FAIL", tau
        exit !ok }' check/periodicity.csv || failures=$((failures + 1))
grep -q "nonlinear LPN" periodicity.log || fail "the report does not name the nonlinear network"

sed -e 's/set Number of time steps = 100/set Number of time steps = 100\n  set Run until periodic = true\n  set Maximum number of cardiac cycles = 4\n  set Outlet state acceleration = surrogate-newton/' \
    lpn.prm > periodic.prm
"$kessel" run periodic.prm > periodic.log 2>&1 || { fail "the run until periodic failed"; tail periodic.log; }
grep -q "surrogate-Newton outlet step needs linear outlet networks" periodic.log ||
  fail "no reason given for not taking the surrogate-Newton step"
if grep -q "Periodic after 2 cardiac cycles" periodic.log; then
  echo "ok: until periodic by the nonlinear network's asymptotic error: $(grep -o 'Cycle 2 of.*' periodic.log | cut -c1-80)"
else
  fail "not periodic after 2 cycles: $(grep 'Cycle .* done' periodic.log)"
fi
exit $failures
