#!/usr/bin/env python3
"""Draws the stability map written by `vdem stability-map` (doc/stability.md):

    build/apps/vdem stability-map --csv out/stability/stability_map.csv
    /usr/bin/python3 tools/plots/stability_map.py out/stability/stability_map.csv doc/images/stability_map.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src, png = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(src)))
names = ["symplectic_euler", "velocity_verlet", "adams_bashforth_mfix"]
fig, axes = plt.subplots(1, 3, figsize=(13, 4.2), sharey=True)
for ax, name in zip(axes, names):
    lim = sorted((float(r["e_n"]), float(r["omega0_dt"])) for r in rows
                 if r["kind"] == "limit" and r["integrator"] == name)
    runs = [r for r in rows if r["kind"] == "run" and r["integrator"] == name]
    for stable, style in ((1, dict(c="tab:green", marker="o", label="run: stable")),
                          (0, dict(c="tab:red", marker="x", label="run: unstable"))):
        pts = [(float(r["e_n"]), float(r["omega0_dt"])) for r in runs if int(r["stable"]) == stable]
        if pts:
            ax.scatter(*zip(*pts), s=18, **style)
    ax.plot(*zip(*lim), "k-", lw=1.5, label="limit: growth 1 % per contact")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_title(name)
    ax.set_xlabel("restitution e_n")
    ax.grid(True, which="both", alpha=0.3)
axes[0].set_ylabel("omega0 dt")
axes[0].legend(loc="lower left", fontsize=8)
fig.suptitle("Stability of a resting contact: runs (300 contact durations) against the limit curve")
fig.tight_layout()
fig.savefig(png, dpi=110)
print(f"stability_map.py: {png}")
