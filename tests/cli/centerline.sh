#!/bin/sh
# `kessel centerline` without VMTK: the SimVascular demo aorta's faced
# surface gives a centreline in VMTK's layout that kessel network reads,
# and the same in mm from the surface in mm; the 1D model built from it
# (Initial condition / Centerline file left empty: computed by the run and
# written to <Output directory>/centerline.vtp) gives outlet mean pressures
# within 1 % of the 1D model built from VMTK's centreline; bad geometry
# fails naming the face (an unknown inlet, an open surface).
# usage: centerline.sh KESSEL
set -u
kessel=$1
data=${KESSEL_DATA:?KESSEL_DATA must point at the data directory}
demo=$data/simvascular-demo
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1

"$kessel" centerline "$demo/model_surface.vtp" --face-names "$demo/demo.mdl" \
  --output "$dir/cl/centerline.vtp" > "$dir/log" 2>&1 ||
  { cat "$dir/log"; fail "kessel centerline"; }
grep -q "inlet cap_aorta, 2 outlets, 3 branches" "$dir/log" ||
  { cat "$dir/log"; fail "the demo aorta's centreline: inlet, outlets, branches"; }
/usr/bin/python3 - "$dir/cl/centerline.vtp" <<'PY' || fail "VMTK's arrays"
import sys, vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()
d = r.GetOutput().GetPointData()
for name in ("BranchId", "BifurcationId", "CenterlineId", "Path",
             "CenterlineSectionArea", "CenterlineSectionNormal",
             "MaximumInscribedSphereRadius"):
    assert d.GetArray(name) is not None, name
assert d.GetArray("CenterlineId").GetNumberOfComponents() == 2
PY
cat > "$dir/net.prm" <<PRM
subsection Reduced models
  set Inflow file = $demo/inflow.flow
  set Outlet conditions = cap_right_iliac: RCR 90 8e-4 1200 0; cap_aorta_2: RCR 100 4e-4 1100 0
end
PRM
"$kessel" network "$dir/cl/centerline.vtp" --caps "$demo/model_surface.vtp" \
  --face-names "$demo/demo.mdl" --parameters "$dir/net.prm" --output "$dir/net" > "$dir/log" 2>&1 ||
  { cat "$dir/log"; fail "kessel network of the computed centreline"; }
[ -s "$dir/net/model.in" ] || fail "no model.in from the computed centreline"

# The same surface in mm: the centreline comes back in mm (10 times the cm
# one's Path).
/usr/bin/python3 - "$demo/model_surface.vtp" "$dir/mm.vtp" <<'PY' || fail "mm surface"
import sys, vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()
t = vtk.vtkTransform(); t.Scale(10, 10, 10)
f = vtk.vtkTransformPolyDataFilter(); f.SetInputData(r.GetOutput()); f.SetTransform(t); f.Update()
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName(sys.argv[2]); w.SetInputData(f.GetOutput()); w.Write()
PY
"$kessel" centerline "$dir/mm.vtp" --face-names "$demo/demo.mdl" \
  --length-unit mm --output "$dir/mm-centerline.vtp" > "$dir/log" 2>&1 ||
  { cat "$dir/log"; fail "kessel centerline in mm"; }
/usr/bin/python3 - "$dir/cl/centerline.vtp" "$dir/mm-centerline.vtp" <<'PY' || fail "the mm centreline is not 10 times the cm one"
import sys, vtk
def largest(f, name):
    r = vtk.vtkXMLPolyDataReader(); r.SetFileName(f); r.Update()
    return r.GetOutput().GetPointData().GetArray(name).GetRange()[1]
for name, power in (("Path", 1), ("MaximumInscribedSphereRadius", 1),
                    ("CenterlineSectionArea", 2)):
    cm, mm = largest(sys.argv[1], name), largest(sys.argv[2], name)
    assert abs(mm / cm / 10**power - 1) < 1e-2, (name, cm, mm)
PY

# 1D models from VMTK's and from Kessel's centreline: outlet mean pressures.
sed -e "s|\.\./data|$data|g" -e "s|^set Output directory.*|set Output directory = $dir/vmtk|" \
  "$(dirname "$0")/../../parameters/pipeline-demo-aorta.prm" > "$dir/vmtk.prm"
sed -e "s|^set Output directory.*|set Output directory = $dir/kessel|" \
    -e "s|set Centerline file.*|set Centerline file =|" "$dir/vmtk.prm" > "$dir/kessel.prm"
for run in vmtk kessel; do
  "$kessel" map "$dir/$run.prm" > "$dir/$run.log" 2>&1 ||
    { cat "$dir/$run.log"; fail "kessel map ($run centreline)"; }
done
grep -q "no Centerline file; computed from the mesh" "$dir/kessel.log" ||
  fail "the run did not say it computed the centreline"
[ -s "$dir/kessel/centerline.vtp" ] || fail "no <Output directory>/centerline.vtp"
for outlet in cap_right_iliac cap_aorta_2; do
  a=$(grep -E "^  $outlet " "$dir/vmtk.log" | tail -1 | awk '{print $4}')
  b=$(grep -E "^  $outlet " "$dir/kessel.log" | tail -1 | awk '{print $4}')
  [ -n "$a" ] && [ -n "$b" ] || fail "no mean pressure of $outlet"
  awk -v a="$a" -v b="$b" 'BEGIN { d = (b - a) / a; if (d < 0) d = -d; exit !(d <= 0.01) }' ||
    fail "$outlet mean pressure $b (Kessel's centreline) vs $a (VMTK's): more than 1 %"
done

# Bad geometry: the message names what is wrong.
"$kessel" centerline "$demo/model_surface.vtp" --face-names "$demo/demo.mdl" \
  --inlet nope --output "$dir/x.vtp" > "$dir/log" 2>&1 && fail "an unknown inlet was accepted"
grep -q "no inlet cap 'nope'; the caps are: cap_aorta, cap_right_iliac, cap_aorta_2" "$dir/log" ||
  { cat "$dir/log"; fail "unknown inlet message"; }
/usr/bin/python3 - "$demo/model_surface.vtp" "$dir/open.vtp" <<'PY' || fail "open surface"
import sys, vtk
r = vtk.vtkXMLPolyDataReader(); r.SetFileName(sys.argv[1]); r.Update()
t = vtk.vtkThreshold(); t.SetInputData(r.GetOutput())
t.SetInputArrayToProcess(0, 0, 0, 1, "ModelFaceID")
t.SetLowerThreshold(1); t.SetUpperThreshold(4); t.Update()   # cap_aorta_2 (5) gone
g = vtk.vtkGeometryFilter(); g.SetInputConnection(t.GetOutputPort()); g.Update()
w = vtk.vtkXMLPolyDataWriter(); w.SetFileName(sys.argv[2]); w.SetInputData(g.GetOutput()); w.Write()
PY
printf '1 wall_aorta wall\n2 wall_right_iliac wall\n3 cap_aorta cap\n4 cap_right_iliac cap\n' > "$dir/open.txt"
"$kessel" centerline "$dir/open.vtp" --face-names "$dir/open.txt" \
  --output "$dir/x.vtp" > "$dir/log" 2>&1 && fail "an open surface was accepted"
grep -q "The surface is not closed: edges of only one triangle on wall_aorta" "$dir/log" ||
  { cat "$dir/log"; fail "open surface message"; }
echo OK
