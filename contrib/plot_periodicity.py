#!/usr/bin/python3
"""Plots of `kessel periodicity` results (called by `--plot`).

usage: plot_periodicity.py DIR

Reads DIR/periodicity.csv and DIR/periodic_pressure.csv and writes
- DIR/periodicity_errors.png: asymptotic and cyclic pressure errors per cycle
  and outlet on a log axis, with the tolerance (as in Pfaller et al. 2021);
- DIR/periodic_pressure.png: the last cycle's outlet pressures against the
  periodic pressure of each outlet's 0D model driven by that cycle's flow
  (none for coronary outlets).
Pressures are converted from dyn/cm^2 to mmHg for the axes.
"""
import csv
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

DYN_PER_MMHG = 1333.22


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def num(text):
    """A CSV number; NaN for an empty cell (a quantity not computed)."""
    return float(text) if text else float("nan")


def main(directory):
    rows = read(os.path.join(directory, "periodicity.csv"))
    outlets = sorted({r["outlet"] for r in rows})

    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, name in enumerate(outlets):
        mine = [r for r in rows if r["outlet"] == name]
        cycles = [int(r["cycle"]) for r in mine]
        colour = "C%d" % (i % 10)
        ax.semilogy(cycles, [num(r["asymptotic_error"]) for r in mine],
                    "-o", color=colour, ms=3, label=name + " asymptotic")
        cyc = [(int(r["cycle"]), float(r["cyclic_error"]))
               for r in mine if r["cyclic_error"]]
        if cyc:
            ax.semilogy(*zip(*cyc), "--", color=colour, lw=1,
                        label=name + " cyclic")
    ax.set_xlabel("cardiac cycle")
    ax.set_ylabel("pressure error (fraction)")
    ax.grid(True, which="both", alpha=0.3)
    if len(outlets) <= 6:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "periodicity_errors.png"), dpi=150)

    pressure = read(os.path.join(directory, "periodic_pressure.csv"))
    t = [float(r["time"]) for r in pressure]
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for i, name in enumerate(outlets):
        colour = "C%d" % (i % 10)
        ax.plot(t, [num(r["p_" + name]) / DYN_PER_MMHG for r in pressure],
                "-", color=colour, label=name)
        # Coronary outlets have no pointwise periodic state (empty cells).
        ax.plot(t, [num(r["p_%s_periodic" % name]) / DYN_PER_MMHG
                    for r in pressure], ":", color=colour)
    ax.set_xlabel("time [s]")
    ax.set_ylabel("pressure [mmHg] (dotted: periodic state)")
    ax.grid(True, alpha=0.3)
    if len(outlets) <= 10:
        ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "periodic_pressure.png"), dpi=150)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
