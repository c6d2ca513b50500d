#!/bin/sh
# A model with 32 RCR outlets through the whole pipeline on 2 ranks: the
# built-in tree (a trunk with 31 side branches), its outlet conditions from
# an rcrt.dat without face names and the `outlets` list beside it, the
# centreline's 1D model run until periodic, mapped, and the 3D run from
# that start. Checks what must hold whatever the mesh: every outlet is
# coupled and in outlets.csv, the 3D flows conserve mass at every step,
# the 1D model reached its periodic state, and the 3D outlets start near
# their periodic state (the 1d start): within 1.5 % in the first cycle and
# 1 % in the second. (With 5 steps per cycle the first cycle's largest
# error is 1.02 % against the exact periodic mean; it was 0.83 % against
# the 5-point trapezoidal mean of the limit cycle, used before the means
# were exact.)
# usage: many_outlets.sh KESSEL
set -u
kessel=$1
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
failures=0
fail() { echo "FAIL: $*"; failures=$((failures + 1)); }

# Inflow (cm^3/s, into the model, T = 0.1 s) and 32 RCRs of tau = 0.1 s
# (R = 6.8e5 dyn s/cm^5 each: about 80 mmHg at 5 cm^3/s in all).
awk 'BEGIN { for (i = 0; i <= 10; ++i) { t = 0.01 * i
             printf "%.4f %.10g\n", t, 5 + 3 * sin(2 * 3.14159265358979 * t / 0.1) } }' > inflow.flow
awk 'BEGIN { print 2
             for (k = 1; k <= 32; ++k) { print 2; print 68000; print 1.634e-7
                                         print 612000; print "0.0 0.0"; print "1.0 0.0" } }' > rcrt.dat
awk 'BEGIN { for (k = 1; k < 32; ++k) printf "outlet_%02d\n", k; print "outlet_trunk" }' > outlets
cat > tree.prm <<'EOF'
set Model            = navier-stokes
set Output directory = results
subsection Built-in model
  set Model           = tree
  set Radius          = 0.4
  set Length          = 12
  set Daughter radius = 0.1
  set Daughter length = 1.2
  set Daughter angle  = 60
  set Tree outlets    = 32
end
subsection Meshing
  set Edge size           = 0.15
  set Elements per circle = 8
end
subsection Reduced models
  set Time step    = 0.001
  set Element size = 0.1
end
subsection Pipeline
  set Initial condition = 1d
  set Plots             = false
end
subsection Navier-Stokes
  set Time step                        = 0.02
  set Periodicity tolerance            = 0.01
  set Maximum number of cardiac cycles = 2
  set Outlet conditions file           = rcrt.dat
  subsection Mesh
    set Source = tree
  end
  subsection Inflow
    set Face = inlet
    set File = inflow.flow
  end
  subsection Nonlinear solver
    set Relative residual tolerance = 1e-4
  end
end
EOF
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
if ! mpirun --oversubscribe -np 2 "$kessel" pipeline tree.prm > log.txt 2>&1; then
  fail "the pipeline failed:"; tail -20 log.txt; exit 1
fi
csv=results/1d/outlets.csv
caps=$(head -1 $csv | tr , '\n' | grep -c '^Q_outlet')
[ "$caps" -eq 32 ] && echo "ok: 32 outlets in outlets.csv" || fail "$caps outlets in outlets.csv"
# Mass: the cap flows sum to zero (inflow negative) at every step, within
# 1e-6 of the largest inflow (the mapped start, row t = 0, is the 1D
# model's and not divergence free).
awk -F, 'NR <= 2 { next }
  { s = 0; for (j = 2; j <= NF; j += 2) s += $j; if (s < 0) s = -s
    if (-$2 > big) big = -$2; if (s > worst) worst = s }
  END { printf "%s: largest |sum of cap flows| %.1e of the largest inflow\n",
        (worst <= 1e-6 * big ? "ok" : "FAIL"), worst / big; exit worst > 1e-6 * big }' $csv ||
  failures=$((failures + 1))
grep -q "^1D Cycle .*; periodic$" log.txt && echo "ok: the 1D model reached its periodic state" ||
  fail "the 1D model did not reach its periodic state"
# The 3D outlets' asymptotic errors, cycles 0 and 1 (rows of periodicity.csv).
awk -F, 'NR > 1 { n++; e[$2] = ($8 > e[$2]) ? $8 : e[$2] }
  END { ok = n == 64 && e[0] <= 0.015 && e[1] <= 0.01
        printf "%s: %d outlet-cycles, largest asymptotic error %.2f %% (cycle 0), %.2f %% (cycle 1)\n",
        (ok ? "ok" : "FAIL"), n, 100 * e[0], 100 * e[1]
        exit !ok }' results/1d/periodicity.csv ||
  failures=$((failures + 1))
[ "$failures" -eq 0 ] || { tail -30 log.txt; exit 1; }
