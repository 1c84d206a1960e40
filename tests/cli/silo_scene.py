"""data/scenes/silo.yaml, the example of an outlet, run as a user runs it: spheres poured into a
silo fall through the orifice of its floor plate and leave through the outlet below it.

Checked: `vdem run` reports the outlet's count and mass and the energy taken out; discharge.csv
has a row per sphere that left, in time order, each below the outlet's plane (z <= -0.02 m) and
near the axis (a sphere falls through the opening of radius 8 mm, then 0.02 m in free flight, at
most 0.07 s at these speeds: measured within 13.3 mm of the axis; limit 20 mm, so that one
leaking through the outer half of the floor's face is seen),
ids distinct, masses that of a 1.5 mm glass sphere, and the count and total mass the summary
gives. Usage: silo_scene.py VDEM SCENE WORK_DIR
"""
import csv
import math
import os
import re
import shutil
import subprocess
import sys

vdem, scene, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
run = subprocess.run([vdem, "run", scene, "--output-dir", work, "--quiet"],
                     capture_output=True, text=True, timeout=300)
assert run.returncode == 0, f"exit code {run.returncode}\n{run.stdout}\n{run.stderr}"
m = re.search(r"outlet 'below': (\d+) particles, ([0-9.e+-]+) kg left", run.stdout)
assert m, run.stdout
count, mass = int(m.group(1)), float(m.group(2))
assert "taken out by outlets" in run.stdout, run.stdout

with open(os.path.join(work, "discharge.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
one = 2500.0 * 4.0 / 3.0 * math.pi * 0.0015 ** 3
times = [float(r["time"]) for r in rows]
assert times == sorted(times), "rows out of time order"
assert len({r["id"] for r in rows}) == len(rows), "a sphere left twice"
for r in rows:
    assert r["outlet"] == "below", r
    assert float(r["z"]) <= -0.02, r
    assert math.hypot(float(r["x"]), float(r["y"])) < 0.02, r
    assert abs(float(r["mass"]) - one) <= 1e-12 * one, r
assert len(rows) == count, (len(rows), count)
assert abs(sum(float(r["mass"]) for r in rows) - mass) <= 1e-6 * mass
assert count >= 50, f"only {count} spheres left"
rate = (count - 1) * one / (times[-1] - times[0])
print(f"farthest from the axis: {max(math.hypot(float(r['x']), float(r['y'])) for r in rows):.4g} m")
print(f"{count} spheres left between {times[0]:.4f} s and {times[-1]:.4f} s "
      f"({rate * 1000:.3g} g/s on average); summary and discharge.csv agree")
