#!/usr/bin/python3
"""3D verification: steady Poiseuille under mesh refinement.

usage: threed.py [BUILD_DIR]   (about 5 minutes on 2 cores)
Builds and runs contrib/benchmarks/poiseuille_convergence (symmetric
viscous term), prints the Markdown table and writes
doc/verification/poiseuille_convergence.png: the relative error of the
interior pressure drop (twice the drop between the section means at L/4
and 3L/4) against 8 mu L Q / (pi R^4), raw and with the polygonal
section's area deficit factored out, over the edges per circle.
"""
import math
import os
import re
import subprocess
import sys

from common import ROOT, plt, save


def main(build):
    subprocess.run(["cmake", "--build", build, "--target",
                    "poiseuille-convergence", "-j2"], check=True,
                   capture_output=True)
    out = subprocess.run([os.path.join(build, "poiseuille-convergence"),
                          "symmetric"], check=True, capture_output=True,
                         text=True).stdout
    rows = []
    for line in out.splitlines():
        m = re.match(r"(hex ref (\d)|tet (\d+))\s+(\d+)\s+(\d+)\s+(\S+) %"
                     r"\s+(\S+) %\s+(\S+)", line)
        if m:
            kind = "hex" if m.group(2) else "tet"
            edges = 4 << int(m.group(2)) if m.group(2) else int(m.group(3))
            cap, interior, area = (float(m.group(6)), float(m.group(7)),
                                   float(m.group(8)))
            # The drop scales with A^-2: divide the geometry out.
            fe = 100 * ((1 + interior / 100) * area ** 2 - 1)
            rows.append((kind, edges, int(m.group(4)), int(m.group(5)), cap,
                         interior, fe))
    print("| mesh | edges per circle | cells | nodes | cap-to-cap |"
          " interior | interior, geometry factored out | its rate |")
    print("|---|---|---|---|---|---|---|---|")
    for k, r in enumerate(rows):
        rate = ""
        if k and rows[k - 1][0] == r[0]:
            rate = "%.1f" % math.log2(abs(rows[k - 1][6]) / abs(r[6]))
        print("| %s | %d | %d | %d | %.2f %% | %.2f %% | %.2f %% | %s |" %
              (r[0], r[1], r[2], r[3], r[4], r[5], r[6], rate))
    plt.figure(figsize=(5.5, 4))
    for kind, marker in [("hex", "o"), ("tet", "s")]:
        sel = [r for r in rows if r[0] == kind]
        e = [r[1] for r in sel]
        plt.loglog(e, [abs(r[5]) for r in sel], marker + "-",
                   label=kind + ", interior drop")
        plt.loglog(e, [abs(r[6]) for r in sel], marker + "--",
                   label=kind + ", area deficit factored out")
    e = [8, 16, 32]
    plt.loglog(e, [30 * (8 / x) ** 2 for x in e], "k:", label="slope -2")
    plt.xlabel("edges per circle")
    plt.ylabel("|relative error| of the pressure drop (%)")
    plt.title("Steady Poiseuille (R 0.5, L 4 cm)")
    plt.legend(fontsize=8)
    plt.grid(True, which="both", alpha=0.3)
    save("poiseuille_convergence.png")


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build"))
