#!/bin/sh
# Checkpoint and restart of a 0D run until periodic: the shipped RCR
# bifurcation (parameters/bifurcation_rcr.json, tau/T = 1.6) started from
# rest with 10,000 steps a cycle, so that a run takes seconds. It is killed
# for real (SIGKILL) after its checkpoint at the end of cycle 2 and
# continued with `kessel run IN.json --until-periodic --output DIR
# --resume`; its zerod.csv, outlets.csv and periodicity.csv equal the
# uninterrupted run's within 1e-10 relative, and it ends periodic after the
# same number of cycles. A newest checkpoint cut short is skipped.
# usage: zerod_checkpoint.sh KESSEL
set -u
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
failures=0
. "$source_dir/tests/cli/wait_for.sh"
sed -e 's/"number_of_time_pts_per_cardiac_cycle": 501/"number_of_time_pts_per_cardiac_cycle": 10001/' \
    -e 's/"steady_initial": true/"steady_initial": false/' \
    "$source_dir/parameters/bifurcation_rcr.json" > model.json
grep -q '"number_of_time_pts_per_cardiac_cycle": 10001' model.json ||
  { echo "could not slow down the model"; exit 1; }
per_cycle=10000
run() { "$kessel" run model.json --until-periodic 0.0001 --output "$@"; }

run reference > ref.log 2>&1 || { tail ref.log; exit 1; }
cycles=$(grep -o "Periodic after [0-9]* cardiac cycles" ref.log)
[ -n "$cycles" ] || { echo "the reference run is not periodic"; tail ref.log; exit 1; }
echo "reference: $cycles"
ls reference/checkpoint-*.bin > /dev/null 2>&1 ||
  { echo "FAIL: no checkpoints written"; failures=$((failures + 1)); }

"$kessel" run model.json --until-periodic 0.0001 --output run > run.log 2>&1 &
pid=$!
wait_for "run/checkpoint-$((2 * per_cycle)).bin" 60 run.log
kill -KILL "$pid" 2> /dev/null
wait "$pid" 2> /dev/null
if [ -f run/outlets.csv ]; then
  echo "FAIL: the run ended before it was killed"; exit 1
fi
echo "killed after the checkpoint of cycle 2 (step $((2 * per_cycle)))"
# Keep a copy, then resume.
cp -r run damaged
run run --resume > resume.log 2>&1 ||
  { echo "FAIL: the resumed run failed"; tail resume.log; exit 1; }
grep -o "Resuming from .*" resume.log | sed 's|run/||'
for f in zerod.csv outlets.csv periodicity.csv; do
  if sh "$source_dir/tests/cli/compare_csv.sh" "reference/$f" "run/$f" 1e-10; then
    echo "ok: $f equals the uninterrupted run's within 1e-10 relative"
  else
    echo "FAIL: $f"; failures=$((failures + 1))
  fi
done
grep -q "$cycles" resume.log ||
  { echo "FAIL: not $cycles after the resume"; failures=$((failures + 1)); }

# The newest checkpoint cut short (a crash while writing is excluded by the
# rename, a damaged disk is not): the resume falls back to the older one.
newest=$(ls damaged/checkpoint-*.bin | sort -t- -k2 -n | tail -1)
head -c 1000 "$newest" > cut && mv cut "$newest"
run damaged --resume > damaged.log 2>&1 ||
  { echo "FAIL: resuming past a damaged checkpoint failed"; tail damaged.log; exit 1; }
grep -q "^Resume: .*$(basename "$newest") cannot be read" damaged.log ||
  { echo "FAIL: the damaged checkpoint was not reported"; failures=$((failures + 1)); }
grep -o "Resuming from .*" damaged.log | sed 's|damaged/||'
if sh "$source_dir/tests/cli/compare_csv.sh" reference/outlets.csv damaged/outlets.csv 1e-10; then
  echo "ok: resumed from the older checkpoint, outlets.csv equal within 1e-10"
else
  echo "FAIL: outlets.csv after the fallback"; failures=$((failures + 1))
fi

# Resuming without checkpoints is an error that says so.
mkdir empty
if run empty --resume > empty.log 2>&1; then
  echo "FAIL: resumed without a checkpoint"; failures=$((failures + 1))
else
  echo "ok: no checkpoint: $(grep -io "no .*checkpoint[^.]*" empty.log | head -1)"
fi

# Checkpoints by wall time in a run of a fixed length (150 cycles, about
# 4 s, last-cycle output): none with the default 30 minutes; with 0.01 min
# (0.6 s) one (mostly within a cycle), killed after it and resumed. The
# resumed run starts with a fresh simplified-Newton matrix (the
# uninterrupted run does not refactorise at a checkpoint by time, so that
# its numbers do not depend on the clock): equal within 1e-8 (measured:
# 3e-10 relative).
sed -e 's/"number_of_cardiac_cycles": [0-9]*/"number_of_cardiac_cycles": 150/' model.json > fixed.json
"$kessel" run fixed.json --output fixed-reference > fixed-ref.log 2>&1 || { tail fixed-ref.log; exit 1; }
if ls fixed-reference/checkpoint-*.bin > /dev/null 2>&1; then
  echo "FAIL: a run shorter than 30 minutes wrote a checkpoint"; failures=$((failures + 1))
fi
"$kessel" run fixed.json --output fixed --checkpoint-minutes 0.01 > fixed.log 2>&1 &
kill_at_checkpoint fixed $! 60
step=$checkpoint_step
if [ -z "$step" ] || [ -f fixed/zerod.csv ]; then
  echo "FAIL: no checkpoint by wall time before the end"; failures=$((failures + 1))
else
  "$kessel" run fixed.json --output fixed --checkpoint-minutes 0.01 --resume > fixed-resume.log 2>&1 ||
    { echo "FAIL: the resumed fixed-length run failed"; tail fixed-resume.log; exit 1; }
  echo "killed after the wall-time checkpoint of step $step (step $((step % per_cycle)) of a $per_cycle-step cycle)"
  for f in zerod.csv outlets.csv; do
    if sh "$source_dir/tests/cli/compare_csv.sh" "fixed-reference/$f" "fixed/$f" 1e-8; then
      echo "ok: $f of the fixed-length run equals the uninterrupted one's within 1e-8"
    else
      echo "FAIL: $f of the fixed-length run"; failures=$((failures + 1))
    fi
  done
fi
exit $failures
