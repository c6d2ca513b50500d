#!/usr/bin/python3
"""Figures of `kessel periodicity --cohort` (called by `--plot`).

usage: plot_cohort.py DIR [TOLERANCE]

Reads DIR/cohort.csv and DIR/cohort_outlets.csv and writes
- DIR/cohort_time_constants.png: the tau/T range of every model's outlets
  as a bar and the model time constant (mean tau/T) as a cross, coloured by
  category and sorted (Pfaller et al. 2021, Figure 6);
- DIR/cohort_errors.png: the largest asymptotic error of every model's
  stored cycle against its mean tau/T, with the tolerance: the models above
  the line were stopped before they were periodic;
- DIR/cohort_cycles.png: the cycles a start from rest needs,
  -(tau/T) ln(TOLERANCE), against tau/T (the paper's Figure 7 line), with
  every model of the cohort on it and the cycles its stored state still
  needs.
Models of resistance outlets only (tau = 0) are drawn at the left edge of
the logarithmic axes.
"""
import csv
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def read(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def main(directory, tolerance):
    models = [r for r in read(os.path.join(directory, "cohort.csv"))
              if not r["error"]]
    categories = sorted({r["category"] for r in models})
    colour = {c: "C%d" % (i % 10) for i, c in enumerate(categories)}
    floor = 1e-3  # where tau/T = 0 (resistance only) is drawn

    def tau(r, key="tau_over_T_mean"):
        return max(float(r[key]), floor)

    # Figure 6: tau/T ranges, sorted by the model time constant.
    ranked = sorted(models, key=lambda r: float(r["tau_over_T_mean"]))
    fig, ax = plt.subplots(figsize=(11, 4.5))
    for i, r in enumerate(ranked):
        c = colour[r["category"]]
        ax.semilogy([i, i], [tau(r, "tau_over_T_min"),
                             tau(r, "tau_over_T_max")], "-", color=c, lw=3)
        ax.semilogy([i], [tau(r)], "x", color="k", ms=4)
    for cat in categories:
        ax.plot([], [], "-", lw=3, color=colour[cat], label=cat)
    ax.plot([], [], "x", color="k", label="model time constant (mean)")
    ax.axhline(1 / math.log(2), color="grey", ls=":",
               label="tau/T = 1/ln 2 (cyclic error understates)")
    ax.set_xticks(range(len(ranked)))
    ax.set_xticklabels([r["model"] for r in ranked], rotation=90, fontsize=5)
    ax.set_ylabel("outlet tau / T")
    ax.set_title("Time constants of %d VMR models (bar: range over the "
                 "outlets)" % len(models))
    ax.grid(True, which="both", axis="y", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "cohort_time_constants.png"), dpi=150)

    # Asymptotic error of the stored cycle against tau/T.
    fig, ax = plt.subplots(figsize=(7, 4.8))
    for cat in categories:
        mine = [r for r in models if r["category"] == cat]
        ax.loglog([tau(r) for r in mine],
                  [100 * max(float(r["asymptotic_error_max"]), 1e-4)
                   for r in mine], "o", color=colour[cat], ms=4, label=cat)
    ax.axhline(100 * tolerance, color="k", ls="--",
               label="%g %% (periodic below)" % (100 * tolerance))
    late = sum(1 for r in models if r["periodic"] != "yes")
    ax.set_xlabel("model time constant tau/T (mean over outlets)")
    ax.set_ylabel("largest asymptotic error of the stored cycle (%)")
    ax.set_title("%d of %d stored simulations are not periodic" %
                 (late, len(models)))
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "cohort_errors.png"), dpi=150)

    # Cycles from rest (the Figure 7 line) and still needed.
    fig, ax = plt.subplots(figsize=(7, 4.8))
    x = [10 ** (k / 20.) for k in range(-60, 41)]
    ax.semilogx(x, [-t * math.log(tolerance) for t in x], "k-",
                label="from rest: -(tau/T) ln %g" % tolerance)
    for cat in categories:
        mine = [r for r in models if r["category"] == cat]
        ax.semilogx([tau(r) for r in mine],
                    [float(r["cycles_from_rest"]) for r in mine], "o",
                    color=colour[cat], ms=4, label=cat)
        needed = [r for r in mine if float(r["cycles_needed"]) > 0]
        ax.semilogx([tau(r) for r in needed],
                    [float(r["cycles_needed"]) for r in needed], "^",
                    mfc="none", color=colour[cat], ms=5)
    ax.plot([], [], "^", mfc="none", color="k",
            label="still needed from the stored state")
    ax.set_xlabel("model time constant tau/T (mean over outlets)")
    ax.set_ylabel("cardiac cycles to %g %%" % (100 * tolerance))
    ax.set_yscale("symlog", linthresh=10)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "cohort_cycles.png"), dpi=150)


if __name__ == "__main__":
    if len(sys.argv) not in (2, 3):
        sys.exit(__doc__)
    main(sys.argv[1], float(sys.argv[2]) if len(sys.argv) == 3 else 0.01)
