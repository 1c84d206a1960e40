#!/usr/bin/env python3
"""Draws Thornton's tangential force-displacement loop at 5 degrees (THORNTON's loop point,
verification/cases/thornton_oblique_impact/README.md): vdem's steps beside the fine integration,
both laws, from the CSV `vdem verify THORNTON` writes (quantities 20 and 21 of the loop points):

    build/apps/vdem verify THORNTON
    /usr/bin/python3 tools/plots/thornton_loop.py out/verification/THORNTON-default.csv doc/images/thornton_loop.png
"""
import csv
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

src, png = sys.argv[1], sys.argv[2]
rows = list(csv.DictReader(open(src)))
loops = {}
for r in rows:
    q = int(float(r["quantity"]))
    if q not in (20, 21):
        continue
    loop = loops.setdefault(r["point"], {20: [], 21: []})
    loop[q].append((float(r["simulated"]), float(r["reference"])))
if not loops:
    sys.exit(f"thornton_loop.py: {src} holds no loop rows (quantities 20, 21)")
fig, axes = plt.subplots(1, len(loops), figsize=(6 * len(loops), 4.5), squeeze=False)
for ax, (point, loop) in zip(axes[0], sorted(loops.items())):
    d, f = loop[20], loop[21]
    ax.plot([x[1] * 1e6 for x in d], [x[1] for x in f], "k-", lw=1.2,
            label="fine integration (RK4)")
    ax.plot([x[0] * 1e6 for x in d], [x[0] for x in f], "o", ms=3, mfc="none", c="tab:red",
            label="vdem, every few steps")
    ax.set_title(point)
    ax.set_xlabel("tangential displacement D (um)")
    ax.set_ylabel("tangential force F_t (N)")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
fig.suptitle("Oblique impact at 5 degrees (R = 25 mm, 5 m/s, mu = 0.1): F_t against D")
fig.tight_layout()
fig.savefig(png, dpi=110)
print(f"thornton_loop.py: {png}")
