#!/bin/sh
# Mesh convergence of the steady Poiseuille pressure drop on hexahedra and
# tetrahedra, with the symmetric and the Laplacian viscous term (see
# poiseuille_convergence.cc; the tables are in doc/threed.md).
#
#   sh contrib/benchmarks/poiseuille_convergence.sh [build-dir] [--fine]
set -e
build=${1:-build}
cmake --build "$build" --target poiseuille-convergence -j2 > /dev/null
for form in symmetric laplacian; do
  "$build/poiseuille-convergence" $form $2
done
