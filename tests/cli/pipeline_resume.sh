#!/bin/sh
# `kessel pipeline --resume` (parameters/pipeline-bifurcation.prm, the 1d
# start, a 3D checkpoint every 5 steps):
# - killed (SIGKILL) during its 1D stage, after the 1D run's checkpoint of
#   cycle 2, and resumed: the 1D run continues from that checkpoint;
# - killed during its 3D stage, after the 3D checkpoint of step 10, and
#   resumed: the 3D run continues from it, the 1D stage is not repeated
#   (on 1 rank, and on 2 ranks: within 1e-6 of the 1-rank run);
# - resumed once more after it finished: nothing is recomputed (no mesh is
#   built) and the report is rewritten the same;
# - with the finished start's outlets.csv cut short: that start is redone;
# - with the parameters changed: the start runs anew, not from the old
#   checkpoints;
# - the mesh is made once (mesh/mesh.bin) and read by each resume; a
#   damaged mesh.bin or other meshing parameters mesh again;
# each time report/cycles.csv and convergence.csv's cycle counts, and the
# 3D outlets.csv, equal the uninterrupted run's within 1e-10 relative.
# usage: pipeline_resume.sh KESSEL
set -u
kessel=$1
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
. "$source_dir/tests/cli/wait_for.sh"
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }
cp "$source_dir/parameters/pipe_inflow.flow" .
sed -e 's/set Initial condition = compare/set Initial condition = 1d/' \
    -e 's/^  subsection Mesh$/  subsection Checkpoint\n    set Steps between checkpoints = 5\n  end\n\n  subsection Mesh/' \
    "$source_dir/parameters/pipeline-bifurcation.prm" > p.prm
grep -q "Steps between checkpoints = 5" p.prm || { echo "could not edit the prm"; exit 1; }
results=pipeline-bifurcation-results

# same NAME: the report and the 3D history equal the reference's.
same() {
  ok=1
  for f in report/cycles.csv 1d/outlets.csv; do
    sh "$source_dir/tests/cli/compare_csv.sh" "reference/$f" "$results/$f" 1e-10 ||
      { fail "$1: $f differs from the uninterrupted run's"; ok=0; }
  done
  cut -d, -f1-3 reference/report/convergence.csv > a.csv
  cut -d, -f1-3 "$results/report/convergence.csv" > b.csv
  cmp -s a.csv b.csv || { fail "$1: convergence.csv cycle counts differ"; ok=0; }
  [ $ok = 1 ] && echo "ok: $1: report and outlets.csv equal the uninterrupted run's"
}
# killed_after FILE LOG: runs the pipeline in the background, kills its
# process group with SIGKILL once FILE exists.
killed_after() {
  setsid "$kessel" pipeline p.prm > "$2" 2>&1 &
  pid=$!
  wait_for "$1" 120 "$2"
  pkill -KILL -s "$pid"
  wait "$pid" 2> /dev/null
}

"$kessel" pipeline p.prm > ref.log 2>&1 || { tail -30 ref.log; exit 1; }
cp -r "$results" reference
cycles=$(awk -F, 'NR == 2 { print $2 }' reference/report/convergence.csv)
echo "reference: periodic by pressure after $cycles cycle(s)"
grep -q "checkpoint-10.bin" ref.log || { echo "no 3D checkpoint of step 10"; tail ref.log; exit 1; }

# 1. Killed in the 1D stage.
rm -rf "$results"
killed_after "$results/1d/initial/checkpoint-400.bin" kill1.log
if [ -f "$results/1d/initial/start.bin" ] || grep -q "1D-to-3D map" kill1.log; then
  fail "the 1D stage ended before the kill"
fi
"$kessel" pipeline p.prm --resume > resume1.log 2>&1 || { tail -30 resume1.log; exit 1; }
grep -q "interrupted before its first 3D checkpoint" resume1.log ||
  fail "the resume did not see the interrupted 1D stage"
if grep -q "Resuming from .*1d/initial/checkpoint-[0-9]*.bin" resume1.log; then
  echo "ok: the 1D run $(grep -o 'Resuming from .*initial/checkpoint-[0-9]*.bin' resume1.log | sed 's|from .*/|from |')"
else
  fail "the 1D run did not continue from its checkpoint"
fi
grep -q "^Mesh: read from $results/mesh/mesh.bin" resume1.log ||
  fail "the resume meshed again"
same "killed in the 1D stage"

# 2. Killed in the 3D stage.
rm -rf "$results"
killed_after "$results/1d/checkpoint-10.bin" kill2.log
grep -q "^Results in" kill2.log && fail "the 3D run ended before the kill"
"$kessel" pipeline p.prm --resume > resume2.log 2>&1 || { tail -30 resume2.log; exit 1; }
if grep -q "Resuming from .*1d/checkpoint-[0-9]*.bin" resume2.log; then
  echo "ok: the 3D run $(grep -o 'Resuming from .*1d/checkpoint-[0-9]*.bin' resume2.log | sed 's|from .*/|from |')"
else
  fail "the 3D run did not continue from its checkpoint"
fi
grep -q "1D model:" resume2.log && fail "the 1D stage was computed again"
same "killed in the 3D stage"

# 2b. The same on 2 ranks (the decisions are rank 0's, broadcast): equal
# to the 1-rank run within 1e-6 (round-off of the partition).
rm -rf "$results"
setsid mpirun -np 2 --oversubscribe "$kessel" pipeline p.prm > kill2b.log 2>&1 &
pid=$!
wait_for "$results/1d/checkpoint-10.bin" 120 kill2b.log
pkill -KILL -s "$pid"
wait "$pid" 2> /dev/null
mpirun -np 2 --oversubscribe "$kessel" pipeline p.prm --resume > resume2b.log 2>&1 ||
  { tail -30 resume2b.log; exit 1; }
if grep -q "Resuming from .*1d/checkpoint-[0-9]*.bin" resume2b.log &&
   sh "$source_dir/tests/cli/compare_csv.sh" reference/1d/outlets.csv "$results/1d/outlets.csv" 1e-6; then
  echo "ok: killed in the 3D stage on 2 ranks, resumed on 2: outlets.csv within 1e-6 of the 1-rank run"
else
  fail "2 ranks: the resumed pipeline"
fi

# 3. Finished: nothing recomputed.
cp "$results/report/cycles.csv" before.csv
"$kessel" pipeline p.prm --resume > resume3.log 2>&1 || { tail -30 resume3.log; exit 1; }
if grep -q "outputs are intact: not recomputed" resume3.log && ! grep -q "^Mesh" resume3.log &&
   ! grep -q "Newton" resume3.log; then
  echo "ok: a finished pipeline resumed computes nothing"
else
  fail "a finished start was recomputed"; tail -20 resume3.log
fi
cmp -s before.csv "$results/report/cycles.csv" || fail "the rewritten report differs"

# 4. A damaged output: that start is redone; a damaged mesh.bin: meshed
# again.
head -5 "$results/1d/outlets.csv" > cut.csv && mv cut.csv "$results/1d/outlets.csv"
head -c 1000 "$results/mesh/mesh.bin" > cut.bin && mv cut.bin "$results/mesh/mesh.bin"
"$kessel" pipeline p.prm --resume > resume4.log 2>&1 || { tail -30 resume4.log; exit 1; }
grep -q "outlets.csv changed since: it runs anew" resume4.log ||
  fail "the damaged outlets.csv was not found"
grep -q "mesh.bin is damaged: meshed again" resume4.log ||
  fail "the damaged mesh.bin was not found"
same "outlets.csv damaged"

# 5. Other parameters (and edge size): the old checkpoints and mesh are not
# used.
rm -rf "$results"
killed_after "$results/1d/checkpoint-10.bin" kill5.log
sed -e 's/set Periodicity tolerance            = 0.01/set Periodicity tolerance            = 0.02/' \
    -e 's/set Edge size           = 0.35/set Edge size           = 0.4/' p.prm > q.prm
cmp -s p.prm q.prm && { echo "could not edit the tolerance"; exit 1; }
grep -q "set Edge size           = 0.4" q.prm || { echo "could not edit the edge size"; exit 1; }
mv q.prm p.prm
"$kessel" pipeline p.prm --resume > resume5.log 2>&1 || { tail -30 resume5.log; exit 1; }
if grep -q "changed since its run: it runs anew" resume5.log && ! grep -q "Resuming from" resume5.log; then
  echo "ok: with other parameters the start runs anew"
else
  fail "changed parameters were not noticed"
fi
grep -q "mesh.bin was made from other meshing parameters" resume5.log ||
  fail "the changed edge size did not mesh again"
exit $failures
