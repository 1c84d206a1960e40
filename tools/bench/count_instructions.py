#!/usr/bin/env python3
"""Instructions per DEM02 step of two builds, counted by valgrind's callgrind: repeatable figures.

    tools/bench/count_instructions.py --before OTHER_BUILD [--after build] [--integrator NAME ...]

On a shared machine the times of compare_builds.py move with the other processes; callgrind
counts the instructions a run executes, which do not (the same binary and input give the same
count whatever else runs). Each build runs data/scenes/dem02.yaml (outputs off) with each
integrator to two end times, 1 s and 3 s; the difference of the two counts over the difference
of the step counts is the cost of a step, start-up excluded. Instructions are not time (a cache
miss or a mispredicted branch costs more than an add): a ratio here says whether a change made
the step do more work, not by how much it is slower; time on a quiet machine says that.
"""
import argparse
import os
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


def count(build, path, work):
    """(instructions, steps) of `vdem run path` under callgrind."""
    out = os.path.join(work, "callgrind.out")
    run = subprocess.run(["valgrind", "--tool=callgrind", f"--callgrind-out-file={out}",
                          os.path.join(build, "apps", "vdem"), "run", path],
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


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", required=True, help="build folder of the earlier commit")
    ap.add_argument("--after", default=os.path.join(ROOT, "build"))
    ap.add_argument("--integrator", nargs="+", default=INTEGRATORS, choices=INTEGRATORS)
    a = ap.parse_args()
    work = tempfile.mkdtemp(prefix="vdem_instructions_")
    print("| DEM02, instructions per step | before | after | after / before |")
    print("|---|---|---|---|")
    for integrator in a.integrator:
        b = per_step(a.before, integrator, work)
        aft = per_step(a.after, integrator, work)
        print(f"| {integrator} | {b:.1f} | {aft:.1f} | {aft / b:.3f} |", flush=True)
    shutil.rmtree(work)


if __name__ == "__main__":
    sys.exit(main())
