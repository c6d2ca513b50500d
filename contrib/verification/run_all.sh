#!/bin/sh
# Regenerates every figure of doc/verification.md (into doc/verification/)
# and prints every table, from runs anyone can repeat:
#   sh contrib/verification/run_all.sh [BUILD_DIR] > verification.log
# The three pipeline comparisons (the initialisation table) are the long
# part: about 1 hour for the SimVascular demo aorta, 10 minutes each for
# the built-in models, on 2 MPI ranks (NP, default 2). Set SKIP_PIPELINES=1
# to reuse existing parameters/pipeline-*-results.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=${1:-$here/build}
export KESSEL="$build/kessel"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
py=/usr/bin/python3
cd "$here/contrib/verification"
echo "# machine: $(uname -n), $(nproc) cores, $(uname -sr); kessel $("$KESSEL" --version)"
echo "## 0D"; $py zerod.py
echo "## Periodicity"; $py periodicity.py
echo "## VMR cohort"; $py cohort.py
echo "## 1D"; $py oned.py
echo "## 3D"; $py threed.py "$build"
if [ "${SKIP_PIPELINES:-0}" != 1 ]; then
  for model in aorta bifurcation demo-aorta; do
    (cd "$here/parameters" &&
     mpirun -np "${NP:-2}" "$KESSEL" pipeline "pipeline-$model.prm" \
       --initial-condition compare > "pipeline-$model.log" 2>&1)
  done
fi
echo "## Initialisation"
$py table2.py aorta="$here/parameters/pipeline-aorta-results" \
  bifurcation="$here/parameters/pipeline-bifurcation-results" \
  demo-aorta="$here/parameters/pipeline-demo-aorta-results"
$py mapquality.py "$here/parameters/pipeline-demo-aorta-results" \
  "$here/data/simvascular-demo/centerlines.vtp"
