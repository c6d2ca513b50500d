#!/bin/sh
# A run that fails (bad input, or a solver failure mid-run) exits non-zero
# with a clear message and leaves an existing result file as it was.
# usage: failed_runs_keep_results.sh KESSEL
set -u
kessel=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
failures=0

check_failed_run() {
  title=$1 input=$2 message=$3
  echo "previous results" > "$dir/out.csv"
  if "$kessel" run "$input" "$dir/out.csv" > "$dir/stdout" 2> "$dir/stderr"; then
    echo "FAIL: $title: the run succeeded"; failures=$((failures + 1)); return
  fi
  if ! grep -q "$message" "$dir/stderr"; then
    echo "FAIL: $title: no message '$message':"; cat "$dir/stderr"
    failures=$((failures + 1)); return
  fi
  if [ "$(cat "$dir/out.csv")" != "previous results" ]; then
    echo "FAIL: $title: the existing output was overwritten"
    failures=$((failures + 1)); return
  fi
  if ls "$dir" | grep -q "out.csv.tmp"; then
    echo "FAIL: $title: a temporary file was left behind"
    failures=$((failures + 1)); return
  fi
  echo "ok: $title"
}

printf '{"simulation_parameters": {' > "$dir/malformed.json"
check_failed_run "malformed JSON" "$dir/malformed.json" "not valid JSON"

check_failed_run "missing input" "$dir/none.json" "Cannot open"

# Newton cannot converge in one iteration on a nonlinear (stenosis) model.
cat > "$dir/diverging.json" <<'JSON'
{"simulation_parameters": {"number_of_cardiac_cycles": 1,
  "number_of_time_pts_per_cardiac_cycle": 11, "steady_initial": false,
  "maximum_nonlinear_iterations": 1},
 "boundary_conditions": [
  {"bc_name": "IN", "bc_type": "FLOW", "bc_values": {"Q": [1.0, 50.0, 1.0], "t": [0.0, 0.5, 1.0]}},
  {"bc_name": "OUT", "bc_type": "RESISTANCE", "bc_values": {"R": 100.0, "Pd": 0.0}}],
 "vessels": [{"vessel_id": 0, "vessel_name": "v", "zero_d_element_type": "BloodVessel",
  "zero_d_element_values": {"R_poiseuille": 10.0, "stenosis_coefficient": 5.0},
  "boundary_conditions": {"inlet": "IN", "outlet": "OUT"}}]}
JSON
check_failed_run "solver failure" "$dir/diverging.json" "did not converge"

# kessel periodicity: bad input gets a message and a non-zero exit.
check_periodicity() {
  title=$1 results=$2 bcs=$3 message=$4
  if "$kessel" periodicity "$results" "$bcs" --output "$dir/p" > "$dir/stdout" 2> "$dir/stderr"; then
    echo "FAIL: periodicity: $title: accepted"; failures=$((failures + 1)); return
  fi
  if ! grep -q "$message" "$dir/stderr"; then
    echo "FAIL: periodicity: $title: no message '$message':"; cat "$dir/stderr"
    failures=$((failures + 1)); return
  fi
  echo "ok: periodicity: $title"
}
printf '{"period_s": 1.0, "rcr": {"out": {"Rp": 100, "C": 1e-4, "Rd": 1000, "Po": 0}}}' > "$dir/bc.json"
printf '{"period_s": 1.0, "rcr": {"out": {"Rp": 100, "C": 0, "Rd": 1000}}}' > "$dir/bc_bad.json"
awk 'BEGIN { print "time,Q_out,p_out"; for (i = 0; i <= 40; ++i) printf "%g,%g,%g\n", i / 20, 1 + i % 3, 1000 + i }' > "$dir/good.csv"
awk 'BEGIN { print "time,Q_other,p_other"; for (i = 0; i <= 40; ++i) printf "%g,1,1000\n", i / 20 }' > "$dir/missing.csv"
awk 'BEGIN { print "time,Q_out,p_out"; for (i = 0; i <= 40; ++i) printf "%g,1,1000\n", (i == 7 ? 0.1 : i / 20) }' > "$dir/nonmonotone.csv"
awk 'BEGIN { print "time,Q_out,p_out"; for (i = 0; i <= 10; ++i) printf "%g,1,1000\n", i / 20 }' > "$dir/short.csv"
check_periodicity "missing column" "$dir/missing.csv" "$dir/bc.json" "no Q_<outlet> and p_<outlet> columns for out"
check_periodicity "non-monotone time" "$dir/nonmonotone.csv" "$dir/bc.json" "times of the history must increase"
check_periodicity "less than a cycle" "$dir/short.csv" "$dir/bc.json" "no complete cardiac cycle"
check_periodicity "zero capacitance" "$dir/good.csv" "$dir/bc_bad.json" "C > 0"
if "$kessel" periodicity "$dir/good.csv" "$dir/bc.json" --output "$dir/p" > "$dir/stdout" 2>&1 &&
   grep -q "^outlet,cycle,tau_over_T,alpha,mean_flow,mean_pressure,mean_pressure_periodic,asymptotic_error,cyclic_error" "$dir/p/periodicity.csv" &&
   [ "$(wc -l < "$dir/p/periodicity.csv")" -eq 3 ]; then
  echo "ok: periodicity: good input, two cycles"
else
  echo "FAIL: periodicity: good input"; cat "$dir/stdout"; failures=$((failures + 1))
fi

"$kessel" --help > /dev/null || { echo "FAIL: --help"; failures=$((failures + 1)); }
"$kessel" --version | grep -q "^kessel [0-9]" || { echo "FAIL: --version"; failures=$((failures + 1)); }
if "$kessel" frobnicate > /dev/null 2>&1; then
  echo "FAIL: an unknown command succeeded"; failures=$((failures + 1))
fi
exit $failures
