#!/usr/bin/env python3
"""Size and write time of one checkpoint of the settling bed (tools/bench/settling_scene.py):
the same steps run without a checkpoint and with one after every step, alternately, several
rounds; the extra wall time per step is the time of one checkpoint (HDF5 write, fsync, rename).

    tools/bench/checkpoint_cost.py [--vdem build/apps/vdem] [--steps 20] [--rounds 3]
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from settling_scene import settling_scene  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def wall_seconds(vdem, scene):
    out = subprocess.run([vdem, "run", scene, "--quiet"], check=True, capture_output=True,
                         text=True).stdout
    m = re.search(r"after (\d+) steps .*, ([0-9.]+) s wall", out)
    return int(m.group(1)), float(m.group(2))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--vdem", default=os.path.join(ROOT, "build", "apps", "vdem"))
    ap.add_argument("--steps", type=int, default=20)
    ap.add_argument("--rounds", type=int, default=3)
    a = ap.parse_args()
    path = settling_scene()
    base = open(path).read()
    folder = os.path.dirname(path)
    n = sum(1 for line in open(os.path.join(folder, "scene.xyzr")) if line.strip()
            and not line.startswith("#"))
    dt = 0.01646 / 10000  # the scene's step: its end_time is 10,000 steps
    text = re.sub(r"(?m)^end_time: .*$", f"end_time: {args_steps_time(a.steps, dt)}", base)
    work = tempfile.mkdtemp(prefix="vdem_checkpoint_cost_")
    plain = os.path.join(folder, "plain.yaml")
    checked = os.path.join(folder, "checked.yaml")
    ckpt = os.path.join(work, "checkpoint.h5")
    open(plain, "w").write(text)
    open(checked, "w").write(text + f"checkpoint: {{file: {ckpt}, every_steps: 1}}\n")
    extra = []
    for _ in range(a.rounds):
        steps, t0 = wall_seconds(a.vdem, plain)
        _, t1 = wall_seconds(a.vdem, checked)
        extra.append((t1 - t0) / steps)
    size = os.path.getsize(ckpt)
    print(f"{n} particles, {steps} steps per run, {a.rounds} rounds: one checkpoint is "
          f"{size / 1e6:.3f} MB ({size / n:.0f} bytes per particle) and takes "
          f"{statistics.median(extra) * 1e3:.2f} ms (median; rounds: "
          f"{', '.join(f'{x * 1e3:.2f}' for x in extra)} ms)")


def args_steps_time(steps, dt):
    return f"{steps * dt * (1 + 1e-12):.17g}"


if __name__ == "__main__":
    main()
