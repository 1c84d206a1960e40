"""Checks what ParaView read and drew against the simulation: positions at the rendered time
equal the trajectory CSV's (written at the same steps), and the image is not blank."""
import csv
import json
import sys

import matplotlib.image as mpimg
import numpy as np

trajectory, positions, png = sys.argv[1:4]
seen = json.load(open(positions))
t = seen["time"]
rows = [r for r in csv.DictReader(open(trajectory)) if abs(float(r["time"]) - t) <= 1e-9 * max(1.0, t)]
assert rows, f"no trajectory row at t = {t} (ParaView's frame time)"
assert abs(t - seen["requested_time"]) < 0.01, f"frame at {t} s is far from the requested {seen['requested_time']} s"
sim = {int(r["id"]): np.array([float(r["x"]), float(r["y"]), float(r["z"])]) for r in rows}
assert len(seen["particles"]) == len(sim), "particle count differs"
for p in seen["particles"]:
    d = np.abs(np.array(p["position"]) - sim[p["id"]]).max()
    # The CSV prints 17 significant digits and the .vtp stores doubles: equal to round-off.
    assert d <= 1e-12, f"particle {p['id']}: ParaView {p['position']} vs simulation {sim[p['id']]}"

img = mpimg.imread(png)[..., :3]
colours = len(np.unique((img * 255).astype(np.uint8).reshape(-1, 3), axis=0))
assert img.std() > 0.02 and colours > 50, f"image looks blank (std {img.std():.4f}, {colours} colours)"
print(f"ParaView read the simulation's positions at t = {t:.6g} s; image {img.shape[1]}x{img.shape[0]}, {colours} colours")
