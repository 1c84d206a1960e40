#!/usr/bin/env python3
"""Two builds of vdem timed in one run: DEM02's step and the settling bed, interleaved.

    tools/bench/compare_builds.py --before OTHER_BUILD [--after build] [--rounds 3]

For a change that must not make anything slower (doc/performance.md's figures), build the
commit before it in another folder (git worktree add ../base HEAD~1; cmake --preset default
there; cmake --build build --target vdem vdem_bench_step) and pass its build folder. Each round
runs the same benchmark of both builds back to back (which goes first alternates), pinned to
one core, so the machine's drift affects both alike; the table gives each build's median and the ratio after / before.
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

from settling_scene import settling_scene  # noqa: E402 (beside this file)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def run(cmd):
    out = subprocess.run(cmd, check=True, capture_output=True, text=True)
    return out.stdout


def bench_step(build, core):
    """Seconds per step of each bench_step benchmark."""
    exe = os.path.join(build, "bench", "vdem_bench_step")
    out = run(["taskset", "-c", str(core), exe, "--benchmark_format=json",
               "--benchmark_min_time=0.5"])
    return {b["name"]: b["time_per_step"] for b in json.loads(out)["benchmarks"]}


def settling(build, core, steps, settle, threads, scene):
    exe = os.path.join(build, "apps", "vdem")
    cpus = "0,1" if threads > 1 else str(core)
    out = run(["taskset", "-c", cpus, exe, "bench", scene, "--settle", str(settle), "--steps",
               str(steps), "--search", "verlet_list", "--threads", str(threads), "--json"])
    for line in out.splitlines():
        row = json.loads(line)
        if "seconds_per_step" in row:
            return {f"settling verlet_list {threads} thread(s), steps {settle}-{settle + steps}":
                    row["seconds_per_step"]}
    raise RuntimeError("no timing in vdem bench output")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--before", required=True, help="build folder of the earlier commit")
    ap.add_argument("--after", default=os.path.join(ROOT, "build"))
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--core", type=int, default=0, help="core the one-thread runs are pinned to")
    ap.add_argument("--settle", type=int, default=20000)
    ap.add_argument("--steps", type=int, default=2000)
    ap.add_argument("--no-settling", action="store_true")
    a = ap.parse_args()
    times = {"before": {}, "after": {}}
    scene = None if a.no_settling else settling_scene()
    for r in range(a.rounds):
        order = [("before", a.before), ("after", a.after)]
        if r % 2:  # alternate which build runs first, so neither gains from going first
            order.reverse()
        for label, build in order:
            figures = bench_step(build, a.core)
            if not a.no_settling:
                for t in (1, 2):
                    figures.update(settling(build, a.core, a.steps, a.settle, t, scene))
            for k, v in figures.items():
                times[label].setdefault(k, []).append(v)
            print(f"round {r + 1}/{a.rounds}: {label} done", file=sys.stderr)
    print(f"| benchmark | before (s/step) | after (s/step) | after / before |")
    print(f"|---|---|---|---|")
    for k in times["before"]:
        b = statistics.median(times["before"][k])
        aft = statistics.median(times["after"].get(k, [float("nan")]))
        print(f"| {k} | {b:.4g} | {aft:.4g} | {aft / b:.3f} |")


if __name__ == "__main__":
    main()
