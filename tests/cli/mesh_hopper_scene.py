"""data/scenes/mesh_hopper.yaml, the example of a mesh wall, run as a user runs it: spheres poured
into a hopper read from an STL file discharge through its orifice into the outlet below.

Checked: `vdem run` reports the outlet's count and mass; discharge.csv has a row per sphere that
left, each below the outlet's plane and near the axis: a sphere leaves through the orifice of
radius 9 mm, then falls 0.02 m (limit 20 mm from the axis, so that one that leaked through the
cone's facets, 9 to 30 mm out, is seen); ids distinct; at least 50 left. Usage:
mesh_hopper_scene.py VDEM SCENE WORK_DIR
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
                     capture_output=True, text=True, timeout=600)
assert run.returncode == 0, f"exit code {run.returncode}\n{run.stdout}\n{run.stderr}"
m = re.search(r"outlet 'below': (\d+) particles, ([0-9.e+-]+) kg left", run.stdout)
assert m, run.stdout
count = int(m.group(1))
with open(os.path.join(work, "discharge.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
assert len(rows) == count, (len(rows), count)
assert len({r["id"] for r in rows}) == len(rows), "a sphere left twice"
far = 0.0
for r in rows:
    assert float(r["z"]) <= -0.02, r
    far = max(far, math.hypot(float(r["x"]), float(r["y"])))
assert far < 0.02, f"a sphere left {far} m from the axis: through the hopper's wall?"
assert count >= 50, f"only {count} spheres left"
times = [float(r["time"]) for r in rows]
print(f"{count} spheres left between {min(times):.4f} s and {max(times):.4f} s, "
      f"at most {far:.4g} m from the axis")
print(run.stdout)
