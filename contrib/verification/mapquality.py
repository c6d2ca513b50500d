#!/usr/bin/python3
"""Map quality: pressure and flow along a centreline path for the 3D
periodic state and for the 3D fields mapped by the 1D starts.

usage: mapquality.py RESULTS_DIR CENTERLINE.vtp [TRUTH_START [MAPPED]]
  RESULTS_DIR: the output of `kessel pipeline ... --initial-condition
  compare` (or any pipeline runs with 1d starts and a run of TRUTH_START,
  default zero, that ended periodic).
  MAPPED: the starts whose maps are compared, comma separated (default
  1d,1d+calibrated; those without RESULTS_DIR/START/initial/map.vtu are
  left out).
writes doc/verification/map_quality.png and prints a table.

The mapped fields are RESULTS_DIR/START/initial/map.vtu. The periodic 3D truth
is the last field of RESULTS_DIR/TRUTH_START/solution.pvd at a whole
number of cycles (phase 0, as the map). Stations along CenterlineId 0 of
the centreline, about every 1.5 cm: the plane through the station normal
to the centreline cuts each field; the connected piece nearest to the
station gives Q = integral of u.n dA (cm^3/s) and the area-averaged
pressure. By construction a mapped field carries its centreline state: its
pressure at a node is the pressure of the node's centreline point and
its flux through each section is scaled to the flow there, so the mapped
curves are the 1D start's curves sampled by the 3D mesh (1d: the 1D
solution; 1d+calibrated: the rigid network's flows and pressures).
"""
import json
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

from common import DYN_PER_MMHG, plt, read_csv, save


def read(path):
    reader = (vtk.vtkXMLPUnstructuredGridReader() if path.endswith(".pvtu")
              else vtk.vtkXMLUnstructuredGridReader())
    reader.SetFileName(path)
    reader.Update()
    return reader.GetOutput()


def section(grid, origin, normal):
    """Flow and mean pressure through the section at origin."""
    plane = vtk.vtkPlane()
    plane.SetOrigin(origin)
    plane.SetNormal(normal)
    cut = vtk.vtkCutter()
    cut.SetInputData(grid)
    cut.SetCutFunction(plane)
    # The cut's polygons (and a parallel field's pieces) share no points
    # until merged: without this the connected piece nearest to the
    # station is a single polygon.
    clean = vtk.vtkCleanPolyData()
    clean.SetInputConnection(cut.GetOutputPort())
    clean.ToleranceIsAbsoluteOn()
    clean.SetAbsoluteTolerance(1e-6)
    conn = vtk.vtkPolyDataConnectivityFilter()
    conn.SetInputConnection(clean.GetOutputPort())
    conn.SetExtractionModeToClosestPointRegion()
    conn.SetClosestPoint(origin)
    calc = vtk.vtkArrayCalculator()
    calc.SetInputConnection(conn.GetOutputPort())
    calc.AddVectorArrayName("velocity")
    calc.SetFunction("dot(velocity,%.17g*iHat+%.17g*jHat+%.17g*kHat)" %
                     tuple(normal))
    calc.SetResultArrayName("un")
    integrate = vtk.vtkIntegrateAttributes()
    integrate.SetInputConnection(calc.GetOutputPort())
    integrate.Update()
    out = integrate.GetOutput()
    area = vtk_to_numpy(out.GetCellData().GetArray("Area"))[0]
    q = vtk_to_numpy(out.GetPointData().GetArray("un"))[0]
    p = vtk_to_numpy(out.GetPointData().GetArray("pressure"))[0]
    return q, p / area, area


def main(results, centerline, truth_start="zero",
         mapped_starts="1d,1d+calibrated"):
    starts = [m for m in mapped_starts.split(",") if os.path.exists(
        os.path.join(results, m, "initial", "map.vtu"))]
    if not starts:
        sys.exit("no map.vtu of %s in %s" % (mapped_starts, results))
    mapped = [read(os.path.join(results, m, "initial", "map.vtu"))
              for m in starts]
    truth_dir = os.path.join(results, truth_start)
    period = json.load(open(os.path.join(truth_dir,
                                         "outlet_bcs.json")))["period_s"]
    records = [(float(d.get("timestep")), d.get("file")) for d in
               ET.parse(os.path.join(truth_dir, "solution.pvd")).iter(
                   "DataSet")]
    whole = [(t, f) for t, f in records
             if abs(t / period - round(t / period)) < 1e-6 and t > 0]
    t_truth, f_truth = whole[-1]
    truth = read(os.path.join(truth_dir, f_truth))

    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(centerline)
    reader.Update()
    cl = reader.GetOutput()
    ids = vtk_to_numpy(cl.GetPointData().GetArray("CenterlineId"))
    # Points of path 0 in order: the cells of CenterlineId 0 are its lines.
    points = vtk_to_numpy(cl.GetPoints().GetData())
    path = points[ids == 0] if ids.ndim == 1 else points[ids[:, 0] == 1]
    s = np.concatenate([[0.0], np.cumsum(np.linalg.norm(np.diff(path, axis=0),
                                                        axis=1))])
    stations = np.arange(0.5, s[-1] - 0.5, 1.5)
    # Per station: arc, truth's Q and p, then each map's Q and p.
    rows = []
    for st in stations:
        k = int(np.searchsorted(s, st))
        a, b = path[max(k - 2, 0)], path[min(k + 2, len(path) - 1)]
        normal = (b - a) / np.linalg.norm(b - a)
        origin = path[k]
        qt, pt, _ = section(truth, origin, normal)
        row = [st, qt, pt]
        for m in mapped:
            qm, pm, _ = section(m, origin, normal)
            row += [qm, pm]
        rows.append(row)
    rows = np.array(rows)
    print("3D truth: %s at t = %g s (%d cycles); mapped: %s"
          % (os.path.join(truth_start, f_truth), t_truth,
             round(t_truth / period),
             ", ".join(m + "/initial/map.vtu" for m in starts)))
    print("\n| arc length (cm) | Q 3D periodic | " +
          " | ".join("Q " + m for m in starts) + " | p 3D periodic (mmHg) | " +
          " | ".join("p %s (mmHg)" % m for m in starts) + " |")
    print("|---" * (3 + 2 * len(starts)) + "|")
    for r in rows:
        q = [r[1]] + [r[3 + 2 * j] for j in range(len(starts))]
        p = [r[2]] + [r[4 + 2 * j] for j in range(len(starts))]
        print("| %.1f | " % r[0] + " | ".join("%.2f" % v for v in q) +
              " | " + " | ".join("%.2f" % (v / DYN_PER_MMHG) for v in p) +
              " |")
    # Flow differences against the cycle-mean inflow (at phase 0 the flow
    # itself may be near zero).
    history = read_csv(os.path.join(truth_dir, "outlets.csv"))
    inflow = min(np.mean([float(r[c]) for r in history])
                 for c in history[0] if c.startswith("Q_"))
    print()
    for j, m in enumerate(starts):
        dq = np.abs(rows[:, 1] - rows[:, 3 + 2 * j]).max()
        dp = np.abs(rows[:, 2] - rows[:, 4 + 2 * j]) / rows[:, 2]
        print("%s: largest flow difference %.3f cm^3/s (cycle-mean inflow"
              " %.1f cm^3/s); pressure difference %.1f %% on average, %.1f %%"
              " at most" % (m, dq, abs(inflow), 100 * dp.mean(),
                            100 * dp.max()))

    fig, (ax1, ax2) = plt.subplots(2, 1, figsize=(6, 6), sharex=True)
    ax1.plot(rows[:, 0], rows[:, 2] / DYN_PER_MMHG, "o-",
             label="3D periodic state")
    ax2.plot(rows[:, 0], rows[:, 1], "o-", label="3D periodic state")
    for j, (m, style) in enumerate(zip(starts, ["s--", "^:", "v-."])):
        ax1.plot(rows[:, 0], rows[:, 4 + 2 * j] / DYN_PER_MMHG, style,
                 label="mapped by the %s start" % m)
        ax2.plot(rows[:, 0], rows[:, 3 + 2 * j], style,
                 label="mapped by the %s start" % m)
    ax1.set_ylabel("section pressure (mmHg)")
    ax1.legend()
    ax1.grid(alpha=0.3)
    ax2.set_xlabel("arc length along centreline path 0 (cm)")
    ax2.set_ylabel("section flow u.n (cm^3/s)")
    ax2.grid(alpha=0.3)
    fig.suptitle("Phase 0: %s" % os.path.basename(os.path.normpath(results)))
    save("map_quality.png", fig)


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    main(*sys.argv[1:])
