#!/bin/sh
# Broken inputs across every format Kessel reads: parameter files, inflow
# tables, meshes, centrelines, svZeroDSolver JSON, svOneDSolver .in,
# outlet histories (CSV) and their BC.json. Each is made from a shipped
# example by one defect. Every run must
# - exit non-zero, by itself (no signal) and within 60 s (the 3D cases fail
#   before the first time step),
# - say what is wrong: the message names the file and the item,
# - leave the results already in its output directory as they were.
# usage: bad_inputs.sh KESSEL
set -u
kessel=$1
source_dir=$(cd "$(dirname "$0")/../.." && pwd)
data=${KESSEL_DATA:-$source_dir/data}
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cd "$dir" || exit 1
failures=0
cases=0

# expect TITLE RESULTS_DIR "MESSAGE1" "MESSAGE2" -- COMMAND...: the command
# fails cleanly, stderr holds both messages (fixed strings), and
# RESULTS_DIR/outlets.csv (seeded before the run) is unchanged.
expect() {
  title=$1 results=$2 first=$3 second=$4
  shift 5
  cases=$((cases + 1))
  mkdir -p "$results"
  echo "previous results" > "$results/outlets.csv"
  start=$(date +%s)
  timeout 60 "$@" > stdout.txt 2> stderr.txt
  status=$?
  elapsed=$(($(date +%s) - start))
  if [ $status -eq 0 ]; then
    echo "FAIL: $title: the run succeeded"; failures=$((failures + 1)); return
  fi
  if [ $status -eq 124 ] || [ $status -ge 128 ]; then
    echo "FAIL: $title: exit status $status (timeout or signal)"
    tail -5 stderr.txt; failures=$((failures + 1)); return
  fi
  for m in "$first" "$second"; do
    if ! grep -qF -- "$m" stderr.txt; then
      echo "FAIL: $title: the message does not name '$m':"; cat stderr.txt
      failures=$((failures + 1)); return
    fi
  done
  if [ "$(cat "$results/outlets.csv")" != "previous results" ]; then
    echo "FAIL: $title: the existing results were overwritten"
    failures=$((failures + 1)); return
  fi
  echo "ok: $title (exit $status, ${elapsed} s): $(grep -m1 . stderr.txt | grep -v '^Kessel ' || sed -n 2p stderr.txt)"
}

# ---- 3D parameter files, from parameters/rcr-pipe.prm -----------------------
cp "$source_dir/parameters/rcr-pipe.prm" "$source_dir/parameters/pipe_inflow.flow" .
out=rcr-pipe-results
edit() { # edit NAME SED-SCRIPT: NAME.prm from rcr-pipe.prm
  sed "$2" rcr-pipe.prm > "$1.prm"
}
edit unknown 's/set Time step              = 0.01/set Time stepp = 0.01/'
expect "prm: unknown entry" $out unknown.prm "Time stepp" -- "$kessel" run unknown.prm
edit wrongtype 's/set Time step              = 0.01/set Time step = fast/'
expect "prm: wrong type" $out wrongtype.prm "Time step" -- "$kessel" run wrongtype.prm
edit range 's/set Backflow stabilization = 0.2/set Backflow stabilization = -3/'
expect "prm: out of range" $out range.prm "Backflow stabilization" -- "$kessel" run range.prm
edit subsection 's/  subsection Nonlinear solver/  subsection Nonlinear solvers/'
expect "prm: unknown subsection" $out subsection.prm "Nonlinear solvers" -- "$kessel" run subsection.prm
edit noface 's/set Face                       = inlet/set Face = inflow_cap/'
expect "prm: missing face name" $out noface.prm "inflow_cap" -- "$kessel" run noface.prm
edit two 's/outlet: RCR 121 1.5e-4 1212 0/outlet: RCR 121 1.5e-4 1212 0; outlet: RCR 1 1 1 0/'
expect "prm: a boundary with two conditions" $out two.prm "'outlet' has two conditions" -- "$kessel" run two.prm
edit none 's/outlet: RCR 121 1.5e-4 1212 0//'
expect "prm: a boundary with no condition" $out none.prm "'outlet' of the 3D mesh (inlet inlet) has no outlet condition (none is given)" -- "$kessel" run none.prm
edit ghost 's/outlet: RCR 121 1.5e-4 1212 0/outlet: RCR 121 1.5e-4 1212 0; ghost: RCR 1 1e-4 1 0/'
expect "prm: a condition for no boundary" $out ghost.prm "'ghost'" -- "$kessel" run ghost.prm
# Results that cannot be written: found before the mesh is built. (A
# directory made read-only would do for a user; root, as in CI, may write
# there anyway, so a path through a regular file stands in for it.)
touch afile
edit unwritable 's|^set Output directory = rcr-pipe-results|set Output directory = afile/results|'
expect "prm: output directory cannot be written" $out unwritable.prm "Cannot write into the output directory 'afile/results'" -- "$kessel" run unwritable.prm
if grep -q "3D mesh" stdout.txt; then
  echo "FAIL: the unwritable output directory was found only after the mesh"; failures=$((failures + 1))
fi
if [ "$(id -u)" -ne 0 ]; then
  mkdir -p readonly && chmod 555 readonly
  edit readonly 's|^set Output directory = rcr-pipe-results|set Output directory = readonly/results|'
  expect "prm: read-only output directory" $out readonly.prm "Cannot write into the output directory 'readonly/results'" -- "$kessel" run readonly.prm
fi
edit shortrcr 's/outlet: RCR 121 1.5e-4 1212 0/outlet: RCR 121 1.5e-4/'
expect "prm: RCR with too few values" $out shortrcr.prm "RCR" -- "$kessel" run shortrcr.prm
edit negc 's/outlet: RCR 121 1.5e-4 1212 0/outlet: RCR 121 -1.5e-4 1212 0/'
expect "prm: negative capacitance" $out negc.prm "capacitances must be positive" -- "$kessel" run negc.prm
edit noinflow 's/set File                       = pipe_inflow.flow/set File = nothere.flow/'
expect "prm: missing inflow file" $out noinflow.prm "nothere.flow" -- "$kessel" run noinflow.prm
awk 'NR == 5 { print "0.9 -10" } { print }' pipe_inflow.flow > backwards.flow
edit backwards 's/set File                       = pipe_inflow.flow/set File = backwards.flow/'
expect "inflow table: time not increasing" $out backwards.flow "must increase" -- "$kessel" run backwards.prm
expect "prm: missing parameter file" $out nothere.prm "does not exist" -- "$kessel" run nothere.prm

# ---- meshes ---------------------------------------------------------------
mesh() { # mesh NAME SOURCE
  sed "s|    set Source = cylinder|    set Source = $2|" rcr-pipe.prm > "$1.prm"
}
mesh nomesh nothere.msh
expect "mesh: missing file" $out nothere.msh "does not exist" -- "$kessel" run nomesh.prm
printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n$Elements\n1\n1 4 2 1 1 1 2 3 4\n$EndElements\n' > untagged.msh
mesh untagged untagged.msh
expect "mesh: untagged faces" $out untagged.msh "physical surfaces" -- "$kessel" run untagged.prm
printf '$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$PhysicalNames\n4\n2 1 "inlet"\n2 2 "outlet"\n2 3 "wall"\n3 4 "fluid"\n$EndPhysicalNames\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n$Elements\n5\n1 2 2 1 1 1 2 3\n2 2 2 2 2 1 2 4\n3 2 2 3 3 2 3 4\n4 2 2 3 3 1 3 4\n5 4 2 4 4 2 1 3 4\n$EndElements\n' > inverted.msh
mesh inverted inverted.msh
expect "mesh: inverted element" $out inverted.msh "inverted" -- "$kessel" run inverted.prm
echo "not a mesh" > garbage.msh
mesh garbage garbage.msh
expect "mesh: not a gmsh file" $out garbage.msh "syntax error" -- "$kessel" run garbage.prm

# ---- centrelines --------------------------------------------------------------
demo=$data/simvascular-demo
# python3-vtk9 is one of the set-up packages (contrib/setup.sh).
/usr/bin/python3 - "$demo/centerlines.vtp" <<'EOF' || { echo "FAIL: python3 with vtk is needed"; exit 1; }
import sys, vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()
c = vtk.vtkPolyData(); c.DeepCopy(r.GetOutput())
c.GetPointData().RemoveArray('BranchId'); c.GetCellData().RemoveArray('BranchId')
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName('nobranch.vtp'); w.SetInputData(c); w.Write()
# The grouped layout without its Blanking array.
g = vtk.vtkIntArray(); g.SetName('GroupIds')
for i in range(c.GetNumberOfCells()): g.InsertNextValue(0)
c.GetCellData().AddArray(g)
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName('noblanking.vtp'); w.SetInputData(c); w.Write()
EOF
expect "centreline: no BranchId (kessel network)" net nobranch.vtp "BranchId" -- \
  "$kessel" network nobranch.vtp --caps "$demo/model_surface.vtp" --output net
cat rcr-pipe.prm | sed 's/^  set Backflow stabilization = 0.2/  set Backflow stabilization = 0.2\n  subsection Initial condition\n    set Type = 1d\n    set Centerline file = nobranch.vtp\n  end/' > oned_start.prm
expect "centreline: no BranchId (1d initial condition)" $out nobranch.vtp "BranchId" -- "$kessel" run oned_start.prm
expect "centreline: grouped layout without Blanking" net noblanking.vtp "'CenterlineIds'" -- \
  "$kessel" network noblanking.vtp --caps "$demo/model_surface.vtp" --output net
expect "centreline: missing file" net nothere.vtp "does not exist" -- \
  "$kessel" network nothere.vtp --output net

# ---- svZeroDSolver JSON ---------------------------------------------------
zerod=$data/svzerod/cases/steadyFlow_R_R.json
jedit() { # jedit NAME PYTHON-STATEMENT (on d)
  /usr/bin/python3 -c "import json; d = json.load(open('$zerod')); $2; json.dump(d, open('$1.json', 'w'))"
}
printf '{"simulation_parameters": {' > malformed.json
expect "0D JSON: malformed" zd malformed.json "not valid JSON" -- "$kessel" run malformed.json zd/outlets.csv
jedit undefbc "d['vessels'][0]['boundary_conditions']['outlet'] = 'NOPE'"
expect "0D JSON: undefined boundary condition" zd undefbc.json "'NOPE'" -- "$kessel" run undefbc.json zd/outlets.csv
jedit negr "d['vessels'][0]['zero_d_element_values']['R_poiseuille'] = -5"
expect "0D JSON: negative resistance" zd negr.json "R_poiseuille" -- "$kessel" run negr.json zd/outlets.csv
jedit bctype "d['boundary_conditions'][0]['bc_type'] = 'WEIRD'"
expect "0D JSON: unknown bc_type" zd bctype.json "'WEIRD'" -- "$kessel" run bctype.json zd/outlets.csv
jedit jtype "d['simulation_parameters']['number_of_time_pts_per_cardiac_cycle'] = 'ten'"
expect "0D JSON: wrong type" zd jtype.json "number_of_time_pts_per_cardiac_cycle" -- "$kessel" run jtype.json zd/outlets.csv
jedit novessels "del d['vessels']"
expect "0D JSON: no vessels" zd novessels.json "novessels.json" -- "$kessel" run novessels.json zd/outlets.csv

expect "0D: output directory cannot be written" zd "'afile/zd'" "Cannot write into the output directory" -- "$kessel" run "$zerod" --until-periodic --output afile/zd

# ---- svOneDSolver .in -----------------------------------------------------
oned=$data/svoned/cases/02_simpleArtery_Resistance.in
sed 's/^OUTPUT TEXT/OUTPUTX TEXT/' "$oned" > card.in
expect "1D .in: unknown card" od card.in "OUTPUTX" -- "$kessel" run card.in --output od
sed 's/^SEGMENT ARTERY 0 20.0 50 0 1 /SEGMENT ARTERY 0 20.0 50 0 7 /' "$oned" > node.in
expect "1D .in: undefined node" od node.in "node 7" -- "$kessel" run node.in --output od
sed 's/^MATERIAL MAT1/MATERIAL MATX/' "$oned" > material.in
expect "1D .in: undefined material" od material.in "'MAT1'" -- "$kessel" run material.in --output od
sed 's/RESISTANCE RESTABLE/RESISTANCE NOTABLE/' "$oned" > table.in
expect "1D .in: undefined data table" od table.in "'NOTABLE'" -- "$kessel" run table.in --output od
sed 's/ 2.0 2.0 0.0 MAT1/ 2.0 abc 0.0 MAT1/' "$oned" > number.in
expect "1D .in: not a number" od number.in "'abc'" -- "$kessel" run number.in --output od
expect "1D .in: missing file" od nothere.in "nothere.in" -- "$kessel" run nothere.in --output od

# ---- outlet histories and BC.json (kessel periodicity) -----------------------
printf '{"period_s": 1.0, "rcr": {"out": {"Rp": 100, "C": 1e-4, "Rd": 1000, "Po": 0}}}' > bc.json
awk 'BEGIN { print "time,Q_out,p_out"; for (i = 0; i <= 40; ++i) printf "%g,%g,%g\n", i / 20, 1 + i % 3, 1000 + i }' > good.csv
awk 'BEGIN { print "time,Q_other,p_other"; for (i = 0; i <= 40; ++i) printf "%g,1,1000\n", i / 20 }' > missing.csv
expect "CSV: missing column" pe missing.csv "Q_<outlet>" -- "$kessel" periodicity missing.csv bc.json --output pe
awk 'BEGIN { print "time,Q_out,p_out"; for (i = 0; i <= 40; ++i) printf "%g,1,1000\n", (i == 7 ? 0.1 : i / 20) }' > backwards.csv
expect "CSV: time not increasing" pe backwards.csv "must increase" -- "$kessel" periodicity backwards.csv bc.json --output pe
printf 'time,Q_out,p_out\n0,1,1000\n0.05,x,1000\n' > text.csv
expect "CSV: not a number" pe text.csv "text.csv" -- "$kessel" periodicity text.csv bc.json --output pe
printf '{"period_s": 1.0, "rcr": {"out": {"Rp": 100, "C": 0, "Rd": 1000}}}' > zeroc.json
expect "BC.json: zero capacitance" pe zeroc.json "C > 0" -- "$kessel" periodicity good.csv zeroc.json --output pe
printf '{"period_s": 1.0, "rcr": {"out": {"Rp": 100, "C": 1e-4}}}' > nord.json
expect "BC.json: missing Rd" pe nord.json "Rd" -- "$kessel" periodicity good.csv nord.json --output pe
printf '{"period_s": 1.0, "resistance": {"out": {"R": -5, "Po": 0}}}' > negr.json
expect "BC.json: negative resistance" pe negr.json "R >= 0" -- "$kessel" periodicity good.csv negr.json --output pe
printf '{"period_s": 1.0, "coronary": {"out": {"Ra1": 1e5, "Rv1": 1e5, "Ca": 1e-7, "Cc": 1e-6}}}' > nora2.json
expect "BC.json: coronary without Ra2" pe nora2.json "Ra2" -- "$kessel" periodicity good.csv nora2.json --output pe
printf '{"period_s": 1.0, "rcr": {"out": {"Rp": 100, "C": 1e-4, "Rd": 1000}}, "resistance": {"out": {"R": 5}}}' > twice.json
expect "BC.json: outlet in two blocks" pe twice.json "two boundary conditions" -- "$kessel" periodicity good.csv twice.json --output pe
mkdir -p emptycohort
expect "cohort: no models" pe emptycohort "no <model>_bc.json" -- "$kessel" periodicity --cohort emptycohort --output pe

# ---- outlet condition files (rcrt.dat, resistance.dat, JSON), from rcr-pipe.prm --
ofile() { # ofile NAME FILE [FACES-FILE]: NAME.prm reads its outlets from FILE
  sed -e "s|  set Outlet conditions      = outlet: RCR 121 1.5e-4 1212 0|  set Outlet conditions file = $2|" rcr-pipe.prm > "$1.prm"
  [ -z "${3:-}" ] || sed -i "s|  set Outlet conditions file = $2|&\n  set Outlet faces file = $3|" "$1.prm"
}
printf '2\n2\noutlet\n121\n1.5e-4\n0.0 0.0\n1.0 0.0\n' > short_rcrt.dat
ofile rcrt_short short_rcrt.dat
expect "rcrt.dat: a block with a missing value" $out short_rcrt.dat:6 "expected Rd" -- "$kessel" run rcrt_short.prm
printf '2\n2\noutlet\n121\nlots\n1212\n0.0 0.0\n1.0 0.0\n' > word_rcrt.dat
ofile rcrt_word word_rcrt.dat
expect "rcrt.dat: not a number" $out word_rcrt.dat:5 "'lots'" -- "$kessel" run rcrt_word.prm
printf '2\n2\n121\n1.5e-4\n1212\n0.0 0.0\n1.0 0.0\n' > unnamed_rcrt.dat
ofile rcrt_unnamed unnamed_rcrt.dat
expect "rcrt.dat: no names and no outlet face list" $out unnamed_rcrt.dat "outlet face list" -- "$kessel" run rcrt_unnamed.prm
printf 'outlet\nsecond_outlet\n' > two_faces
ofile rcrt_count unnamed_rcrt.dat two_faces
expect "rcrt.dat: blocks and face names disagree" $out "1 outlet blocks" "names 2 faces" -- "$kessel" run rcrt_count.prm
printf 'elsewhere\n' > wrong_face
ofile rcrt_ghost unnamed_rcrt.dat wrong_face
expect "rcrt.dat: a face the mesh lacks" $out unnamed_rcrt.dat:2 "'elsewhere' is not an outlet cap" -- "$kessel" run rcrt_ghost.prm
printf '2\n2\n121\n1.5e-4\n1212\n0.0 0.0\n0.5\n' > pd_rcrt.dat
printf 'outlet\n' > outlets
ofile rcrt_pd pd_rcrt.dat
expect "rcrt.dat: a broken Pd line" $out pd_rcrt.dat:7 "'t Pd'" -- "$kessel" run rcrt_pd.prm
printf 'outlet 1000\nother\n' > bad_resistance.dat
ofile resistance_bad bad_resistance.dat
expect "resistance.dat: a line without R" $out bad_resistance.dat:2 "face R [Pd]" -- "$kessel" run resistance_bad.prm
printf '{"rcr": {"outlet": {"Rp": 121, "C": 1.5e-4}}}' > nord_bcs.json
ofile json_nord nord_bcs.json
expect "outlet JSON: missing Rd" $out nord_bcs.json "\"Rd\" is missing" -- "$kessel" run json_nord.prm
sed -e 's|  set Outlet conditions      = outlet: RCR 121 1.5e-4 1212 0|&\n  set Outlet conditions file = nord_bcs.json|' rcr-pipe.prm > both.prm
expect "prm: inline and file outlet conditions" $out both.prm "both Outlet conditions and Outlet conditions file" -- "$kessel" run both.prm
edit unit 's/    set Source = cylinder/    set Source = cylinder\n    set Length unit = inch/'
expect "prm: unknown length unit" $out unit.prm "Length unit" -- "$kessel" run unit.prm

# ---- svMultiPhysics solver.xml ------------------------------------------------
svmp=$data/svfsi-pipe-rcr/solver.xml
echo "<svMultiPhysicsFile><unclosed>" > broken.xml
expect "solver.xml: not XML" $out broken.xml "not an XML file" -- "$kessel" run broken.xml
sed 's/<Add_equation type="fluid" >/<Add_equation type="struct" >/' "$svmp" > struct.xml
expect "solver.xml: not a fluid case" $out struct.xml "'struct'" -- "$kessel" convert struct.xml --output struct.prm
sed 's|<Add_BC name="lumen_outlet" >|<Add_BC name="lumen_outflow" >|' "$svmp" > ghostbc.xml
expect "solver.xml: a condition for no face" $out ghostbc.xml "lumen_outflow" -- "$kessel" convert ghostbc.xml --output ghostbc.prm
sed 's|<Time_dependence> RCR </Time_dependence>|<Time_dependence> Coupled </Time_dependence>|' "$svmp" > coupled.xml
expect "solver.xml: an unsupported outlet" $out coupled.xml "'coupled'" -- "$kessel" convert coupled.xml --output coupled.prm

echo "$cases broken inputs, $failures failures"
[ "$cases" -ge 25 ] || { echo "FAIL: fewer than 25 cases"; exit 1; }
exit $failures
