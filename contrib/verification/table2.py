#!/usr/bin/python3
"""The initialisation table (Pfaller et al. 2021, Table 2) for Kessel's
models, from the reports of `kessel pipeline FILE.prm --initial-condition
compare`.

usage: table2.py NAME=RESULTS_DIR ...
  e.g. table2.py aorta=parameters/pipeline-aorta-results \\
                 demo-aorta=parameters/pipeline-demo-aorta-results
Prints one Markdown table per model and writes
doc/verification/initialisation_cycles.png.

Per start: cycles until every outlet's asymptotic error <= the tolerance
(pressure) and its flow cyclic error too (flow), tau_bar/T (the mean over
the outlets of Rd C / T), the wall time of the start (mesh aside: the
steady solve, or the 1D model, its periodic run and the map), the 3D time,
the cost of one 3D cycle, and the time saved against the zero start.
"""
import os
import sys

import numpy as np

from common import plt, read_csv, save

ORDER = ["zero", "steady", "1d", "zero+newton", "steady+newton",
         "1d+newton"]


def model_table(name, directory):
    report = os.path.join(directory, "report")
    convergence = {r["initial_condition"]: r
                   for r in read_csv(os.path.join(report, "convergence.csv"))}
    stages = {}
    for r in read_csv(os.path.join(report, "stages.csv")):
        stages.setdefault(r["initial_condition"], {})[r["stage"]] = float(
            r["wall_time_s"])
    rows = read_csv(os.path.join(directory, "zero", "periodicity.csv"))
    taus = {r["outlet"]: float(r["tau_over_T"]) for r in rows}
    tau_bar = np.mean(list(taus.values()))
    # The cost of one 3D cycle: the zero start's 3D time per cycle run.
    zero_cycles = len([r for r in rows if r["outlet"] == rows[0]["outlet"]])
    cycle_cost = stages["zero"]["3D until periodic"] / zero_cycles
    print("\n**%s** (%d outlets, tau_bar/T = %.2f, one 3D cycle %.0f s)\n" %
          (name, len(taus), tau_bar, cycle_cost))
    print("| start | cycles (pressure) | cycles (flow) | start (s) |"
          " 3D (s) | total (s) | saved vs zero |")
    print("|---|---|---|---|---|---|---|")
    total_zero = sum(stages["zero"].values())
    result = {}
    for c in ORDER:
        if c not in convergence:
            continue
        s = stages[c]
        total = sum(s.values())
        result[c] = (int(convergence[c]["cycles_pressure"]),
                     int(convergence[c]["cycles_flow"]))
        print("| %s | %s | %s | %.1f | %.0f | %.0f | %.0f %% |" %
              (c, convergence[c]["cycles_pressure"],
               convergence[c]["cycles_flow"], s["initial condition"],
               s["3D until periodic"], total,
               100.0 * (total_zero - total) / total_zero))
    return result


def main(arguments):
    models = [a.split("=", 1) for a in arguments]
    results = {name: model_table(name, d) for name, d in models}
    fig, axes = plt.subplots(1, len(results), figsize=(4 * len(results), 3.6),
                             squeeze=False)
    for ax, (name, r) in zip(axes[0], results.items()):
        starts = [c for c in ORDER if c in r]
        x = np.arange(len(starts))
        ax.bar(x - 0.2, [r[c][0] for c in starts], 0.4, label="pressure")
        ax.bar(x + 0.2, [r[c][1] for c in starts], 0.4, label="flow")
        ax.set_xticks(x)
        ax.set_xticklabels(starts, rotation=40, ha="right")
        ax.set_title(name)
        ax.set_ylabel("cycles to <= 1 %")
        ax.legend()
    save("initialisation_cycles.png", fig)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    main(sys.argv[1:])
