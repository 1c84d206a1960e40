#!/usr/bin/env python3
"""Instructions of two builds' runs, counted by valgrind's callgrind: repeatable figures.

    tools/bench/count_instructions.py --before OTHER_BUILD [--after build] [--integrator NAME ...]
    tools/bench/count_instructions.py --before OTHER_BUILD [--after build] --whole-runs

On a shared machine the times of compare_builds.py move with the other processes; callgrind
counts the instructions a run executes, which do not (the same binary and input give the same
count whatever else runs). Instructions are not time (a cache miss or a mispredicted branch
costs more than an add): a ratio here says whether a change made the run do more work, not by
how much it is slower; time on a quiet machine says that.

Per step (the default): each build runs data/scenes/dem02.yaml (outputs off) with each
integrator to two end times, 1 s and 3 s; the difference of the two counts over the difference
of the step counts is the cost of a step, start-up excluded.

--whole-runs: each build runs `vdem run --quiet` of two frictionless scenes without energy
accounting, start-up included: DEM02 (outputs off) to 0.3 s, and the 144-sphere bed of
tests/test_helpers.hpp's thrown_bed (frictionless, e_n = 0.5, 2000 steps of 5 us, its jitter and
velocities drawn by Python's random rather than std::mt19937). doc/performance.md ("Energy
accounting") quotes these counts.
"""
import argparse
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
INTEGRATORS = ["symplectic_euler", "velocity_verlet", "adams_bashforth_mfix", "event_rk4"]


def scene(work, integrator, end_time):
    text = open(os.path.join(ROOT, "data", "scenes", "dem02.yaml")).read()
    text = re.sub(r"(?m)^integrator: .*$", f"integrator: {integrator}", text)
    text = re.sub(r"(?m)^end_time: .*$", f"end_time: {end_time}", text)
    text = re.sub(r"(?ms)^outputs:.*", "", text)
    path = os.path.join(work, f"dem02_{integrator}_{end_time}.yaml")
    with open(path, "w") as f:
        f.write(text)
    return path


def bed_scene(work):
    """The frictionless 144-sphere bed (--whole-runs), to 0.01 s."""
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
    path = os.path.join(work, "bed.yaml")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    return path


def count(build, path, work, *options):
    """(instructions, steps) of `vdem run [options] path` under callgrind."""
    out = os.path.join(work, "callgrind.out")
    run = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                          os.path.join(build, "apps", "vdem"), "run", *options, path],
                         capture_output=True, text=True, check=True)
    steps = int(re.search(r"after (\d+) steps", run.stdout).group(1))
    with open(out) as f:
        total = next(int(line.split()[1]) for line in f if line.startswith("summary:"))
    os.remove(out)
    return total, steps


def per_step(build, integrator, work):
    i1, s1 = count(build, scene(work, integrator, 1.0), work)
    i3, s3 = count(build, scene(work, integrator, 3.0), work)
    return (i3 - i1) / (s3 - s1)


def whole_runs(a, work):
    scenes = {"dem02": scene(work, "velocity_verlet", 0.3), "bed": bed_scene(work)}
    print("| whole run, instructions | before | after | after / before |")
    print("|---|---|---|---|")
    for name, path in scenes.items():
        b = count(a.before, path, work, "--quiet")[0]
        aft = count(a.after, path, work, "--quiet")[0]
        print(f"| {name} | {b:,} | {aft:,} | {aft / b:.4f} |", flush=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", required=True, help="build folder of the earlier commit")
    ap.add_argument("--after", default=os.path.join(ROOT, "build"))
    ap.add_argument("--integrator", nargs="+", default=INTEGRATORS, choices=INTEGRATORS,
                    help="per step: the integrators to count")
    ap.add_argument("--whole-runs", action="store_true",
                    help="whole runs of DEM02 to 0.3 s and of the 144-sphere bed instead")
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="vdem_instructions_")
    if a.whole_runs:
        whole_runs(a, work)
    else:
        print("| DEM02, instructions per step | before | after | after / before |")
        print("|---|---|---|---|")
        for integrator in a.integrator:
            b = per_step(a.before, integrator, work)
            aft = per_step(a.after, integrator, work)
            print(f"| {integrator} | {b:.1f} | {aft:.1f} | {aft / b:.3f} |", flush=True)
    shutil.rmtree(work)


if __name__ == "__main__":
    sys.exit(main())
