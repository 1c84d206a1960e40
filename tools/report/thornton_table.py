#!/usr/bin/env python3
"""Thornton, Cummins and Cleary's normalised rebound table from THORNTON's CSV
(verification/cases/thornton_oblique_impact/README.md): per law and angle, psi1, vdem's psi2 and
Omega beside the fine integration's, and the integration's stick/slip switches.

    build/apps/vdem verify THORNTON [--variant damped]
    python3 tools/report/thornton_table.py out/verification/THORNTON-default.csv
"""
import csv
import sys
from collections import defaultdict

rows = defaultdict(dict)
order = []
for r in csv.DictReader(open(sys.argv[1])):
    point = r["point"]
    if point not in rows:
        order.append(point)
    q = int(float(r["quantity"]))
    if q <= 13:
        rows[point][q] = (float(r["simulated"]), float(r["reference"]))
print("| point | psi1 | psi2 vdem | psi2 ref | Omega vdem | Omega ref | switches (ref) | sticks first |")
print("|---|---|---|---|---|---|---|---|")
for p in order:
    q = rows[p]
    print(f"| {p} | {q[1][0]:.4f} | {q[2][0]:.4f} | {q[2][1]:.4f} | {q[3][0]:.4f} | {q[3][1]:.4f} "
          f"| {int(q[13][0])} | {'yes' if q[13][1] else 'no'} |")
