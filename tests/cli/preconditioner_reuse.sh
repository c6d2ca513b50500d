#!/bin/sh
# `Linear solver / Rebuild preconditioner = when slower` (the AMG
# hierarchies and the Schur complement approximation kept over time steps)
# on parameters/rcr-pipe.prm, 60 steps:
# - its outlet histories equal those of the default rebuild at every step
#   within 1e-6 relative (both solve every step to the Newton tolerance
#   1e-4; only the preconditioner differs, and with it the iterates);
# - a run with a checkpoint every 20 steps, killed after checkpoint-40
#   appeared and resumed, equals the uninterrupted run within 1e-10: every
#   checkpoint makes the next step build a new preconditioner, as the
#   resumed run does, so the two take the same steps.
# usage: preconditioner_reuse.sh KESSEL
set -u
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$source_dir/parameters/rcr-pipe.prm" "$source_dir/parameters/pipe_inflow.flow" "$dir/"
. "$source_dir/tests/cli/wait_for.sh"
cd "$dir" || exit 1
results=rcr-pipe-results
failures=0
# prm NAME REBUILD: rcr-pipe.prm, 60 steps, a checkpoint every 20.
prm() {
  sed -e 's/set Number of time steps   = 300/set Number of time steps = 60/' \
      -e 's/    set Fields every = 25/    set Fields every = 0/' \
      -e "s/^  subsection Mesh\$/  subsection Checkpoint\n    set Steps between checkpoints = 20\n  end\n\n  subsection Linear solver\n    set Rebuild preconditioner = $2\n  end\n\n  subsection Mesh/" \
      rcr-pipe.prm > "$1"
  grep -q "Rebuild preconditioner = $2" "$1" || { echo "could not edit the prm"; exit 1; }
}
compare() { # compare TITLE REFERENCE TOLERANCE
  if sh "$source_dir/tests/cli/compare_csv.sh" "$2" "$results/outlets.csv" "$3"; then
    echo "ok: $1: outlets.csv within $3 relative ($(wc -l < "$2") rows)"
  else
    echo "FAIL: $1"; failures=$((failures + 1))
  fi
}
prm every.prm "every step"
prm reuse.prm "when slower"
"$kessel" run every.prm > every.log 2>&1 || { tail every.log; exit 1; }
cp "$results/outlets.csv" every.csv
rm -rf "$results"
"$kessel" run reuse.prm > reuse.log 2>&1 || { tail reuse.log; exit 1; }
cp "$results/outlets.csv" reuse.csv
compare "when slower against every step" every.csv 1e-6

rm -rf "$results"
"$kessel" run reuse.prm > run.log 2>&1 &
pid=$!
wait_for "$results/checkpoint-40.bin" 120 run.log
kill -KILL "$pid" 2> /dev/null
wait "$pid" 2> /dev/null
"$kessel" run reuse.prm --resume > resume.log 2>&1 ||
  { echo "the resumed run failed:"; tail -20 resume.log; exit 1; }
grep -o "Resuming from .*checkpoint-[0-9]*.bin" resume.log | sed 's|from .*/|from |'
compare "killed after checkpoint-40, resumed" reuse.csv 1e-10
exit $failures
