#!/bin/sh
# `Linear solver / Rebuild preconditioner = when slower` (the default: the
# AMG hierarchies and the Schur complement approximation kept over time
# steps) on parameters/rcr-pipe.prm, 60 steps:
# - its outlet histories equal those of a rebuild at every step within
#   1e-6 relative (both solve every step to the Newton tolerance 1e-4; only
#   the preconditioner differs, and with it the iterates);
# - a run sent SIGTERM in the middle (a checkpoint of whatever step it is
#   at, usually with a preconditioner built some steps before) and resumed
#   writes the same outlets.csv, byte for byte, as the uninterrupted run:
#   the checkpoint holds what that preconditioner was built from, and the
#   resumed run builds the same one (without that, measured: 1.4e-10
#   relative four steps after the resume).
# usage: preconditioner_reuse.sh KESSEL
set -u
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$source_dir/parameters/rcr-pipe.prm" "$source_dir/parameters/pipe_inflow.flow" "$dir/"
cd "$dir" || exit 1
results=rcr-pipe-results
failures=0
# prm NAME REBUILD: rcr-pipe.prm, 60 steps.
prm() {
  sed -e 's/set Number of time steps   = 300/set Number of time steps = 60/' \
      -e 's/    set Fields every = 25/    set Fields every = 0/' \
      -e "s/^  subsection Mesh\$/  subsection Linear solver\n    set Rebuild preconditioner = $2\n  end\n\n  subsection Mesh/" \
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

# SIGTERM once steps.csv has 25 rows (the header and 24 steps).
rm -rf "$results"
"$kessel" run reuse.prm > run.log 2>&1 &
pid=$!
i=0
while [ "$(cat "$results/steps.csv" 2> /dev/null | wc -l)" -lt 25 ] && [ $i -lt 6000 ]; do
  sleep 0.02; i=$((i + 1))
done
kill -TERM "$pid"
wait "$pid"
status=$?
if [ $status -ne 3 ]; then
  echo "FAIL: SIGTERM: exit code $status, not 3"; tail -5 run.log; exit 1
fi
echo "ok: $(grep -o 'Interrupted by a signal at step [0-9]*' run.log)"
"$kessel" run reuse.prm --resume > resume.log 2>&1 ||
  { echo "the resumed run failed:"; tail -20 resume.log; exit 1; }
if cmp -s reuse.csv "$results/outlets.csv"; then
  echo "ok: interrupted, resumed: outlets.csv identical to the uninterrupted run's"
else
  echo "FAIL: interrupted, resumed: outlets.csv differs"
  sh "$source_dir/tests/cli/compare_csv.sh" reuse.csv "$results/outlets.csv" 0
  failures=$((failures + 1))
fi
exit $failures
