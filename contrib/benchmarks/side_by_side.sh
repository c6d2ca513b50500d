#!/bin/sh
# Kessel and svMultiPhysics side by side (issue 20): each case is one
# mesh-complete folder and one svMultiPhysics solver.xml (parabolic inflow
# with the flux imposed, no-slip walls, RCR outlets, backflow 0.2,
# spectral radius 0.5, Newton and linear solves to TOL), run by
# svMultiPhysics and by `kessel run solver.xml` on the same mesh and
# inputs, STEPS steps from rest on 1 and 2 ranks. Prints per code and rank
# count: seconds per step by the code's own clock over steps 2..STEPS
# (svMultiPhysics: histor.dat's clock; Kessel: its step lines), seconds
# per step of the whole run (start-up, mesh reading and the first step
# included), Newton
# iterations per step, linear iterations per step (svMultiPhysics: its
# fsils NS solver's lsIt of histor.dat; Kessel: FGMRES), the peak memory
# of the largest process, and Kessel's s/step as a fraction of
# svMultiPhysics'.
#
# Cases (CASES, default "pipe cylinder tree aorta"):
#   pipe      data/svfsi-pipe-rcr's own mesh (2.4k nodes), RCR 121/1.5e-4/1212
#   cylinder  the built-in cylinder R 1, L 30 at CYLINDER_EDGE (default
#             0.145, about 29k nodes; 0.041: about 1.04 million)
#   tree      pulmonary-like: the built-in tree, 8 outlets, RCR 2000 /
#             1.333e-5 / 15000 each (tau = 0.2 s, T = 1 s), edge 0.15
#   aorta     the SimVascular demo aorta remeshed at AORTA_EDGE (default
#             0.11 cm, about 100k nodes), its RCRs; aorta300k: edge 0.075
# Steps of 0.005 s (aorta: 0.00294 s), TOL 1e-4 (the issue's tolerance).
# REBUILD="every step" runs Kessel with that Linear solver / Rebuild
# preconditioner rule (the case converted by `kessel convert`); default:
# solver.xml itself, with Kessel's default rule (when slower).
#
# NPS (default "1 2") lists the rank counts; KEEP=dir keeps each run's log
# there (Kessel's ends with its timer: setup, assembly, preconditioner,
# linear solve, output).
#
# Needs the peer binary svmultiphysics from the project's reference
# collection (../shared/peers/bin beside the clone, or SVMP=path); without
# it only Kessel runs. No test uses it.
#
#   sh contrib/benchmarks/side_by_side.sh [build/kessel]
set -e
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
kessel=$(realpath "${1:-$source_dir/build/kessel}")
svmp=${SVMP:-$source_dir/../shared/peers/bin/svmultiphysics}
if [ ! -x "$svmp" ]; then
  echo "svmultiphysics not found ($svmp): Kessel alone (set SVMP to compare)" >&2
  svmp=""
fi
steps=${STEPS:-10}
tol=${TOL:-1e-4}
cases=${CASES:-pipe cylinder tree aorta}
nps=${NPS:-1 2}
rebuild=${REBUILD:-}
data=$source_dir/data
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 KESSEL_NO_RUN_HEADER=1

# solver.xml for mesh-complete/ in the current directory: DT, INLET face,
# then "face Rp C Rd" per outlet on stdin; every face with "wall" in its
# name is a wall.
write_xml() {
  dt=$1 inlet=$2
  {
    cat <<EOF
<?xml version="1.0" encoding="UTF-8" ?>
<svMultiPhysicsFile version="0.1">
<GeneralSimulationParameters>
  <Continue_previous_simulation> false </Continue_previous_simulation>
  <Number_of_spatial_dimensions> 3 </Number_of_spatial_dimensions>
  <Number_of_time_steps> $steps </Number_of_time_steps>
  <Time_step_size> $dt </Time_step_size>
  <Spectral_radius_of_infinite_time_step> 0.50 </Spectral_radius_of_infinite_time_step>
  <Searched_file_name_to_trigger_stop> STOP_SIM </Searched_file_name_to_trigger_stop>
  <Save_results_to_VTK_format> false </Save_results_to_VTK_format>
  <Name_prefix_of_saved_VTK_files> result </Name_prefix_of_saved_VTK_files>
  <Increment_in_saving_VTK_files> 1000 </Increment_in_saving_VTK_files>
  <Start_saving_after_time_step> 1 </Start_saving_after_time_step>
  <Increment_in_saving_restart_files> 100000 </Increment_in_saving_restart_files>
  <Convert_BIN_to_VTK_format> false </Convert_BIN_to_VTK_format>
  <Verbose> true </Verbose>
  <Warning> false </Warning>
  <Debug> false </Debug>
</GeneralSimulationParameters>
<Add_mesh name="msh" >
  <Mesh_file_path> mesh-complete/mesh-complete.mesh.vtu </Mesh_file_path>
EOF
    for f in mesh-complete/mesh-surfaces/*.vtp; do
      n=$(basename "$f" .vtp)
      printf '  <Add_face name="%s">\n    <Face_file_path> %s </Face_file_path>\n  </Add_face>\n' "$n" "$f"
    done
    cat <<EOF
</Add_mesh>
<Add_equation type="fluid" >
  <Coupled> true </Coupled>
  <Min_iterations> 1 </Min_iterations>
  <Max_iterations> 10 </Max_iterations>
  <Tolerance> $tol </Tolerance>
  <Backflow_stabilization_coefficient> 0.2 </Backflow_stabilization_coefficient>
  <Density> 1.06 </Density>
  <Viscosity model="Constant" >
    <Value> 0.04 </Value>
  </Viscosity>
  <Output type="B_INT" >
    <Pressure> true </Pressure>
    <Velocity> true </Velocity>
  </Output>
  <LS type="NS" >
    <Linear_algebra type="fsils" >
      <Preconditioner> fsils </Preconditioner>
    </Linear_algebra>
    <Max_iterations> 10 </Max_iterations>
    <NS_GM_max_iterations> 3 </NS_GM_max_iterations>
    <NS_CG_max_iterations> 500 </NS_CG_max_iterations>
    <Tolerance> $tol </Tolerance>
    <NS_GM_tolerance> $tol </NS_GM_tolerance>
    <NS_CG_tolerance> $tol </NS_CG_tolerance>
    <Krylov_space_dimension> 50 </Krylov_space_dimension>
  </LS>
  <Add_BC name="$inlet" >
    <Type> Dir </Type>
    <Time_dependence> Unsteady </Time_dependence>
    <Temporal_values_file_path> inflow.flow </Temporal_values_file_path>
    <Profile> Parabolic </Profile>
    <Impose_flux> true </Impose_flux>
  </Add_BC>
EOF
    while read -r name rp c rd; do
      printf '  <Add_BC name="%s" >\n    <Type> Neu </Type>\n    <Time_dependence> RCR </Time_dependence>\n    <RCR_values>\n      <Proximal_resistance> %s </Proximal_resistance>\n      <Capacitance> %s </Capacitance>\n      <Distal_resistance> %s </Distal_resistance>\n      <Distal_pressure> 0.0 </Distal_pressure>\n      <Initial_pressure> 0.0 </Initial_pressure>\n    </RCR_values>\n  </Add_BC>\n' "$name" "$rp" "$c" "$rd"
    done
    for f in mesh-complete/mesh-surfaces/*wall*.vtp; do
      printf '  <Add_BC name="%s" >\n    <Type> Dir </Type>\n    <Time_dependence> Steady </Time_dependence>\n    <Value> 0.0 </Value>\n  </Add_BC>\n' "$(basename "$f" .vtp)"
    done
    echo "</Add_equation>"
    echo "</svMultiPhysicsFile>"
  } > solver.xml
}

builtin_mesh() { # MODEL EDGE [extra Built-in model lines]
  model=$1 edge=$2
  shift 2
  { echo "subsection Built-in model"; echo "  set Model = $model"
    for line in "$@"; do echo "  set $line"; done
    echo "end"; echo "subsection Meshing"; echo "  set Edge size = $edge"
    echo "  set Elements per circle = 36"; echo "end"; } > mesh.prm
  "$kessel" mesh "$model" --parameters mesh.prm --format mesh-complete \
    --output mesh-complete | head -1
}

prepare() { # CASE: mesh-complete/, inflow.flow, solver.xml in $work/CASE
  mkdir -p "$work/$1" && cd "$work/$1"
  case $1 in
    pipe)
      ln -s "$data/svfsi-pipe-rcr/mesh-complete" mesh-complete
      cp "$data/svfsi-pipe-rcr/lumen_inlet.flow" inflow.flow
      echo "lumen_outlet 121 1.5e-4 1212" | write_xml 0.005 lumen_inlet ;;
    cylinder)
      builtin_mesh cylinder "${CYLINDER_EDGE:-0.145}" "Radius = 1" "Length = 30"
      cp "$data/svfsi-pipe-rcr/lumen_inlet.flow" inflow.flow
      echo "outlet 121 1.5e-4 1212" | write_xml 0.005 inlet ;;
    tree)
      builtin_mesh tree 0.15 "Radius = 1" "Length = 10" "Daughter radius = 0.35" \
        "Daughter length = 3" "Daughter angle = 70" "Tree outlets = 8"
      cp "$data/svfsi-pipe-rcr/lumen_inlet.flow" inflow.flow
      for f in mesh-complete/mesh-surfaces/outlet*.vtp; do
        echo "$(basename "$f" .vtp) 2000 1.333e-5 15000"
      done | write_xml 0.005 inlet ;;
    aorta|aorta300k)
      edge=${AORTA_EDGE:-0.11}
      [ "$1" = aorta300k ] && edge=0.075
      "$kessel" mesh "$data/simvascular-demo/model_surface.vtp" \
        --face-names "$data/simvascular-demo/demo.mdl" --edge-size "$edge" --remesh \
        --format mesh-complete --output mesh-complete | head -1
      # svMultiPhysics' inflow: the flux u.n (negative into the model).
      awk 'BEGIN { n = 0 } { t[n] = $1; q[n] = -$2; ++n }
           END { print n, 10; for (i = 0; i < n; ++i) print t[i], q[i] }' \
        "$data/simvascular-demo/inflow.flow" > inflow.flow
      printf 'cap_right_iliac 90 8e-4 1200\ncap_aorta_2 100 4e-4 1100\n' |
        write_xml 0.00294 cap_aorta ;;
    *) echo "unknown case $1" >&2; exit 2 ;;
  esac
}

printf '%-9s %-6s %5s %8s %8s %8s %8s %9s %9s %6s\n' case code ranks nodes s/step run-s/st Newton linear peak-MiB ratio
for c in $cases; do
  prepare "$c"
  nodes=$(grep -ao 'NumberOfPoints="[0-9]*"' mesh-complete/mesh-complete.mesh.vtu | head -1 | tr -dc 0-9)
  for np in $nps; do
    svmp_time="" svmp_step=""
    if [ -n "$svmp" ]; then
      rm -rf "$np-procs"
      start=$(date +%s.%N)
      /usr/bin/time -f "%M" -o mem.txt mpirun --bind-to none -np "$np" "$svmp" solver.xml > svmp.log 2>&1 ||
        { echo "svMultiPhysics failed on $c:"; tail -5 svmp.log; }
      end=$(date +%s.%N)
      [ -n "${KEEP:-}" ] && mkdir -p "$KEEP" && cp svmp.log "$KEEP/$c-np$np-svmp.log"
      svmp_time=$(echo "$start $end $steps" | awk '{ printf "%.4f", ($2 - $1) / $3 }')
      svmp_step=$(awk '$1 == "NS" { split($2, k, "-"); t[k[1] + 0] = $3 }
        END { n = 0; for (i in t) if (i + 0 > n) n = i + 0; printf "%.4f", (t[n] - t[1]) / (n - 1) }' "$np-procs/histor.dat")
      awk -v c="$c" -v np="$np" -v n="$nodes" -v s="$svmp_step" -v run="$svmp_time" -v mem="$(tail -1 mem.txt)" -v steps="$steps" '
        $1 == "NS" { newton++; gsub(/\[|\]/, " "); split($0, f, " "); lin += f[8] }
        END { printf "%-9s %-6s %5d %8d %8.3f %8.3f %8.2f %9.1f %9.0f %6s\n", c, "svMP", np, n, s, run, newton / steps, lin / steps, mem / 1024, "" }' \
        "$np-procs/histor.dat"
    fi
    input=solver.xml
    if [ -n "$rebuild" ]; then
      # The same case through `kessel convert`, with the preconditioner's
      # rebuild rule set.
      "$kessel" convert solver.xml --output kessel.prm > convert.log 2>&1 ||
        { echo "kessel convert failed on $c:"; tail -5 convert.log; exit 1; }
      sed -i "s/^  subsection Nonlinear solver\$/  subsection Linear solver\n    set Rebuild preconditioner = $rebuild\n  end\n  subsection Nonlinear solver/" kessel.prm
      grep -q "Rebuild preconditioner = $rebuild" kessel.prm ||
        { echo "could not set the rebuild rule in kessel.prm"; exit 1; }
      input=kessel.prm
    fi
    start=$(date +%s.%N)
    /usr/bin/time -f "%M" -o mem.txt mpirun --bind-to none -np "$np" "$kessel" run "$input" > kessel.log 2>&1 ||
      { echo "Kessel failed on $c:"; tail -5 kessel.log; }
    end=$(date +%s.%N)
    [ -n "${KEEP:-}" ] && mkdir -p "$KEEP" && cp kessel.log "$KEEP/$c-np$np-kessel.log"
    kessel_time=$(echo "$start $end $steps" | awk '{ printf "%.4f", ($2 - $1) / $3 }')
    awk -v c="$c" -v np="$np" -v n="$nodes" -v run="$kessel_time" -v mem="$(tail -1 mem.txt)" -v ref="$svmp_step" -v steps="$steps" '
      /^ +[0-9]+ +[0-9.e-]+ +[0-9]+ +[0-9]+ / { newton += $3; lin += $4; if ($1 > 1) { wall += $NF; m++ } }
      END { s = wall / m; r = ref == "" ? "" : sprintf("%.2f", s / ref)
            printf "%-9s %-6s %5d %8d %8.3f %8.3f %8.2f %9.1f %9.0f %6s\n", c, "Kessel", np, n, s, run, newton / steps, lin / steps, mem / 1024, r }' kessel.log
  done
  cd "$work"
done
