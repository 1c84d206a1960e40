#!/usr/bin/env python3
"""The normalised-variables table of a Chung and Ooi oblique case (CHUNG_OOI_4 ... 8) for its
README, from the CSV `vdem verify CASE` writes.

Usage: build/apps/vdem verify CHUNG_OOI_6 && python3 tools/report/chung_ooi_table.py CHUNG_OOI_6
       [out/verification/CHUNG_OOI_6-default.csv]

One row per point: the swept value, Maw, Barber and Fawcett's psi1 (incidence), psi2 (rebound
slip at the contact point) and Omega (rebound spin) as vdem simulates them and as the fine
integration gives them, the rebound angles of the contact point and of the centres (vdem's),
rigid-body theory's psi2 where it slides throughout, and the reference's stick <-> slip switches
(a half, as 1.5: the contact sticks at first touch; quantity ids of
verification/cases/oblique/oblique_case.cpp: 1-5, 8, 18; with CHUNG_OOI_8 also
the rigid-plane twin's psi2 and Omega, 13 and 14).
"""
import csv
import sys
from collections import defaultdict

case = sys.argv[1] if len(sys.argv) > 1 else "CHUNG_OOI_4"
path = sys.argv[2] if len(sys.argv) > 2 else f"out/verification/{case}-default.csv"
points = defaultdict(dict)  # (material, swept value) -> quantity -> (simulated, reference)
swept = None
for r in csv.DictReader(open(path)):
    if swept is None:
        swept = [k for k in r if k not in ("case", "variant", "point", "quantity", "simulated",
                                           "reference", "difference", "point_verdict")][0]
    material = r["point"].split(".")[0]
    points[(material, float(r[swept]))][int(float(r["quantity"]))] = (
        float(r["simulated"]), float(r["reference"]))

twin = any(13 in q for q in points.values())
head = [swept, "material", "psi1", "psi2", "psi2 ref", "Omega", "Omega ref", "contact angle",
        "centre angle", "rigid psi2", "switches"]
if twin:
    head += ["plane psi2", "plane Omega"]
print("| " + " | ".join(head) + " |")
print("|---" * len(head) + "|")
for (material, x) in sorted(points, key=lambda k: (k[0], k[1])):
    q = points[(material, x)]
    cells = [f"{x:g}", material, f"{q[1][0]:.3f}", f"{q[2][0]:.4f}", f"{q[2][1]:.4f}",
             f"{q[3][0]:.4f}", f"{q[3][1]:.4f}", f"{q[4][0]:.3f}", f"{q[5][0]:.3f}",
             f"{q[8][1]:.3f}" if 8 in q else "", f"{q[18][1]:g}" if 18 in q else ""]
    if twin:
        cells += [f"{q[13][1]:.4f}", f"{q[14][1]:.4f}"]
    print("| " + " | ".join(cells) + " |")
