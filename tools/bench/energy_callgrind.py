#!/usr/bin/env python3
"""Instructions (callgrind) of two frictionless runs without energy accounting, for each vdem
given: DEM02 (data/scenes/dem02.yaml without outputs, to 0.3 s) and the 144-sphere bed of
tests/test_energy.cpp (frictionless, 2000 steps). Counts do not depend on the machine's load.

    tools/bench/energy_callgrind.py OTHER_BUILD/apps/vdem build/apps/vdem

doc/performance.md ("Energy accounting") quotes its output.
"""
import os
import random
import re
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def scenes(folder):
    dem02 = os.path.join(folder, "dem02_short.yaml")
    with open(os.path.join(ROOT, "data", "scenes", "dem02.yaml")) as f:
        keep = [l for l in f if not re.match(r"^(outputs|  vtk|  trajectory|end_time)", l)]
    with open(dem02, "w") as f:
        f.writelines(keep + ["end_time: 0.3\n"])
    random.seed(7)
    lines = ["gravity: [0.0, 0.0, -9.81]", "materials:", "  - {name: glass, density: 2500.0}",
             "contact: {law: linear_spring_dashpot, k_n: 1.0e5, e_n: 0.5, end_of_contact: clamp}",
             "walls:", "  - box: {min: [0, 0, 0], max: [0.02, 0.02, 0.04]}", "particles:"]
    for i in range(6):
        for j in range(6):
            for k in range(4):
                r = 1.2e-3 if (i + j + k) % 2 else 0.9e-3
                x = 2e-3 + 3e-3 * i + 2e-4 * random.random()
                y = 2e-3 + 3e-3 * j + 2e-4 * random.random()
                z = 2e-3 + 3e-3 * k
                v = [0.2 * (random.random() - 0.5) for _ in range(3)]
                lines.append(f"  - {{position: [{x!r}, {y!r}, {z!r}], velocity: [{v[0]!r}, "
                             f"{v[1]!r}, {v[2]!r}], radius: {r}, material: glass}}")
    lines += ["neighbor_search: {method: verlet_list, skin: 3.0e-4}",
              "integrator: velocity_verlet", "time_step: {value: 5.0e-6}", "end_time: 0.01",
              "threads: 1"]
    bed = os.path.join(folder, "bed.yaml")
    with open(bed, "w") as f:
        f.write("\n".join(lines) + "\n")
    return {"dem02": dem02, "bed": bed}


def instructions(vdem, scene, folder):
    out = subprocess.run(["valgrind", "--tool=callgrind",
                          "--callgrind-out-file=" + os.path.join(folder, "cg.out"), vdem, "run",
                          "--quiet", scene], capture_output=True, text=True, check=True)
    return int(re.search(r"Collected : (\d+)", out.stderr).group(1))


def main():
    with tempfile.TemporaryDirectory() as folder:
        s = scenes(folder)
        for name, scene in s.items():
            counts = [instructions(v, scene, folder) for v in sys.argv[1:]]
            print(name, " ".join(f"{c:,}" for c in counts),
                  " ".join(f"{c / counts[0]:.4f}" for c in counts[1:]))


if __name__ == "__main__":
    main()
