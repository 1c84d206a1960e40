#!/usr/bin/env python3
"""The settling bed on 1 and 2 threads while another process keeps one core busy, with OpenMP's
default wait policy and with OMP_WAIT_POLICY=passive, in one run:

    tools/bench/threads_under_load.py [--build build] [--steps 500] [--rounds 3]

A busy loop pinned to core 1 stands for the other work of a shared machine. Each configuration
times `vdem bench` on the shared settling scene (10,000 spheres, after 20,000 untimed steps from
one saved state) and the table gives the median seconds per step and the ratio to one thread.
This is the measurement behind the default thread count (doc/performance.md).
"""
import argparse
import json
import os
import statistics
import subprocess
import sys

from settling_scene import settling_scene  # noqa: E402 (beside this file)

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def bench(vdem, path, threads, steps, env):
    out = subprocess.run([vdem, "bench", path, "--settle", "20000", "--steps", str(steps),
                          "--search", "verlet_list", "--threads", str(threads), "--json"],
                         check=True, capture_output=True, text=True, env=env).stdout
    for line in out.splitlines():
        row = json.loads(line)
        if "seconds_per_step" in row:
            return row["seconds_per_step"]
    raise RuntimeError("no timing in vdem bench output")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--build", default=os.path.join(ROOT, "build"))
    ap.add_argument("--steps", type=int, default=500)
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args()
    vdem = os.path.join(a.build, "apps", "vdem")
    path = settling_scene()
    base = {k: v for k, v in os.environ.items() if not k.startswith(("OMP_", "GOMP_"))}
    configs = [("1 thread", 1, {}), ("2 threads, default wait policy", 2, {}),
               ("2 threads, OMP_WAIT_POLICY=passive", 2, {"OMP_WAIT_POLICY": "passive"})]
    load = subprocess.Popen(["taskset", "-c", "1", sys.executable, "-c", "while True: pass"])
    try:
        times = {name: [] for name, _, _ in configs}
        for r in range(a.rounds):
            for name, threads, extra in configs:
                times[name].append(bench(vdem, path, threads, a.steps, {**base, **extra}))
            print(f"round {r + 1}/{a.rounds} done", file=sys.stderr)
    finally:
        load.kill()
    one = statistics.median(times["1 thread"])
    print("| with one core busy | s/step | / 1 thread |")
    print("|---|---|---|")
    for name, _, _ in configs:
        t = statistics.median(times[name])
        print(f"| {name} | {t:.3g} | {t / one:.2f} |")


if __name__ == "__main__":
    main()
