#!/bin/sh
# Nothing lost by default in a 3D run (parameters/rcr-pipe.prm, 80 steps):
# - checkpoints by wall time: with `Wall time between checkpoints` at
#   0.03 min, the run is killed (SIGKILL) after its first one appeared and
#   resumed: outlets.csv equals the uninterrupted run's within 1e-10, on 1
#   and on 2 ranks; with the default 30 min the short run writes none;
# - a failed step (the test hook `Fail first attempt of step = 3`) is
#   retried in two substeps from the last good state, the substeps kept for
#   three more steps: the run completes on the same time grid, steps.csv
#   records the retry, and the outlet flows and pressures stay within 0.1 %
#   of their largest values in the run without the failure (the substeps
#   discretise the start-up transient differently);
# - with `Step retries = 0` the failed step stops the run with a message
#   naming it and a checkpoint of the step before (the earlier runs'
#   checkpoints in the same directory removed when it started): resumed,
#   the run ends identical (1e-10) to the uninterrupted one.
# usage: step_recovery.sh KESSEL
set -u
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$source_dir/parameters/rcr-pipe.prm" "$source_dir/parameters/pipe_inflow.flow" "$dir/"
cd "$dir" || exit 1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
results=rcr-pipe-results
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
# prm NAME CHECKPOINT-LINES NONLINEAR-LINES: rcr-pipe.prm, 80 steps.
prm() {
  sed -e 's/set Number of time steps   = 300/set Number of time steps = 80/' \
      -e 's/    set Fields every = 25/    set Fields every = 0/' \
      -e "s/^  subsection Mesh\$/  subsection Checkpoint\n$2\n  end\n\n  subsection Mesh/" \
      -e "s/^    set Relative residual tolerance = 1e-4\$/    set Relative residual tolerance = 1e-4\n$3/" \
      rcr-pipe.prm > "$1"
}
compare() { # compare TITLE REFERENCE TOLERANCE
  if sh "$source_dir/tests/cli/compare_csv.sh" "$2" "$results/outlets.csv" "$3"; then
    echo "ok: $1: outlets.csv equals the uninterrupted run's within $3 relative"
  else
    fail "$1"
  fi
}

prm default.prm "" ""
"$kessel" run default.prm > ref.log 2>&1 || { tail ref.log; exit 1; }
cp "$results/outlets.csv" reference.csv
if ls "$results"/checkpoint-*.bin > /dev/null 2>&1; then
  fail "a run shorter than the default 30 min wrote a checkpoint"
else
  echo "ok: the default run ($(grep -c . "$results/steps.csv") lines of steps.csv) wrote no checkpoint"
fi

# Killed after its first wall-time checkpoint, resumed.
prm timed.prm "    set Wall time between checkpoints = 0.03" ""
for np in 1 2; do
  mpirun -np $np --oversubscribe "$kessel" run timed.prm > ref-$np.log 2>&1 || { tail ref-$np.log; exit 1; }
  cp "$results/outlets.csv" reference-$np.csv
  rm -rf "$results"
  setsid mpirun -np $np --oversubscribe "$kessel" run timed.prm > run.log 2>&1 &
  pid=$!
  i=0
  while ! ls "$results"/checkpoint-*.bin > /dev/null 2>&1 && [ $i -lt 3000 ]; do
    sleep 0.02; i=$((i + 1))
  done
  pkill -KILL -s "$pid"
  wait "$pid" 2> /dev/null
  first=$(ls "$results"/checkpoint-*.bin 2> /dev/null | head -1)
  [ -n "$first" ] || { fail "no wall-time checkpoint on $np rank(s)"; cat run.log; continue; }
  if grep -q "Results in" run.log; then
    fail "the run ended before it was killed"
  fi
  mpirun -np $np --oversubscribe "$kessel" run timed.prm --resume > resume.log 2>&1 ||
    { fail "the resumed run failed"; tail resume.log; continue; }
  echo "ok: $np rank(s): killed after $(basename "$first"); $(grep -o 'Resuming from .*checkpoint-[0-9]*.bin' resume.log | sed 's|from .*/|from |')"
  compare "wall-time checkpoint, $np rank(s)" reference-$np.csv 1e-10
  rows=$(grep -c . "$results/steps.csv")
  [ "$rows" -eq 81 ] && echo "ok: steps.csv has one row per step after the resume" ||
    fail "steps.csv has $rows lines after the resume, not 81"
done

# A failed step, retried.
prm retry.prm "" "    set Fail first attempt of step = 3"
"$kessel" run retry.prm > retry.log 2>&1 || { fail "the run with a failed step did not complete"; tail retry.log; }
grep -q "^Step 3: attempt in 1 substep of 0.01 s failed .*; retried" retry.log &&
  echo "ok: the log names the retry: $(grep -o '^Step 3: attempt in 1 substep.*failed at t = [0-9.]* s' retry.log)" ||
  fail "the retry is not in the log"
awk -F, 'NR == 1 { next }
  $1 == 3 { ok = ok && $4 == 2 && $7 == 1 } $1 >= 4 && $1 <= 6 { ok = ok && $4 == 2 && $7 == 0 }
  $1 == 7 { ok = ok && $4 == 1 } $1 != 3 { ok = ok && $7 == 0 }
  BEGIN { ok = 1 } END { exit !ok }' "$results/steps.csv" &&
  echo "ok: steps.csv: step 3 in 2 substeps after 1 failed attempt, steps 4-6 in 2 substeps, then 1 again" ||
  { fail "steps.csv does not show the retry"; head -9 "$results/steps.csv"; }
if cut -d, -f1 "$results/outlets.csv" | cmp -s - "$(cut -d, -f1 reference.csv > times.txt; echo times.txt)"; then
  echo "ok: the same time grid as without the failure"
else
  fail "the time grid changed"
fi
# The substeps change the discretisation of steps 3-6 (the start-up
# transient): compared with each column's largest value.
awk -F, 'NR == FNR { if (FNR == 1) next
                     for (j = 2; j <= NF; ++j) { a[FNR, j] = $j; s = $j < 0 ? -$j : +$j
                                                if (s > big[j]) big[j] = s }; next }
  FNR > 1 { for (j = 2; j <= NF; ++j) { d = $j - a[FNR, j]; if (d < 0) d = -d
            if (big[j] > 0 && d / big[j] > worst) worst = d / big[j] } }
  END { printf "%s: outlet flows and pressures within %.1e of their largest values of the run without the failure\n",
        (worst <= 1e-3 ? "ok" : "FAIL"), worst; exit worst > 1e-3 }' reference.csv "$results/outlets.csv" ||
  failures=$((failures + 1))

# Retries off: the failed step stops the run; the checkpoint resumes it.
prm stop.prm "" "    set Fail first attempt of step = 3\n    set Step retries = 0"
if "$kessel" run stop.prm > stop.log 2>&1; then
  fail "a failed step without retries did not stop the run"
else
  grep -q "step 3 (t = 0.030000 s) failed after 1 attempts" stop.log &&
    echo "ok: stopped: $(grep -o 'step 3 (t = 0.030000 s) failed after 1 attempts: [^;]*' stop.log)" ||
    { fail "the message does not name the step"; tail -3 stop.log; }
  [ -f "$results/checkpoint-2.bin" ] && echo "ok: checkpoint-2.bin of the last good step kept" ||
    fail "no checkpoint of the last good step"
  "$kessel" run default.prm --resume > resume.log 2>&1 || { fail "resume failed"; tail resume.log; }
  compare "failed step, resumed without the failure" reference.csv 1e-10
fi
exit $failures
