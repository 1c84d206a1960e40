#!/usr/bin/env python3
"""DEM05's table for its README, from the CSV `vdem verify DEM05` writes.

Usage: build/apps/vdem verify DEM05 && python3 tools/report/dem05_table.py
       [out/verification/DEM05-default.csv]

One row per angle: vdem's rebound angle of the centre (the simulated one), spin r w'/v and
v_t'/v_t for both laws, MFIX's published angle and the difference from it, and Kharaz et al.'s
measurement interpolated to the angle (rows 6 and 7 of the case's table).
"""
import csv
import sys
from collections import defaultdict

path = sys.argv[1] if len(sys.argv) > 1 else "out/verification/DEM05-default.csv"
rows = defaultdict(dict)  # (law, theta) -> quantity id -> (simulated, reference)
for r in csv.DictReader(open(path)):
    law = r["point"].split(".")[0]
    rows[(law, float(r["theta"]))][int(float(r["quantity"]))] = (
        float(r["simulated"]), float(r["reference"]))

thetas = sorted({t for (_, t) in rows})
print("| theta | LSD angle | MFIX LSD | diff | Hertz angle | MFIX Hertz | diff | experiment "
      "| LSD r w'/v | LSD v_t'/v_t | Hertz r w'/v | Hertz v_t'/v_t |")
print("|---" * 12 + "|")
for t in thetas:
    cells = [f"{t:g}"]
    for law in ("lsd", "hertz"):
        q = rows[(law, t)]
        sim = q[1][0]
        cells.append(f"{sim:.4f}")
        if 6 in q:
            mfix = q[6][1]
            cells += [f"{mfix:.4f}", f"{sim - mfix:+.4f}"]
        else:
            cells += ["", ""]
    exp = rows[("lsd", t)].get(7)
    cells.append(f"{exp[1]:.2f}" if exp else "")
    for law in ("lsd", "hertz"):
        q = rows[(law, t)]
        cells.append(f"{q[3][0]:.5f}")
        cells.append(f"{q[4][0]:.5f}" if 4 in q else "")
    print("| " + " | ".join(cells) + " |")
