#!/bin/sh
# A 3D model inside a closed-loop circulation (Navier-Stokes / Closed loop):
# svZeroDSolver's decomposed four-chamber heart with its aorta replaced by
# the 3D model (contrib/closed_loop_network.py, converted to CGS), every
# cap a face of the one 0D network, coupled implicitly (rank-k dP/dQ).
# On the 3D pipe of parameters/rcr-pipe.prm, one cycle from rest:
# - the network's state (every unknown) against Kessel's 0D solver running
#   the same network with the 3D cap flows as its coupling blocks' tables:
#   within 1e-8 of each unknown's range (the coupling, its signs and the
#   network's own substeps, exact);
# - the whole loop against the same loop with a 0D pipe (Poiseuille R,
#   L = rho l / A) in the 3D model's place: LV and aortic pressures within
#   2 % of their range (the 3D pipe's losses differ a little);
# - the loop's blood volume (chambers, aortic and systemic capacitors)
#   constant within 1e-8 of the total, as a rigid 3D model demands;
# - a resumed run (the newest checkpoint removed) within 1e-10, 2 ranks
#   within 1e-6 of 1;
# - run until periodic by the loop's limit cycle (the 3D model's 0D
#   stand-in fitted after each cycle, its loop shot): without the
#   surrogate-Newton step it is periodic after some cycles; with it in at
#   most 3 and fewer; the two last cycles agree within 2 % (each within 1 %
#   of the limit cycle); the loop's volume kept within 1e-8 through the
#   step;
# - a network that closes the outlet alone (the inlet keeps its inflow)
#   equals the LPN outlet of the same network within 1e-10;
# - parameters/closed-loop-aorta.prm (the built-in aorta, four outlets) on
#   2 ranks: periodic in at most 3 cycles, the loop's volume constant within
#   1e-8 of the total through the surrogate-Newton step;
# - a closed loop with a 1d start, a coupled face that is not a cap, a
#   block the network lacks, a network whose Newton fails (retried in
#   substeps first), an inflow File for a closed inlet, a run until
#   periodic by the loop whose inlet keeps an inflow File, and `kessel
#   pipeline` of a closed loop are refused with the reason.
# usage: closed_loop.sh KESSEL
set -u
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

/usr/bin/python3 "$source_dir/contrib/closed_loop_network.py" pipe.json outlet:1 --points 1001 ||
  { echo "could not make the network"; exit 1; }
# Newton to 1e-10 mmHg in every 0D step (the file's 1e-8 mmHg would limit
# the comparison with the driven 0D run below to 1e-8 of the ranges).
/usr/bin/python3 - <<'PY'
import json
net = json.load(open("pipe.json"))
net["simulation_parameters"]["absolute_tolerance"] = 1e-10 * 1333.22
json.dump(net, open("pipe.json", "w"), indent=1)
PY
cat > pipe.prm <<'EOF'
set Model            = navier-stokes
set Output directory = results

subsection Built-in model
  set Model  = cylinder
  set Radius = 1
  set Length = 10
end

subsection Meshing
  set Edge size           = 0.4
  set Elements per circle = 16
end

subsection Navier-Stokes
  set Density                = 1.06
  set Viscosity              = 0.04
  set Time step              = 0.010169
  set Number of time steps   = 100
  set Backflow stabilization = 0.2

  subsection Closed loop
    set Network file  = pipe.json
    set Coupled faces = inlet: heart; outlet: outlet
  end

  subsection Checkpoint
    set Steps between checkpoints = 20
  end

  subsection Mesh
    set Source = cylinder
  end

  subsection Nonlinear solver
    set Relative residual tolerance = 1e-4
  end
end
EOF
"$kessel" run pipe.prm > run1.log 2>&1 || { tail -20 run1.log; exit 1; }
cp results/outlets.csv np1.csv
cp results/outlet_states.csv states1.csv

cat > volume.py <<'PY'
import csv, json, sys
# The loop's blood volume: chamber volumes, the aortic capacitor and each
# outlet's systemic capacitor (the pulmonary RC passes its flow through).
net = json.load(open(sys.argv[1]))
vessels = {v["vessel_name"]: v["zero_d_element_values"] for v in net["vessels"]}
outlets = [b["name"] for b in net["external_solver_coupling_blocks"]
           if b["location"] == "inlet"]
def volume(r):
    v = sum(float(r["Vc:" + c["name"]]) for c in net["chambers"])
    v += vessels["aortic_cap"]["C"] * float(r["pressure:AV:aortic_cap"])
    for o in outlets:
        rp = vessels[o + "_Rp"]
        v += rp["C"] * (float(r["pressure:%s:%s_Rp" % (o, o)]) -
                        rp["R_poiseuille"] * float(r["flow:%s:%s_Rp" % (o, o)]))
    return v
rows = list(csv.DictReader(open(sys.argv[2])))
# The file's start (chamber volumes, pressures zero) is not consistent:
# the capacitors take their pressures in the first step.
v = [volume(r) for r in rows[1:]]
drift = max(abs(x - v[0]) for x in v) / v[0]
ok = drift <= 1e-8
print("%s: the loop's volume %.6g cm^3 constant within 1e-8 of the total over %d "
      "samples (%.1e)" % ("ok" if ok else "FAIL", v[0], len(v), drift))
sys.exit(0 if ok else 1)
PY
/usr/bin/python3 volume.py pipe.json states1.csv || failures=$((failures + 1))

/usr/bin/python3 - "$kessel" <<'PY' || failures=$((failures + 1))
import csv, json, math, subprocess, sys
kessel = sys.argv[1]
net = json.load(open("pipe.json"))
rows = list(csv.DictReader(open("np1.csv")))
states = list(csv.DictReader(open("states1.csv")))
t = [float(r["time"]) for r in rows]
def run(model, name):
    model["simulation_parameters"].update(
        {"output_variable_based": True, "output_all_cycles": True,
         "number_of_cardiac_cycles": 1})
    json.dump(model, open(name + ".json", "w"))
    subprocess.run([kessel, "run", name + ".json", name + ".csv"], check=True,
                   stdout=subprocess.DEVNULL)
    values = {}
    for r in csv.DictReader(open(name + ".csv")):
        values.setdefault(r["name"], []).append(float(r["y"]))
    return values
def worst(values, names):
    step = (len(values["Vc:LV"]) - 1) // (len(states) - 1)
    result = (0., "")
    for name in names:
        z = values[name][::step]
        s = [float(r[name]) for r in states]
        span = max(max(z) - min(z), 1e-300)
        result = max(result, (max(abs(a - b) for a, b in zip(z, s)) / span, name))
    return result
# The network driven by the 3D cap flows (heart: the inflow, -Q_inlet).
driven = json.loads(json.dumps(net))
for b in driven["external_solver_coupling_blocks"]:
    cap = {"heart": "inlet", "outlet": "outlet"}[b["name"]]
    sign = -1. if b["location"] == "outlet" else 1.
    b["values"] = {"t": t, "Q": [sign * float(r["Q_" + cap]) for r in rows]}
d, name = worst(run(driven, "driven"), [n for n in states[0] if n != "time"])
ok = len(states) == 101 and d <= 1e-8
print("%s: the network equals the 0D solver driven by the 3D cap flows within "
      "1e-8 of each unknown's range (%.1e, %s)" % ("ok" if ok else "FAIL", d, name))
# The loop with a 0D pipe in the 3D model's place.
mu, rho, radius, length = 0.04, 1.06, 1., 10.
mono = json.loads(json.dumps(net))
del mono["external_solver_coupling_blocks"]
mono["vessels"].append({"vessel_name": "pipe", "vessel_id": 99, "vessel_length": length,
    "zero_d_element_type": "BloodVessel", "zero_d_element_values": {
        "R_poiseuille": 8 * mu * length / (math.pi * radius ** 4),
        "L": rho * length / (math.pi * radius ** 2)}})
mono["junctions"] += [
    {"junction_name": "J_in", "junction_type": "NORMAL_JUNCTION",
     "inlet_blocks": ["aortic_cap"], "outlet_blocks": ["pipe"]},
    {"junction_name": "J_out", "junction_type": "NORMAL_JUNCTION",
     "inlet_blocks": ["pipe"], "outlet_blocks": ["outlet_Rp"]}]
d0, name0 = worst(run(mono, "monolithic"), ["pressure:LV:AV", "pressure:AV:aortic_cap"])
ok0 = d0 <= 0.02
print("%s: the loop with a 0D pipe in the 3D model's place: LV and aortic pressures "
      "within 2 %% of their range (%.1e, %s)" % ("ok" if ok0 else "FAIL", d0, name0))
sys.exit(0 if ok and ok0 else 1)
PY

# Resume from the checkpoint before the newest.
newest=$(ls results/checkpoint-*.bin | sed 's/.*checkpoint-\([0-9]*\)\.bin/\1/' | sort -n | tail -1)
rm -f "results/checkpoint-$newest.bin"
"$kessel" run pipe.prm --resume > resume.log 2>&1 || { fail "the resumed run failed"; tail resume.log; }
if grep -q "Resuming from" resume.log &&
   sh "$source_dir/tests/cli/compare_csv.sh" np1.csv results/outlets.csv 1e-10 &&
   sh "$source_dir/tests/cli/compare_csv.sh" states1.csv results/outlet_states.csv 1e-10; then
  echo "ok: resumed (checkpoint-$newest removed): outlets.csv and the network's states within 1e-10"
else
  fail "the resumed run differs"
fi

mpirun -np 2 --oversubscribe "$kessel" run pipe.prm > run2.log 2>&1 || { tail -20 run2.log; exit 1; }
if sh "$source_dir/tests/cli/compare_csv.sh" np1.csv results/outlets.csv 1e-6 1e-4 &&
   sh "$source_dir/tests/cli/compare_csv.sh" states1.csv results/outlet_states.csv 1e-6 1e-4; then
  echo "ok: 2 ranks equal 1 rank within 1e-6"
else
  fail "2 ranks differ from 1"
fi

# Until periodic by the loop's limit cycle, without and with the
# surrogate-Newton step.
cycles() { sed -n 's/^Periodic after \([0-9]*\) cardiac cycles (closed loop.*/\1/p' "$1"; }
for step in none surrogate-newton; do
  sed -e "s/set Number of time steps   = 100/set Run until periodic = true\n  set Maximum number of cardiac cycles = 8\n  set Outlet state acceleration = $step/" \
      -e "s/set Output directory = results/set Output directory = $step/" \
      -e '/subsection Checkpoint/,/end/d' pipe.prm > $step.prm
  "$kessel" run $step.prm > $step.log 2>&1 || { fail "the run until periodic ($step) failed"; tail $step.log; }
done
plain=$(cycles none.log) fast=$(cycles surrogate-newton.log)
if [ -n "$plain" ] && [ -n "$fast" ] && [ "$fast" -le 3 ] && [ "$fast" -lt "$plain" ]; then
  echo "ok: periodic by the loop's limit cycle after $plain cycles, with the surrogate-Newton step after $fast (<= 3)"
else
  fail "periodic after '$plain' cycles, with the surrogate-Newton step after '$fast'"
fi
grep -q "^cycle,distance,chamber_distance,flow_cyclic_error" surrogate-newton/closed_loop_periodicity.csv ||
  fail "no closed_loop_periodicity.csv"
/usr/bin/python3 volume.py pipe.json surrogate-newton/outlet_states.csv ||
  failures=$((failures + 1))
/usr/bin/python3 - "$plain" "$fast" <<'PY' || failures=$((failures + 1))
import csv, sys
plain, fast = int(sys.argv[1]), int(sys.argv[2])
def last_cycle(name, n):
    rows = list(csv.DictReader(open(name + "/outlet_states.csv")))
    end = rows[-1]["time"]
    return [r for r in rows if float(r["time"]) >= float(end) - 1.0169 + 1e-6]
a, b = last_cycle("none", plain), last_cycle("surrogate-newton", fast)
worst = 0.
for name in ("pressure:LV:AV", "Vc:LV", "pressure:AV:aortic_cap", "Vc:RA"):
    x = [float(r[name]) for r in a]
    y = [float(r[name]) for r in b]
    scale = max(abs(v) for v in x)
    worst = max(worst, max(abs(p - q) for p, q in zip(x, y)) / scale)
ok = len(a) == len(b) == 100 and worst <= 0.02
print("%s: the last cycles with and without the surrogate-Newton step agree "
      "within 2 %% (%.1e)" % ("ok" if ok else "FAIL", worst))
sys.exit(0 if ok else 1)
PY

# The demo: the built-in aorta on 2 ranks.
cp "$source_dir/parameters/closed-loop-aorta.prm" "$source_dir/parameters/closed-loop-aorta.json" .
sed -i 's/set Fields every = 5/set Fields every = 0/' closed-loop-aorta.prm
mpirun -np 2 --oversubscribe "$kessel" run closed-loop-aorta.prm > aorta.log 2>&1 ||
  { fail "the closed-loop aorta failed"; tail aorta.log; }
n=$(cycles aorta.log)
if [ -n "$n" ] && [ "$n" -le 3 ]; then
  echo "ok: the closed-loop aorta on 2 ranks is periodic after $n cycles (<= 3)"
else
  fail "the closed-loop aorta is not periodic in 3 cycles: $(grep '^Cycle' aorta.log | cut -c1-90)"
fi
/usr/bin/python3 volume.py closed-loop-aorta.json closed-loop-aorta-results/outlet_states.csv ||
  failures=$((failures + 1))

# A network that closes only the outlet (the inlet keeps its inflow
# File) is the LPN outlet of the same network: rcr-pipe.prm with a
# stenosis vessel and an RCR, once as `outlet: LPN` (coupling::LumpedOutlet),
# once as a Closed loop network with one coupling block.
cp "$source_dir/parameters/pipe_inflow.flow" .
cat > lpn.json <<'JSON'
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
/usr/bin/python3 - <<'PY'
import json
net = json.load(open("lpn.json"))
del net["boundary_conditions"][0]
del net["vessels"][0]["boundary_conditions"]["inlet"]
net["simulation_parameters"]["cardiac_period"] = 1.0
net["external_solver_coupling_blocks"] = [
    {"name": "cap", "type": "FLOW", "location": "inlet",
     "connected_block": "stenosis", "values": {"t": [0.0, 1.0], "Q": [0.0, 0.0]}}]
json.dump(net, open("open.json", "w"))
PY
sed -e 's/set Number of time steps   = 300/set Number of time steps = 100/' \
    -e 's/    set Fields every = 25/    set Fields every = 0/' \
    -e 's/set Outlet conditions      = outlet: RCR 121 1.5e-4 1212 0/set Outlet conditions = outlet: LPN lpn.json IN/' \
    "$source_dir/parameters/rcr-pipe.prm" > lpn.prm
sed -e 's/set Outlet conditions = outlet: LPN lpn.json IN/subsection Closed loop\n    set Network file = open.json\n    set Coupled faces = outlet: cap\n  end/' \
    -e 's/rcr-pipe-results/open-results/' lpn.prm > open.prm
grep -q "LPN lpn.json" lpn.prm && grep -q "Network file = open.json" open.prm ||
  { echo "could not edit the prm"; exit 1; }
"$kessel" run lpn.prm > lpn.log 2>&1 || fail "the LPN outlet run failed"
cp rcr-pipe-results/outlets.csv lpn.csv
"$kessel" run open.prm > open.log 2>&1 || fail "the one-face network run failed"
if sh "$source_dir/tests/cli/compare_csv.sh" lpn.csv open-results/outlets.csv 1e-10 1e-4; then
  echo "ok: a network closing the outlet alone equals the LPN outlet of the same network within 1e-10"
else
  fail "the one-face network differs from the LPN outlet"
fi

# Refused: a 1d start, a face that is not a cap, a block the network lacks.
refused() {
  title=$1 message=$2
  if "$kessel" run bad.prm > bad.log 2>&1; then
    fail "$title: the run succeeded"
  elif grep -q "$message" bad.log; then
    echo "ok: $title refused: $(grep -o "$message.*" bad.log | head -1 | cut -c1-100)"
  else
    fail "$title: no message '$message'"; tail -3 bad.log
  fi
}
sed 's/subsection Closed loop/subsection Initial condition\n    set Type = 1d\n  end\n\n  subsection Closed loop/' pipe.prm > bad.prm
refused "a 1d start" "a closed loop starts from rest"
sed 's/inlet: heart; outlet: outlet/inlet: heart; exit: outlet/' pipe.prm > bad.prm
refused "a face that is not a cap" "'exit' in Coupled faces is not a cap"
sed 's/inlet: heart; outlet: outlet/inlet: heart; outlet: systemic/' pipe.prm > bad.prm
refused "a block the network lacks" "no FLOW coupling block 'systemic'"
sed 's/set Number of time steps = 100/set Run until periodic = true/' open.prm > bad.prm
refused "until periodic by the loop with an inflow File" "needs every cap, the inlet included"
sed 's/^  subsection Closed loop/  subsection Inflow\n    set File = pipe_inflow.flow\n  end\n\n  subsection Closed loop/' pipe.prm > bad.prm
refused "an inflow File for a closed inlet" "is a face of the Closed loop network, which drives it"
# A network whose Newton cannot converge (one iteration allowed): the 3D
# step is retried in substeps with the reason, then the run stops cleanly.
/usr/bin/python3 - <<'PY'
import json
net = json.load(open("pipe.json"))
net["simulation_parameters"]["maximum_nonlinear_iterations"] = 1
json.dump(net, open("stiff.json", "w"))
PY
sed 's/Network file  = pipe.json/Network file  = stiff.json/' pipe.prm > bad.prm
refused "a network that cannot take the step" "failed after .* attempts: a 0D model's step failed: Newton's method did not converge"
grep -q "attempt in 2 substeps .* a 0D model's step failed.*; retried" bad.log ||
  fail "the failed 0D step was not retried in substeps"
if "$kessel" pipeline pipe.prm > bad.log 2>&1; then
  fail "kessel pipeline ran a closed loop"
elif grep -q "inside a closed loop" bad.log; then
  echo "ok: kessel pipeline refuses a closed loop and names kessel run"
else
  fail "kessel pipeline: no reason given"; tail -3 bad.log
fi
exit $failures
