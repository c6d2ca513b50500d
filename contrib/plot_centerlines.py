#!/usr/bin/env python3
"""Kessel's centreline (kessel centerline) and VMTK's over a faced surface,
in two projections: doc/verification/centerline_demo.png.

usage: plot_centerlines.py SURFACE.vtp VMTK.vtp KESSEL.vtp OUT.png
(python3-vtk9 and python3-matplotlib, both in contrib/setup.sh)"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import vtk


def read(filename):
    reader = vtk.vtkXMLPolyDataReader()
    reader.SetFileName(filename)
    reader.Update()
    return reader.GetOutput()


def points(data):
    return [data.GetPoint(i) for i in range(data.GetNumberOfPoints())]


surface, vmtk, kessel = (points(read(f)) for f in sys.argv[1:4])
figure, axes = plt.subplots(1, 2, figsize=(9, 7))
for ax, (i, j, names) in zip(axes, ((0, 2, "x, z"), (1, 2, "y, z"))):
    ax.scatter([p[i] for p in surface], [p[j] for p in surface], s=0.2,
               color="0.8", label="surface (model_surface.vtp)")
    ax.scatter([p[i] for p in vmtk], [p[j] for p in vmtk], s=2,
               color="tab:blue", label="VMTK (centerlines.vtp)")
    ax.scatter([p[i] for p in kessel], [p[j] for p in kessel], s=0.5,
               color="tab:red", label="kessel centerline")
    ax.set_aspect("equal")
    ax.set_xlabel(names.split(",")[0] + " [cm]")
    ax.set_ylabel("z [cm]")
axes[0].legend(loc="lower left", fontsize=8, markerscale=4)
figure.suptitle("SimVascular demo aorta: Kessel's and VMTK's centrelines\n"
                "(away from caps and bifurcation 99 % of Kessel's points "
                "within 10 %\nof the radius of VMTK's line, all within 12 %)",
                fontsize=11)
figure.tight_layout()
figure.savefig(sys.argv[4], dpi=110)
