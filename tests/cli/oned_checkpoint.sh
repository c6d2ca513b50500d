#!/bin/sh
# Checkpoint and restart of a 1D run until periodic (svOneDSolver's
# aorto-femoral model with RCR outlets, data/svoned; to 1 %, periodic
# after 3 cycles of about 30 s): a run is
# killed for real (SIGKILL) after its checkpoint at the end of cycle 1 and
# continued with `kessel run MODEL.in --until-periodic --resume`; its
# outlets.csv and periodicity.csv equal the uninterrupted run's within
# 1e-10 relative, and it ends periodic after the same number of cycles. A
# second resume, of the finished run's directory, is not needed: the
# checkpoints stop with the periodic cycle.
# usage: oned_checkpoint.sh KESSEL
set -u
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
data=${KESSEL_DATA:-$source_dir/data}
model=$data/svoned/cases/14_AortoFem_Pulse_RCR.in
[ -f "$model" ] || { echo "no $model"; exit 1; }
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
failures=0
. "$source_dir/tests/cli/wait_for.sh"

"$kessel" run "$model" --until-periodic 0.01 --output reference > ref.log 2>&1 ||
  { tail ref.log; exit 1; }
cycles=$(grep -o "Periodic after [0-9]* cardiac cycles" ref.log)
[ -n "$cycles" ] || { echo "the reference run is not periodic"; tail ref.log; exit 1; }
echo "reference: $cycles"
ls reference/checkpoint-*.bin > /dev/null 2>&1 ||
  { echo "FAIL: no checkpoints written"; failures=$((failures + 1)); }

steps=$(awk 'END { print NR - 2 }' reference/outlets.csv)
per_cycle=$(( steps / $(echo "$cycles" | grep -o "[0-9]*") ))
"$kessel" run "$model" --until-periodic 0.01 --output run > run.log 2>&1 &
pid=$!
wait_for "run/checkpoint-$((1 * per_cycle)).bin" 150 run.log
kill -KILL "$pid" 2> /dev/null
wait "$pid" 2> /dev/null
echo "killed after the checkpoint of cycle 1 (step $((1 * per_cycle)))"
"$kessel" run "$model" --until-periodic 0.01 --output run --resume > resume.log 2>&1 ||
  { echo "FAIL: the resumed run failed"; tail resume.log; exit 1; }
grep -o "Resuming from .*" resume.log | sed 's|run/||'
for f in outlets.csv periodicity.csv; do
  if sh "$source_dir/tests/cli/compare_csv.sh" "reference/$f" "run/$f" 1e-10; then
    echo "ok: $f equals the uninterrupted run's within 1e-10 relative"
  else
    echo "FAIL: $f"; failures=$((failures + 1))
  fi
done
grep -q "$cycles" resume.log ||
  { echo "FAIL: not $cycles after the resume"; failures=$((failures + 1)); }

# Checkpoints by wall time in a run of a fixed length (the file's 640
# steps, about 20 s): none with the default 30 minutes; with 0.05 min
# (3 s) one in the middle of the cycle, killed after it and resumed. The
# resumed run starts with a fresh simplified-Newton matrix (the
# uninterrupted one does not refactorise at a checkpoint by time, so that
# its numbers do not depend on the clock): outlets.csv within 1e-8
# (measured: 7e-12 of each column's largest value).
"$kessel" run "$model" --output fixed-reference > fixed-ref.log 2>&1 || { tail fixed-ref.log; exit 1; }
if ls fixed-reference/checkpoint-*.bin > /dev/null 2>&1; then
  echo "FAIL: a run shorter than 30 minutes wrote a checkpoint"; failures=$((failures + 1))
fi
"$kessel" run "$model" --output fixed --checkpoint-minutes 0.05 > fixed.log 2>&1 &
kill_at_checkpoint fixed $! 60
step=$checkpoint_step
if [ -z "$step" ] || [ -f fixed/outlets.csv ]; then
  echo "FAIL: no checkpoint by wall time before the end"; failures=$((failures + 1))
else
  "$kessel" run "$model" --output fixed --checkpoint-minutes 0.05 --resume > fixed-resume.log 2>&1 ||
    { echo "FAIL: the resumed fixed-length run failed"; tail fixed-resume.log; exit 1; }
  echo "killed after the wall-time checkpoint of step $step of 640"
  if sh "$source_dir/tests/cli/compare_csv.sh" fixed-reference/outlets.csv fixed/outlets.csv 1e-8; then
    echo "ok: outlets.csv of the fixed-length run equals the uninterrupted one's within 1e-8"
  else
    echo "FAIL: outlets.csv of the fixed-length run"; failures=$((failures + 1))
  fi
  n=$(ls fixed-reference/*.dat | wc -l)
  m=$(ls fixed/*.dat | wc -l)
  [ "$n" -eq "$m" ] && [ "$n" -gt 0 ] && echo "ok: the resumed run wrote all $n .dat files" ||
    { echo "FAIL: $m .dat files, not $n"; failures=$((failures + 1)); }
fi
exit $failures
