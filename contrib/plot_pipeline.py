#!/usr/bin/python3
"""Plots of a `kessel pipeline` report (called by the pipeline).

usage: plot_pipeline.py REPORT_DIR

Reads REPORT_DIR/cycles.csv and REPORT_DIR/convergence.csv and writes
- asymptotic_error.png: the asymptotic error per outlet and cycle (log axis)
  for each initial condition, with the tolerance;
- outlet_pressures.png: the mean outlet pressure per cycle (mmHg);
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
STYLE = {"zero": "-", "steady": "--", "1d": "-."}


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(report):
    rows = read(os.path.join(report, "cycles.csv"))
    conditions = list(dict.fromkeys(r["initial_condition"] for r in rows))
    outlets = list(dict.fromkeys(r["outlet"] for r in rows))
    colours = {o: plt.cm.tab10(i % 10) for i, o in enumerate(outlets)}

    for name, key, scale, label, log in (
        ("asymptotic_error.png", "asymptotic_error", 100.0,
         "asymptotic error (%)", True),
        ("outlet_pressures.png", "mean_pressure", 1.0 / DYN_PER_MMHG,
         "cycle-mean outlet pressure (mmHg)", False),
    ):
        fig, ax = plt.subplots(figsize=(7, 4.5))
        for c in conditions:
            for o in outlets:
                data = [r for r in rows
                        if r["initial_condition"] == c and r["outlet"] == o]
                ax.plot([int(r["cycle"]) + 1 for r in data],
                        [float(r[key]) * scale for r in data],
                        STYLE.get(c, ":"), marker="o", markersize=3,
                        color=colours[o], label=f"{c}: {o}")
        if log:
            ax.set_yscale("log")
        ax.set_xlabel("cardiac cycle")
        ax.set_ylabel(label)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=7, ncol=max(1, len(conditions)))
        fig.tight_layout()
        fig.savefig(os.path.join(report, name), dpi=120)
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
    ax.set_xticklabels([r["initial_condition"] for r in summary])
    ax.set_ylabel("cycles to the periodic state")
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(report, "convergence.png"), dpi=120)
    plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    main(sys.argv[1])
