#!/bin/sh
# Checkpoint and restart of a 3D run (parameters/rcr-pipe.prm, 100 steps,
# a checkpoint every 20 steps). Each interrupted run is killed for real
# (SIGKILL of mpirun's whole session, mid-run, after its checkpoint of
# step 60 appeared) or sent SIGTERM, then continued with
# `kessel run --resume`; its outlets.csv is compared with the
# uninterrupted run's:
# - killed and resumed on 1 rank, and on 2 ranks: every value within 1e-10
#   relative (the restart is exact: the outlet histories are identical);
# - killed on 2 ranks, resumed on 1: within 1e-6 relative of the 1-rank
#   run (np = 1 and np = 2 differ by the linear solver's round-off, and
#   the preconditioner kept over steps is built on another partition;
#   values near zero relative to 1e-4 of their column's largest: the
#   outlet flow at the end of the cycle, mass-balance noise of 1e-12 of
#   its peak, differed by 1.3e-10 cm^3/s);
# - SIGTERM: exit code 3 with a checkpoint of the current step, resumed
#   exactly;
# - a truncated newest checkpoint: the resume says so and takes the one
#   before, exactly again;
# - a run until periodic with the surrogate-Newton step (checkpoints at
#   the cycle ends), killed after cycle 1: outlets.csv and periodicity.csv
#   as without the interruption; the same with a deformable wall (cmm) on
#   2 ranks.
# usage: checkpoint_restart.sh KESSEL
set -u
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$source_dir/parameters/rcr-pipe.prm" "$source_dir/parameters/pipe_inflow.flow" "$dir/"
. "$source_dir/tests/cli/wait_for.sh"
cd "$dir" || exit 1
sed -e 's/set Number of time steps   = 300/set Number of time steps = 100/' \
    -e 's/    set Fields every = 25/    set Fields every = 0/' \
    -e 's/^  subsection Mesh$/  subsection Checkpoint\n    set Steps between checkpoints = 20\n  end\n\n  subsection Mesh/' \
    rcr-pipe.prm > run.prm
grep -q "Steps between checkpoints = 20" run.prm || { echo "could not edit the prm"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
results=rcr-pipe-results
failures=0

launch() { # launch NP: kessel in the background in its own process group
  rm -rf "$results"
  setsid mpirun -np "$1" --oversubscribe "$kessel" run run.prm > run.log 2>&1 &
  pid=$!
}
resume() { # resume NP
  mpirun -np "$1" --oversubscribe "$kessel" run run.prm --resume > resume.log 2>&1 ||
    { echo "the resumed run failed:"; tail -20 resume.log; exit 1; }
}
compare() { # compare TITLE REFERENCE TOLERANCE [FLOOR]
  if sh "$source_dir/tests/cli/compare_csv.sh" "$2" "$results/outlets.csv" "$3" "${4:-1e-6}"; then
    echo "ok: $1: outlets.csv equals the uninterrupted run's within $3 relative ($(wc -l < "$2") rows)"
    grep -o "Resuming from .*" resume.log | sed 's|.*/||; s|^|    |' 
  else
    echo "FAIL: $1"; failures=$((failures + 1))
  fi
}

# The uninterrupted runs.
for np in 1 2; do
  mpirun -np $np --oversubscribe "$kessel" run run.prm > ref.log 2>&1 ||
    { echo "the uninterrupted run on $np ranks failed"; tail ref.log; exit 1; }
  cp "$results/outlets.csv" "reference-$np.csv"
  test "$(ls "$results"/checkpoint-*.bin | wc -l)" -eq 2 ||
    { echo "expected the two newest checkpoints"; ls "$results"; exit 1; }
done

for case in "1 1 1e-10 1e-6" "2 2 1e-10 1e-6" "2 1 1e-6 1e-4"; do
  set -- $case
  launch "$1"
  wait_for "$results/checkpoint-60.bin" 120 run.log
  # mpirun starts the ranks in their own process groups of its session.
  pkill -KILL -s "$pid"
  wait "$pid" 2> /dev/null
  last=$(tail -1 "$results/outlets.csv" | cut -d, -f1)
  resume "$2"
  grep -q "Resuming from .*checkpoint-[0-9]*.bin" resume.log ||
    { echo "FAIL: no resume message"; failures=$((failures + 1)); }
  compare "killed at t = $last s on $1 rank(s), resumed on $2" "reference-$2.csv" "$3" "$4"
done

# SIGTERM (to kessel itself, as a batch system sends it; mpirun would
# forward it and then kill): a checkpoint of the current step, exit code 3.
rm -rf "$results"
"$kessel" run run.prm > run.log 2>&1 &
pid=$!
wait_for "$results/checkpoint-40.bin" 120 run.log
kill -TERM "$pid"
wait "$pid"
status=$?
if [ $status -eq 3 ] && grep -q "Interrupted by a signal" run.log; then
  echo "ok: SIGTERM: exit code 3, $(grep -o 'Interrupted by a signal at step [0-9]*' run.log)"
else
  echo "FAIL: SIGTERM: exit code $status"; tail -5 run.log; failures=$((failures + 1))
fi
resume 1
compare "SIGTERM, resumed" reference-1.csv 1e-10

# A damaged newest checkpoint: the one before it is used.
launch 1
wait_for "$results/checkpoint-80.bin" 120 run.log
pkill -KILL -s "$pid"
wait "$pid" 2> /dev/null
newest=$(ls "$results"/checkpoint-*.bin | sort -t- -k2 -n | tail -1)
head -c 1000 "$newest" > cut.bin && mv cut.bin "$newest"
resume 1
if grep -q "cannot be read, trying an older checkpoint" resume.log; then
  echo "ok: a truncated $(basename "$newest") is skipped"
else
  echo "FAIL: the truncated checkpoint was not reported"; failures=$((failures + 1))
fi
compare "resumed from the older checkpoint" reference-1.csv 1e-10
# A run until periodic with the surrogate-Newton outlet step: killed after
# its checkpoint at the end of cycle 1, resumed; outlets.csv (with the
# sample recorded again after the jump) and periodicity.csv as without
# the interruption.
sed -e 's/    set Steps between checkpoints = 20/    set Steps between checkpoints = 0/' \
    -e 's/  set Time step              = 0.01/  set Time step = 0.02\n  set Run until periodic = true\n  set Periodicity tolerance = 0.001\n  set Outlet state acceleration = surrogate-newton/' \
    run.prm > periodic.prm
cp periodic.prm run.prm
mpirun -np 1 "$kessel" run run.prm > ref.log 2>&1 || { tail ref.log; exit 1; }
grep -q "Periodic after" ref.log || { echo "the run until periodic did not end periodic"; tail ref.log; exit 1; }
cp "$results/outlets.csv" reference-periodic.csv
cp "$results/periodicity.csv" reference-periodicity.csv
launch 1
wait_for "$results/checkpoint-50.bin" 120 run.log
pkill -KILL -s "$pid"
wait "$pid" 2> /dev/null
resume 1
compare "run until periodic, killed after cycle 1" reference-periodic.csv 1e-10
if cmp -s reference-periodicity.csv "$results/periodicity.csv"; then
  echo "ok: periodicity.csv identical ($(grep -o 'Periodic after [0-9]* cardiac cycles' resume.log))"
else
  echo "FAIL: periodicity.csv differs"; diff reference-periodicity.csv "$results/periodicity.csv" | head
  failures=$((failures + 1))
fi
# The same with a deformable wall (Wall model = cmm, a soft membrane, an
# RCR of Rd C = 2 T): the checkpoint holds the wall's displacement and the
# cycle start holds the wall's pressure, which the surrogate-Newton step
# shoots; killed after cycle 1 on 2 ranks and resumed on 2.
sed -e 's|outlet: RCR 121 1.5e-4 1212 0|outlet: RCR 121 1.65e-3 1212 0|' \
    -e 's/^  subsection Mesh$/  subsection Wall\n    set Wall model = cmm\n    set Young'"'"'s modulus = 1e6\n    set Thickness = 0.05\n  end\n\n  subsection Mesh/' \
    periodic.prm > run.prm
grep -q "Wall model = cmm" run.prm && grep -q "RCR 121 1.65e-3" run.prm ||
  { echo "could not edit the prm for cmm"; exit 1; }
mpirun -np 2 "$kessel" run run.prm > ref.log 2>&1 || { tail ref.log; exit 1; }
grep -q "Periodic after" ref.log || { echo "the cmm run did not end periodic"; tail ref.log; exit 1; }
cp "$results/outlets.csv" reference-cmm.csv
cp "$results/periodicity.csv" reference-cmm-periodicity.csv
launch 2
wait_for "$results/checkpoint-50.bin" 120 run.log
pkill -KILL -s "$pid"
wait "$pid" 2> /dev/null
resume 2
compare "cmm run until periodic, killed after cycle 1" reference-cmm.csv 1e-10
if cmp -s reference-cmm-periodicity.csv "$results/periodicity.csv" &&
   grep -q "wall_volume" "$results/steps.csv"; then
  echo "ok: cmm periodicity.csv identical ($(grep -o 'Periodic after [0-9]* cardiac cycles' resume.log))"
else
  echo "FAIL: cmm periodicity.csv differs"; diff reference-cmm-periodicity.csv "$results/periodicity.csv" | head
  failures=$((failures + 1))
fi
exit $failures
