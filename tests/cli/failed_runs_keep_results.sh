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

"$kessel" --help > /dev/null || { echo "FAIL: --help"; failures=$((failures + 1)); }
"$kessel" --version | grep -q "^kessel [0-9]" || { echo "FAIL: --version"; failures=$((failures + 1)); }
if "$kessel" frobnicate > /dev/null 2>&1; then
  echo "FAIL: an unknown command succeeded"; failures=$((failures + 1))
fi
exit $failures
