#!/usr/bin/python3
"""Writes svZeroDSolver's reference results (tests/cases/results/result_*.json,
pandas JSON {column: {row: value}}) as CSV with every k-th time point per
name, so that the references of its whole test suite fit into Kessel's
repository (tests/lumped/svzerod_cases/). Kessel matches reference rows by
name and time, so a thinned reference tests the times it keeps exactly.

usage: svzerod_reference_csv.py RESULT.json OUT.csv [MAX_ROWS]
"""
import csv
import json
import math
import sys


def main():
    source, target = sys.argv[1], sys.argv[2]
    max_rows = int(sys.argv[3]) if len(sys.argv) > 3 else 3000
    data = json.load(open(source))
    columns = list(data.keys())
    rows = sorted(data[columns[0]].keys(), key=int)
    k = max(1, math.ceil(len(rows) / max_rows))
    # Rows are grouped by name in time order: keep every k-th row of each
    # name and its last one.
    by_name = {}
    for r in rows:
        by_name.setdefault(data["name"][r] if "name" in data else "", []).append(r)
    kept = []
    for name, name_rows in by_name.items():
        chosen = name_rows[::k]
        if chosen[-1] != name_rows[-1]:
            chosen.append(name_rows[-1])
        kept.extend(chosen)
    kept.sort(key=int)
    with open(target, "w", newline="") as out:
        writer = csv.writer(out, lineterminator="\n")
        writer.writerow(columns)
        for r in kept:
            writer.writerow([repr(data[c][r]) if isinstance(data[c][r], float)
                             else data[c][r] for c in columns])


if __name__ == "__main__":
    main()
