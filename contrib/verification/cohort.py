#!/usr/bin/python3
"""The Vascular Model Repository cohort (doc/verification.md, "VMR cohort").

Runs `kessel periodicity --cohort data/vmr-cohort --plot`, copies its three
figures to doc/verification/ and prints the Markdown tables the document
quotes: per category, how many stored simulations are periodic at 1 %, the
range of the model time constant, the worst; the cycles a start from rest
needs; the models that are not periodic.
"""
import math
import os
import shutil

from common import DATA, FIGURES, read_csv, run, workdir

TOLERANCE = 0.01


def main():
    out = workdir("cohort")
    log = run(["periodicity", "--cohort", os.path.join(DATA, "vmr-cohort"),
               "--output", out, "--plot"])
    print("```\n" + log.strip() + "\n```")
    os.makedirs(FIGURES, exist_ok=True)
    for name in ("cohort_time_constants.png", "cohort_errors.png",
                 "cohort_cycles.png"):
        shutil.copy(os.path.join(out, name), os.path.join(FIGURES, name))

    rows = read_csv(os.path.join(out, "cohort.csv"))
    failed = [r for r in rows if r["error"]]
    rows = [r for r in rows if not r["error"]]
    print("\n| category | models | periodic at 1 % | mean tau/T | "
          "cycles from rest (median) | worst |")
    print("|---|---|---|---|---|---|")
    for cat in sorted({r["category"] for r in rows}) + ["all"]:
        mine = [r for r in rows if cat in ("all", r["category"])]
        tau = sorted(float(r["tau_over_T_mean"]) for r in mine)
        rest = sorted(float(r["cycles_from_rest"]) for r in mine)
        worst = max(mine, key=lambda r: float(r["asymptotic_error_max"]))
        print("| %s | %d | %d | %.3g - %.3g | %.1f | %.2f %% (%s) |" %
              (cat, len(mine), sum(r["periodic"] == "yes" for r in mine),
               tau[0], tau[-1], rest[len(rest) // 2],
               100 * float(worst["asymptotic_error_max"]), worst["model"]))
    print("\nnot analysed: %d models" % len(failed))

    outlets = read_csv(os.path.join(out, "cohort_outlets.csv"))
    kinds = {}
    for o in outlets:
        kinds[o["type"]] = kinds.get(o["type"], 0) + 1
    print("outlets by type: %s" % ", ".join(
        "%d %s" % (n, k) for k, n in sorted(kinds.items())))
    slow = [r for r in rows if float(r["tau_over_T_mean"]) > 1 / math.log(2)]
    print("models with mean tau/T > 1/ln 2 (the cyclic error understates the "
          "distance): %d of %d" % (len(slow), len(rows)))
    for n in (5, 10, 20):
        print("a start from rest needs more than %d cycles: %d models" %
              (n, sum(float(r["cycles_from_rest"]) > n for r in rows)))

    print("\n| not periodic | category | mean tau/T | largest asymptotic "
          "error | at | cycles still needed |")
    print("|---|---|---|---|---|---|")
    late = sorted((r for r in rows if r["periodic"] != "yes"),
                  key=lambda r: -float(r["asymptotic_error_max"]))
    for r in late:
        print("| %s | %s | %.3g | %.2f %% | %s | %.1f |" %
              (r["model"], r["category"], float(r["tau_over_T_mean"]),
               100 * float(r["asymptotic_error_max"]), r["worst_outlet"],
               float(r["cycles_needed"])))


if __name__ == "__main__":
    main()
