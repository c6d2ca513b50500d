#!/bin/sh
# Reproducibility: the same input on the same number of ranks gives
# bitwise-identical outlet histories (two runs each on 1 and on 2 MPI
# ranks, 20 steps of parameters/rcr-pipe.prm), and every run records what
# ran: parameters.used.prm beside the results holds the Kessel version and
# git revision, the deal.II version, the rank count and every parameter
# (defaults included), and standard error starts with the same header.
# usage: reproducible.sh KESSEL
set -eu
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$source_dir/parameters/rcr-pipe.prm" "$source_dir/parameters/pipe_inflow.flow" "$dir/"
cd "$dir"
sed -i 's/set Number of time steps   = 300/set Number of time steps = 20/' rcr-pipe.prm
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
for np in 1 2; do
  for run in a b; do
    mpirun -np $np --oversubscribe "$kessel" run rcr-pipe.prm > "log-$np$run.txt" 2> "err-$np$run.txt" ||
      { cat "err-$np$run.txt"; exit 1; }
    cp rcr-pipe-results/outlets.csv "outlets-$np$run.csv"
    used=rcr-pipe-results/parameters.used.prm
    grep -q "^# Kessel .* (git .*), deal.II .*, $np MPI rank" "$used" ||
      { echo "parameters.used.prm lacks the header for $np ranks"; head -3 "$used"; exit 1; }
    grep -q "set Number of time steps *= 20" "$used" ||
      { echo "parameters.used.prm lacks the parameters"; exit 1; }
    grep -q "set Fourier modes *= 10" "$used" ||
      { echo "parameters.used.prm lacks the defaults"; exit 1; }
    head -1 "err-$np$run.txt" | grep -q "^Kessel .* (git .*), deal.II .*, $np MPI rank" ||
      { echo "no run header on standard error"; cat "err-$np$run.txt"; exit 1; }
  done
  test "$(wc -l < "outlets-${np}a.csv")" -eq 22 || { echo "expected 21 samples"; exit 1; }
  if cmp -s "outlets-${np}a.csv" "outlets-${np}b.csv"; then
    echo "$np rank(s): two runs, bitwise-identical outlets.csv ($(wc -l < "outlets-${np}a.csv") lines)"
  else
    echo "$np rank(s): the two runs differ:"; diff "outlets-${np}a.csv" "outlets-${np}b.csv" | head; exit 1
  fi
done
echo "parameters.used.prm and the run header recorded for every run"
