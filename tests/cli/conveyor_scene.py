"""data/scenes/conveyor.yaml, the example of a moving wall surface, run as a user runs it: four
spheres of different sizes dropped on a belt at U = 0.5 m/s end rolling on it.

Checked from its trajectory CSV at the end: each sphere's contact point moves with the belt
(v + w x (-r n) = U, to 1e-4 of U: the damped sticking oscillation is long gone), its centre at
U / (1 + 2.5) = 2/7 U to 1 % of 2/7 U (measured 0.17-0.41 %: friction acts at the contact point,
half the overlap inside the belt, and that lever about the belt's plane during the bounces'
impacts moves it from the rigid 2/7; with k_n 100 times stiffer, overlaps 10 times smaller, it
is 10 times smaller; doc/physics.md section 16), nothing across the belt; and `vdem run` printed the belt's work in
the energy balance. Usage: conveyor_scene.py VDEM SCENE WORK_DIR
"""
import csv
import os
import shutil
import subprocess
import sys

vdem, scene, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
run = subprocess.run([vdem, "run", scene, "--output-dir", work, "--quiet"],
                     capture_output=True, text=True, timeout=300)
assert run.returncode == 0, f"exit code {run.returncode}\n{run.stdout}\n{run.stderr}"
assert "fed in by moving wall surfaces" in run.stdout, run.stdout

U = 0.5
radii = [0.005, 0.003, 0.006, 0.004]  # as in the scene, by id
with open(os.path.join(work, "trajectory.csv"), newline="") as f:
    rows = list(csv.DictReader(f))
end = max(float(r["time"]) for r in rows)
last = {int(r["id"]): r for r in rows if float(r["time"]) == end}
assert sorted(last) == [0, 1, 2, 3], sorted(last)
for i, r in sorted(last.items()):
    vx, vy = float(r["vx"]), float(r["vy"])
    wy = float(r["wy"])
    # Contact point on the floor z = 0, normal +z: v + w x (-r z); along x that is vx - r wy
    # (the lever is r - delta/2, delta ~ 1e-7 m here: 4e-6 m/s, below the limit).
    contact = vx - radii[i] * wy
    print(f"sphere {i} (r = {radii[i]} m): v = {vx:.6f} m/s (2/7 U = {2 * U / 7:.6f}), "
          f"contact point {contact:.6f} m/s")
    assert abs(contact - U) <= 1e-4 * U, f"sphere {i} does not roll on the belt: {contact}"
    assert abs(vx - 2 * U / 7) <= 1e-2 * (2 * U / 7), f"sphere {i}: v = {vx}, not 2/7 U"
    assert abs(vy) <= 1e-12, f"sphere {i} moves across the belt: {vy}"
print("every sphere rolls on the belt at 2/7 of its speed")
