#!/bin/sh
# A coronary outlet (svZeroDSolver's CORONARY: Ra1 Ra2 Rv1 Ca Cc, Pim(t),
# P_v) on the 3D pipe of parameters/rcr-pipe.prm, one cardiac cycle of 100
# steps from rest, on 1 and 2 ranks:
# - the coronary's states in outlet_states.csv (the pressure on Ca and
#   across Cc) against the coronary circuit integrated here, independently
#   (the test's own RK4 in Python, 400 substeps per step, driven by the 3D
#   cap flow of outlets.csv linear between steps and Pim(t) of the table):
#   within 1e-6 of the range (Kessel steps the network exactly for a flow
#   linear over a step and Pim linear between its samples); the 3D cap
#   pressure of outlets.csv (the finite-element pressure's mean over the
#   cap) within 1 % of the range of the imposed P = P_Ca + Ra1 Q;
# - 2 ranks against 1: outlets.csv within 1e-6;
# - outlet_bcs.json carries the coronary (svZeroDSolver's bc_values) and
#   `kessel periodicity` analyses it: tau/T and a pointwise error of the
#   limit cycle;
# - run until periodic, the run's monitor watches the coronary;
# - the same coronary as an LPN outlet (`cap: LPN coronary.json`, an
#   svZeroDSolver network FLOW -> vessel (R = 0) -> CORONARY, reduced by
#   lumped::linear_outlet_of_network to other states): outlets.csv equal to
#   the CORONARY run's within 1e-8, and `kessel periodicity` of its
#   outlet_bcs.json gives the same tau/T;
# - a slow coronary (tau/T 3.4) with the surrogate-Newton step on its
#   states: periodic in at most 2 cycles where the zero start's first cycle
#   predicts more than 10.
# usage: coronary_outlet.sh KESSEL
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
# A left-ventricle-like intramyocardial pressure (dyn/cm^2): systole in
# the first 0.4 s of the 1 s cycle, up to 1.2e5.
awk 'BEGIN { for (k = 0; k <= 40; ++k) { t = k / 40.
  p = t < 0.4 ? 1.2e5 * sin(3.14159265358979 * t / 0.4) ^ 2 : 0
  printf "%.6f %.6f\n", t, p } }' > pim.dat
sed -e 's/set Number of time steps   = 300/set Number of time steps = 100/' \
    -e 's/    set Fields every = 25/    set Fields every = 0/' \
    -e 's/set Outlet conditions      = outlet: RCR 121 1.5e-4 1212 0/set Outlet conditions = outlet: CORONARY 121 400 800 5e-5 2e-4 pim.dat 1000/' \
    "$source_dir/parameters/rcr-pipe.prm" > coronary.prm
grep -q "CORONARY" coronary.prm || { echo "could not edit the prm"; exit 1; }
results=rcr-pipe-results
"$kessel" run coronary.prm > run1.log 2>&1 || { tail -20 run1.log; exit 1; }
cp "$results/outlets.csv" np1.csv
cp "$results/outlet_bcs.json" .
mpirun -np 2 --oversubscribe "$kessel" run coronary.prm > run2.log 2>&1 || { tail -20 run2.log; exit 1; }
if sh "$source_dir/tests/cli/compare_csv.sh" np1.csv "$results/outlets.csv" 1e-6; then
  echo "ok: 2 ranks equal 1 rank within 1e-6"
else
  fail "2 ranks differ from 1"
fi

cp "$results/outlet_states.csv" states1.csv 2> /dev/null
/usr/bin/python3 - np1.csv pim.dat states1.csv <<'PY' || failures=$((failures + 1))
import sys
def table(name):
    rows = [l.strip().split(',') for l in open(name)]
    return rows[0], [[float(x) for x in r] for r in rows[1:]]
head, data = table(sys.argv[1])
iq, ip = head.index('Q_outlet'), head.index('p_outlet')
shead, states = table(sys.argv[3])
ia, iz = shead.index('P_Ca_outlet'), shead.index('dP_Cc_outlet')
pim = [[float(x) for x in l.split()] for l in open(sys.argv[2]) if l.strip()]
T = pim[-1][0] - pim[0][0]
def Pim(t):
    t = (t - pim[0][0]) % T + pim[0][0]
    for (t0, p0), (t1, p1) in zip(pim, pim[1:]):
        if t0 <= t <= t1:
            return p0 + (p1 - p0) * (t - t0) / (t1 - t0)
    return pim[-1][1]
Ra1, Ra2, Rv1, Ca, Cc, Pv = 121., 400., 800., 5e-5, 2e-4, 1000.
# The circuit: Ca dPa/dt = Q - (Pa - Pb)/Ra2,
# Cc d(Pb - Pim)/dt = (Pa - Pb)/Ra2 - (Pb - Pv)/Rv1, P = Pa + Ra1 Q;
# states Pa and z = Pb - Pim, at rest at t = 0 (Pa = Pb = Pv).
def f(t, Q, Pa, z):
    Pb = z + Pim(t)
    return (Q - (Pa - Pb) / Ra2) / Ca, ((Pa - Pb) / Ra2 - (Pb - Pv) / Rv1) / Cc
Pa, z = Pv, Pv - Pim(data[0][0])
worst, low, high, fe = 0., 1e300, -1e300, 0.
for r0, r1, x1 in zip(data, data[1:], states[1:]):
    t0, t1, q0, q1 = r0[0], r1[0], r0[iq], r1[iq]
    n = 400
    h = (t1 - t0) / n
    for k in range(n):
        t = t0 + k * h
        Q = lambda s: q0 + (q1 - q0) * (s - t0) / (t1 - t0)
        a1 = f(t, Q(t), Pa, z)
        a2 = f(t + h / 2, Q(t + h / 2), Pa + h / 2 * a1[0], z + h / 2 * a1[1])
        a3 = f(t + h / 2, Q(t + h / 2), Pa + h / 2 * a2[0], z + h / 2 * a2[1])
        a4 = f(t + h, Q(t + h), Pa + h * a3[0], z + h * a3[1])
        Pa += h / 6 * (a1[0] + 2 * a2[0] + 2 * a3[0] + a4[0])
        z += h / 6 * (a1[1] + 2 * a2[1] + 2 * a3[1] + a4[1])
    worst = max(worst, abs(Pa - x1[ia]), abs(z - x1[iz]))
    low, high = min(low, Pa), max(high, Pa)
    # The 3D cap pressure (the mean over the cap of the finite-element
    # pressure) against the imposed P = P_Ca + Ra1 Q.
    fe = max(fe, abs(r1[ip] - (x1[ia] + Ra1 * q1)))
ok = worst < 1e-6 * (high - low) and fe < 1e-2 * (high - low)
print("coronary states (P_Ca %.0f to %.0f dyn/cm^2): the independent "
      "integration agrees within 1e-6 of the range: %s; the 3D cap pressure "
      "is the imposed one within 1 %% of the range: %s"
      % (low, high, "yes" if worst < 1e-6 * (high - low) else "NO",
         "yes" if fe < 1e-2 * (high - low) else "NO"))
sys.exit(0 if ok else 1)
PY

grep -q '"coronary"' outlet_bcs.json && grep -q '"Pim"' outlet_bcs.json ||
  fail "outlet_bcs.json has no coronary block"
"$kessel" periodicity np1.csv outlet_bcs.json --output check > periodicity.log 2>&1 ||
  { fail "kessel periodicity failed"; tail periodicity.log; }
awk -F, 'NR == 1 { for (j = 1; j <= NF; ++j) col[$j] = j; next }
  { tau = $col["tau_over_T"]; pw = $col["pointwise_error"] }
  END { if (tau > 0 && pw != "" && pw != "-" && pw + 0 > 0) print "ok: kessel periodicity: tau/T " tau ", pointwise error " pw
        else { print "FAIL: periodicity.csv: tau/T " tau ", pointwise " pw; exit 1 } }' \
  check/periodicity.csv || failures=$((failures + 1))

# Until periodic: the run's own monitor watches the coronary (tau/T 0.2).
sed -e 's/set Number of time steps = 100/set Number of time steps = 100\n  set Run until periodic = true\n  set Maximum number of cardiac cycles = 4/' \
    coronary.prm > periodic.prm
"$kessel" run periodic.prm > periodic.log 2>&1 || { fail "the run until periodic failed"; tail periodic.log; }
if grep -q "Periodic after [0-9]* cardiac cycles" periodic.log &&
   grep -q "outlet" "$results/periodicity.csv"; then
  echo "ok: $(grep -o 'Periodic after [0-9]* cardiac cycles' periodic.log) by the coronary outlet's monitor"
else
  fail "the run until periodic did not watch the coronary"; tail -20 periodic.log
fi
# A slow coronary (tau/T 3.4) until periodic with the surrogate-Newton step
# on both of its states: the first cycle (the zero start's) predicts more
# than 10 cycles, the step makes it periodic in at most 2.
sed -e 's/outlet: CORONARY 121 400 800 5e-5 2e-4 pim.dat 1000/outlet: CORONARY 121 200 2000 2e-4 1.5e-3 pim.dat 1000/' \
    -e 's/set Maximum number of cardiac cycles = 4/set Maximum number of cardiac cycles = 4\n  set Outlet state acceleration = surrogate-newton/' \
    periodic.prm > slow.prm
grep -q "surrogate-newton" slow.prm || { echo "could not edit the prm"; exit 1; }
"$kessel" run slow.prm > slow.log 2>&1 || { fail "the slow coronary run failed"; tail -20 slow.log; }
more=$(grep -o "about [0-9]* more cycles needed" slow.log | head -1 | awk '{ print $2 }')
cycles=$(grep -o "Periodic after [0-9]* cardiac cycles" slow.log | awk '{ print $3 }')
if [ -n "$more" ] && [ "$more" -gt 10 ] && [ -n "$cycles" ] && [ "$cycles" -le 2 ] &&
   grep -q "Outlet state acceleration: outlet states" slow.log; then
  echo "ok: slow coronary: the zero start predicts $more more cycles, the surrogate-Newton step on its states makes it periodic after $cycles"
else
  fail "slow coronary: predicted '$more' more cycles, periodic after '$cycles'"; tail -20 slow.log
fi

# The coronary as an svZeroDSolver network at the cap.
awk 'BEGIN { printf "{\"simulation_parameters\": {\"number_of_cardiac_cycles\": 1, \"number_of_time_pts_per_cardiac_cycle\": 101},\n" }
  { t = t (NR > 1 ? ", " : "") $1; p = p (NR > 1 ? ", " : "") $2 }
  END { printf "\"boundary_conditions\": [{\"bc_name\": \"CAP\", \"bc_type\": \"FLOW\", \"bc_values\": {\"Q\": [0.0, 0.0], \"t\": [0.0, 1.0]}},\n"
        printf "{\"bc_name\": \"COR\", \"bc_type\": \"CORONARY\", \"bc_values\": {\"Ra1\": 121.0, \"Ra2\": 400.0, \"Rv1\": 800.0, \"Ca\": 5e-5, \"Cc\": 2e-4, \"P_v\": 1000.0, \"t\": [%s], \"Pim\": [%s]}}],\n", t, p
        printf "\"vessels\": [{\"vessel_id\": 0, \"vessel_name\": \"v\", \"zero_d_element_type\": \"BloodVessel\", \"zero_d_element_values\": {\"R_poiseuille\": 0.0}, \"boundary_conditions\": {\"inlet\": \"CAP\", \"outlet\": \"COR\"}}]}\n" }' \
  pim.dat > coronary.json
sed -e 's|set Outlet conditions = outlet: CORONARY .*|set Outlet conditions = outlet: LPN coronary.json CAP|' coronary.prm > lpn.prm
grep -q "LPN coronary.json" lpn.prm || { echo "could not edit the prm"; exit 1; }
"$kessel" run lpn.prm > lpn.log 2>&1 || { fail "the LPN run failed"; tail -20 lpn.log; }
if sh "$source_dir/tests/cli/compare_csv.sh" np1.csv "$results/outlets.csv" 1e-8; then
  echo "ok: the coronary as an LPN network: outlets.csv equals the CORONARY run's within 1e-8"
else
  fail "the LPN run differs from the CORONARY run"
fi
grep -q '"lpn"' "$results/outlet_bcs.json" || fail "outlet_bcs.json has no lpn block"
"$kessel" periodicity "$results/outlets.csv" "$results/outlet_bcs.json" --output lpn_check > lpn_periodicity.log 2>&1 ||
  { fail "kessel periodicity of the LPN run failed"; tail lpn_periodicity.log; }
tau1=$(awk -F, 'NR == 1 { for (j = 1; j <= NF; ++j) col[$j] = j; next } { print $col["tau_over_T"] }' check/periodicity.csv | tail -1)
tau2=$(awk -F, 'NR == 1 { for (j = 1; j <= NF; ++j) col[$j] = j; next } { print $col["tau_over_T"] }' lpn_check/periodicity.csv | tail -1)
if [ -n "$tau1" ] && [ "$tau1" = "$tau2" ]; then
  echo "ok: kessel periodicity of the LPN outlet: tau/T $tau2, the coronary's"
else
  fail "LPN tau/T '$tau2', coronary '$tau1'"
fi
exit $failures
