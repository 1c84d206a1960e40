"""data/scenes/insert_bed.yaml writes its end state (outputs.end_state), and a second scene
starts from it as a user does: the header's `particles:` line, allow_initial_overlap (the bed's
contacts overlap), the same contact law. Checked: the file holds the 2645 particles, 645 steel
and 2000 glass, with spin columns (the bed has friction) and finite numbers; the second scene
reads it and runs. (That every number reads back to the bit is tests/test_end_state.cpp's.)
Usage: end_state_restart.py VDEM SCENE WORK_DIR
"""
import math
import os
import re
import shutil
import subprocess
import sys

vdem, scene, work = sys.argv[1:4]
shutil.rmtree(work, ignore_errors=True)
first = subprocess.run([vdem, "run", scene, "--output-dir", work, "--quiet"], capture_output=True,
                       text=True, timeout=300)
assert first.returncode == 0, f"exit code {first.returncode}\n{first.stdout}\n{first.stderr}"
assert re.search(r"end state: .*bed\.txt", first.stdout), first.stdout
text = open(os.path.join(work, "bed.txt")).read()
header = re.search(r"^# read it with  (particles: \{file: 'bed\.txt', columns: \[([^\]]*)\]\})$", text,
                   re.M)
assert header, text[:500]
columns = header.group(2).split(", ")
assert columns == ["x", "y", "z", "r", "vx", "vy", "vz", "wx", "wy", "wz", "material", "fixed"], columns
rows = [l.split() for l in text.splitlines() if l and not l.startswith("#")]
assert len(rows) == 2645, len(rows)
assert sum(r[10] == "steel" for r in rows) == 645 and sum(r[10] == "glass" for r in rows) == 2000
assert all(r[11] == "0" for r in rows)
for r in rows:
    assert all(math.isfinite(float(w)) for w in r[:10]), r
spinning = sum(any(float(w) != 0.0 for w in r[7:10]) for r in rows)
# After 0.05 s most glass spheres still fall untouched; the steel bed's have met (368 spin).
assert spinning > 200, f"only {spinning} spheres spin"

# The second scene: the first's materials, contact and walls, its particles from the file.
source = open(scene).read()
kept = source[:re.search(r"^insert:", source, re.M).start()]
with open(os.path.join(work, "continue.yaml"), "w") as f:
    f.write(kept + header.group(1) + "\nallow_initial_overlap: true\n"
            "integrator: velocity_verlet\ntime_step: {fraction_of_collision_time: 0.02}\n"
            "end_time: 0.005\n")
second = subprocess.run([vdem, "run", os.path.join(work, "continue.yaml"), "--quiet"],
                        capture_output=True, text=True, timeout=300)
assert second.returncode == 0, f"exit code {second.returncode}\n{second.stdout}\n{second.stderr}"
assert "and 2635 more particles" in second.stdout, second.stdout
print(f"end state: 2645 particles, {spinning} spinning; the scene reading it ran 0.005 s")
