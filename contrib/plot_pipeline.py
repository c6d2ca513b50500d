#!/usr/bin/python3
"""Plots of a `kessel pipeline` report (called by the pipeline).

usage: plot_pipeline.py REPORT_DIR

Reads REPORT_DIR/cycles.csv and REPORT_DIR/convergence.csv and writes
- asymptotic_error.png: the largest asymptotic error over the outlets per
  cycle (log axis) for each start, with the 1 % line;
- outlet_pressures.png: each outlet's cycle-mean pressure (mmHg);
- convergence.png: cycles to the periodic state per initial condition
  (pressure and flow criteria), like Pfaller et al. (2021), Fig. 9.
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


def main(report):
    rows = read(os.path.join(report, "cycles.csv"))
    conditions = list(dict.fromkeys(r["initial_condition"] for r in rows))
    outlets = list(dict.fromkeys(r["outlet"] for r in rows))

    # The largest asymptotic error over the outlets, per start and cycle.
    fig, ax = plt.subplots(figsize=(7, 4.5))
    for c in conditions:
        cycles = sorted({int(r["cycle"]) for r in rows
                         if r["initial_condition"] == c})
        worst = [max(float(r["asymptotic_error"]) for r in rows
                     if r["initial_condition"] == c and int(r["cycle"]) == n)
                 for n in cycles]
        ax.plot([n + 1 for n in cycles], [100.0 * e for e in worst],
                "--" if "newton" in c else "-", marker="o", markersize=4,
                label=c)
    ax.axhline(1.0, color="grey", linewidth=0.8)
    ax.set_yscale("log")
    ax.set_xlabel("cardiac cycle")
    ax.set_ylabel("largest asymptotic error over the outlets (%)")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(report, "asymptotic_error.png"), dpi=120)
    plt.close(fig)

    # Cycle-mean pressure of each outlet, one panel per outlet.
    fig, axes = plt.subplots(len(outlets), 1, sharex=True,
                             figsize=(7, 1.8 + 1.6 * len(outlets)))
    if len(outlets) == 1:
        axes = [axes]
    for ax, o in zip(axes, outlets):
        for c in conditions:
            data = [r for r in rows
                    if r["initial_condition"] == c and r["outlet"] == o]
            ax.plot([int(r["cycle"]) + 1 for r in data],
                    [float(r["mean_pressure"]) / DYN_PER_MMHG for r in data],
                    "--" if "newton" in c else "-", marker="o", markersize=3,
                    label=c)
        ax.set_ylabel(f"{o}\n(mmHg)", fontsize=8)
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=7, ncol=3)
    axes[-1].set_xlabel("cardiac cycle")
    fig.tight_layout()
    fig.savefig(os.path.join(report, "outlet_pressures.png"), dpi=120)
    plt.close(fig)

    summary = read(os.path.join(report, "convergence.csv"))
    fig, ax = plt.subplots(figsize=(5, 3.5))
    x = range(len(summary))
    for shift, key, label in ((-0.2, "cycles_pressure", "pressure"),
                              (0.2, "cycles_flow", "flow")):
        ax.bar([i + shift for i in x],
               [max(0, int(r[key])) for r in summary], width=0.4,
               label=label)
    ax.set_xticks(list(x))
    ax.set_xticklabels([r["initial_condition"] for r in summary],
                       rotation=30, ha="right")
    ax.set_ylabel("cycles to the periodic state")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(report, "convergence.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
