#!/usr/bin/env python3
"""The settled bed from 1e4 to 1e6 particles: cost per particle-step and memory per particle,
vdem and LAMMPS on the same scenes, in one run.

    tools/bench/scale.py                          # tiles 1x1, 2x5, 10x10: N = 1e4, 1e5, 1e6
    tools/bench/scale.py --tiles 1x1,2x2,2x5,5x5,10x10 --plot doc/images/scale.png
    tools/bench/scale.py --no-lammps --tiles 1x1,2x2   # a quick look

The bed: bench/settling's 10,000 spheres (d = 1 mm, the frictionless linear spring-dashpot,
dt = t_c/50, velocity Verlet, Verlet lists with a skin of 0.1 d), but periodic in x and y
(L = 20 d) over the floor, settled once by vdem (--settle steps, untimed) and written with
`outputs.end_state`. A periodic tile repeated kx x ky times is a settled bed of the periodic box
kx L x ky L, contact for contact, so the 1e6 bed costs one settling of 1e4.

For each tiling both codes start from the same particle file (positions and velocities as the
tile's end state wrote them):
  - vdem: `vdem bench --steps S --search verlet_list --threads 1,2` (wall clock around the step
    loop), and `vdem run` of 10 steps for the peak resident memory (getrusage of the child) and
    the wall time of reading the file, the start checks and the first list;
  - LAMMPS (Debian's lmp, pair granular, fix wall/gran, nve/sphere; bench/scale/in.scale.lmp):
    its loop timer on 1 and 2 MPI ranks, and its peak memory on 1 rank.
S is --steps, raised to --min-particle-steps / N for the small beds (the timer needs ~1 s);
with --repeats R each code's timing is run R times and the fastest kept (the spread printed).
--shuffle writes the tiled particles in a random order (seeded) instead of tile by tile in the
settled tile's order, as an inserted bed comes: how much vdem's step pays for particles whose
neighbours are far apart in memory (LAMMPS sorts its atoms spatially when a run is set up, so
its timings do not see the order). The small beds time more steps, so their timings hold more
of the Verlet list's rebuilds (one every few hundred steps here) than the large ones'.
Memory per particle is the slope between two beds (peak RSS difference over N difference), so
the program's fixed part drops out. Needs lammps and openmpi-bin (tools/install-deps.sh --bench).
"""
import argparse
import json
import math
import os
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

from end_state_file import read_end_state

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
SETTLING = os.path.join(ROOT, "bench", "settling")
L_OVER_D, N_TILE, D = 20, 10000, 1.0e-3
L = L_OVER_D * D


def params():
    out = subprocess.run([sys.executable, os.path.join(SETTLING, "params.py")], check=True,
                         capture_output=True, text=True).stdout
    return dict(line.split("=") for line in out.split())


# Runs argv[1:] and prints its peak resident size. Linux counts a parent's high-water mark into a
# child it spawns (at exec), so the child is started from this small interpreter, not from the
# script, whose own peak grows with the tiles it writes.
PEAK_RSS = ("import os, subprocess, sys\n"
            "p = subprocess.Popen(sys.argv[1:])\n"
            "_, status, usage = os.wait4(p.pid, 0)\n"
            "print(f'scale.py peak RSS: {usage.ru_maxrss * 1024}', file=sys.stderr)\n"
            "sys.exit(os.waitstatus_to_exitcode(status))\n")


def run_measured(cmd, cwd, log):
    """Runs cmd with its output to log; returns (output, wall seconds, peak RSS in bytes)."""
    start = time.monotonic()
    with open(log, "w") as f:
        r = subprocess.run([sys.executable, "-c", PEAK_RSS] + cmd, cwd=cwd, stdout=f,
                           stderr=subprocess.STDOUT)
    seconds = time.monotonic() - start
    if r.returncode != 0:
        sys.exit(f"scale.py: {' '.join(cmd)} failed (exit {r.returncode}); see {log}")
    out = open(log).read()
    return out, seconds, int(re.findall(r"scale\.py peak RSS: (\d+)", out)[-1])


def scene_yaml(particle_file, columns, lx, ly, end_time, dt, extra=""):
    """The bed's scene: bench/settling's contact and step, periodic x and y over the floor."""
    return f"""# tools/bench/scale.py: the settled bed, periodic in x and y
gravity: [0.0, 0.0, -9.81]
materials:
  - {{name: bench_glass, density: 2500.0}}
contact: {{law: linear_spring_dashpot, k_n: 1000.0, e_n: 0.5, end_of_contact: pull}}
walls:
  - plane: {{point: [0, 0, 0], normal: [0, 0, 1], name: floor}}
periodic: {{x: [0, {lx!r}], y: [0, {ly!r}]}}
particles: {{file: {particle_file}, {columns}}}
allow_initial_overlap: true     # a settled bed's contacts overlap
neighbor_search: {{method: verlet_list, skin: 1.0e-4}}
integrator: velocity_verlet
time_step: {{value: {dt!r}}}    # bench/settling/params.py's DT, the step LAMMPS takes
end_time: {end_time!r}
{extra}"""


def contacts_per_particle(columns, rows):
    """Mean contacts a particle (pairs count for both, the floor for one), periodic x and y."""
    ix, iy, iz, ir = (columns.index(c) for c in ("x", "y", "z", "r"))
    pts = [(float(r[ix]), float(r[iy]), float(r[iz]), float(r[ir])) for r in rows]
    n = int(L // (1.2 * D))  # whole cells across the period, so the wrap meets its neighbours
    cell, grid = L / n, {}
    for k, (x, y, z, _) in enumerate(pts):
        grid.setdefault((int(x // cell), int(y // cell), int(z // cell)), []).append(k)
    pairs = 0
    for k, (x, y, z, r) in enumerate(pts):
        cx, cy, cz = int(x // cell), int(y // cell), int(z // cell)
        for dx in (-1, 0, 1):
            for dy in (-1, 0, 1):
                for dz in (-1, 0, 1):
                    for j in grid.get(((cx + dx) % n, (cy + dy) % n, cz + dz), ()):
                        if j <= k:
                            continue
                        u, v, w, s = pts[j]
                        ddx = (x - u + L / 2) % L - L / 2
                        ddy = (y - v + L / 2) % L - L / 2
                        if ddx * ddx + ddy * ddy + (z - w) ** 2 < (r + s) ** 2:
                            pairs += 1
    floor = sum(1 for (_, _, z, r) in pts if z < r)
    return (2 * pairs + floor) / len(pts)


def write_tiles(columns, rows, kx, ky, txt, data, shuffle):
    """kx x ky copies of the tile: a vdem particle file and a LAMMPS data file of the same
    particles in the same order (LAMMPS ids from 1); in a random order with shuffle."""
    ix, iy, iz, ir = (columns.index(c) for c in ("x", "y", "z", "r"))
    iv = [columns.index(c) for c in ("vx", "vy", "vz")]
    zmax = max(float(r[iz]) for r in rows)
    n = kx * ky * len(rows)
    with open(txt, "w") as f, open(data, "w") as g:
        f.write(f"# {kx} x {ky} tiles of the settled bed; columns: {' '.join(columns)}\n")
        g.write(f"settled bed, {kx} x {ky} tiles (tools/bench/scale.py)\n\n{n} atoms\n1 atom types\n\n"
                f"0.0 {kx * L!r} xlo xhi\n0.0 {ky * L!r} ylo yhi\n0.0 {zmax + 20 * D!r} zlo zhi\n\n"
                "Atoms\n\n")
        vel = []
        order = [(a, b, r) for a in range(kx) for b in range(ky) for r in rows]
        if shuffle:
            random.Random(1).shuffle(order)
        for k, (a, b, r) in enumerate(order, 1):
            x = float(r[ix]) + a * L
            y = float(r[iy]) + b * L
            out = list(r)
            out[ix], out[iy] = repr(x), repr(y)
            f.write(" ".join(out) + "\n")
            g.write(f"{k} 1 {2.0 * float(r[ir])!r} 2500.0 {x!r} {y!r} {r[iz]}\n")
            vel.append(f"{k} {r[iv[0]]} {r[iv[1]]} {r[iv[2]]} 0 0 0\n")
        g.write("\nVelocities\n\n")
        g.writelines(vel)
    return n


def lammps(work, data, p, steps, ranks):
    lmp = shutil.which("lmp")
    if not lmp:
        sys.exit("scale.py: LAMMPS (lmp) not found: tools/install-deps.sh --bench installs it")
    mpi = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), "--bind-to",
           "core"] if ranks > 1 else []
    shutil.copy(os.path.join(ROOT, "bench", "scale", "in.scale.lmp"), work)
    log = os.path.join(work, f"lmp{ranks}_{os.path.basename(data)}.log")
    out, _, rss = run_measured(mpi + [lmp, "-in", "in.scale.lmp", "-log", "none", "-var", "data",
                                      data, "-var", "kn", p["KN"], "-var", "etapp", p["ETAPP"],
                                      "-var", "etapw", p["ETAPW"], "-var", "dt", p["DT"], "-var",
                                      "nrun", str(steps)], work, log)
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", out)
    if not m:
        sys.exit(f"scale.py: no 'Loop time' line in LAMMPS' output ({log})")
    mem = re.search(r"Per MPI rank memory allocation \(min/avg/max\) = [0-9.]+ \| ([0-9.]+) \|", out)
    return {"seconds": float(m.group(1)), "steps": int(m.group(3)),
            "rank_mbytes": float(mem.group(1)) if mem else float("nan"), "rss": rss}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vdem", default=os.path.join(ROOT, "build", "apps", "vdem"))
    ap.add_argument("--tiles", default="1x1,2x5,10x10",
                    help="tilings KXxKY of the 1e4 tile, comma-separated")
    ap.add_argument("--settle", type=int, default=50000, help="steps settling the tile (untimed)")
    ap.add_argument("--steps", type=int, default=300, help="timed steps (at least)")
    ap.add_argument("--min-particle-steps", type=float, default=2e7,
                    help="timed steps raised to this over N")
    ap.add_argument("--no-lammps", action="store_true")
    ap.add_argument("--repeats", type=int, default=1, help="timings per code, the fastest kept")
    ap.add_argument("--shuffle", action="store_true", help="the particles in a random order")
    ap.add_argument("--work", help="work folder (default: a new temporary one)")
    ap.add_argument("--json", help="write the rows to this file")
    ap.add_argument("--plot", help="draw cost and memory per particle against N to this PNG")
    a = ap.parse_args()
    tilings = []
    for t in a.tiles.split(","):
        m = re.fullmatch(r"(\d+)x(\d+)", t.strip())
        if not m or int(m.group(1)) < 1 or int(m.group(2)) < 1:
            sys.exit(f"scale.py: --tiles: '{t}' is not KXxKY with positive integers (e.g. 2x5)")
        tilings.append((int(m.group(1)), int(m.group(2))))
    if a.steps < 1 or a.repeats < 1 or not a.min_particle_steps >= 0 or a.settle < 1:
        sys.exit("scale.py: --steps, --repeats and --settle must be positive, "
                 "--min-particle-steps not negative")
    if not os.access(a.vdem, os.X_OK):
        sys.exit(f"scale.py: no vdem at {a.vdem} (--vdem)")
    p = params()
    dt = float(p["DT"])
    work = a.work or tempfile.mkdtemp(prefix="vdem_scale_")
    os.makedirs(work, exist_ok=True)
    print(f"settled bed at scale: tiles of {N_TILE} spheres, {L_OVER_D} d x {L_OVER_D} d periodic, "
          f"dt = {dt:.4g} s; work folder {work}")

    # The tile: bench/settling's lattice, settled periodic.
    subprocess.run([sys.executable, os.path.join(SETTLING, "gen_scene.py"), str(N_TILE),
                    str(L_OVER_D), "--prefix", os.path.join(work, "lattice")], check=True,
                   capture_output=True)
    with open(os.path.join(work, "tile.yaml"), "w") as f:
        f.write(scene_yaml("lattice.xyzr", "material: bench_glass", L, L, a.settle * dt, dt,
                           "threads: 2\noutputs: {end_state: {file: tile.txt}}\n"))
    _, seconds, _ = run_measured([a.vdem, "run", "tile.yaml", "-q"], work,
                                 os.path.join(work, "tile.log"))
    columns, rows = read_end_state(os.path.join(work, "tile.txt"))
    iv = [columns.index(c) for c in ("vx", "vy", "vz")]
    vmax = max(math.sqrt(sum(float(r[i]) ** 2 for i in iv)) for r in rows)
    cpp = contacts_per_particle(columns, rows)
    print(f"tile settled over {a.settle} steps ({a.settle * dt:.4g} s) in {seconds:.1f} s: fastest "
          f"sphere {vmax:.3g} m/s, {cpp:.2f} contacts per particle")

    results = []
    for kx, ky in tilings:
        tag = f"{kx}x{ky}"
        n = write_tiles(columns, rows, kx, ky, os.path.join(work, f"bed_{tag}.txt"),
                        os.path.join(work, f"bed_{tag}.data"), a.shuffle)
        steps = max(a.steps, int(math.ceil(a.min_particle_steps / n)))
        cols = f"columns: [{', '.join(columns)}]"
        with open(os.path.join(work, f"bed_{tag}.yaml"), "w") as f:
            f.write(scene_yaml(f"bed_{tag}.txt", cols, kx * L, ky * L, 10 * dt, dt))
        _, run_seconds, rss = run_measured([a.vdem, "run", f"bed_{tag}.yaml", "-q"], work,
                                           os.path.join(work, f"run_{tag}.log"))
        row = {"tiles": tag, "n": n, "steps": steps, "vdem_rss": rss, "vdem_run_seconds": run_seconds}
        times = {}
        for _ in range(max(1, a.repeats)):
            out = subprocess.run([a.vdem, "bench", os.path.join(work, f"bed_{tag}.yaml"), "--steps",
                                  str(steps), "--search", "verlet_list", "--threads", "1,2",
                                  "--json"], check=True, capture_output=True, text=True).stdout
            for line in out.splitlines():
                if line.startswith("{") and '"search"' in line:
                    r = json.loads(line)
                    times.setdefault(f"vdem_{r['threads']}", []).append(r["seconds_per_step"])
            if not a.no_lammps:
                for ranks in (1, 2):
                    r = lammps(work, os.path.join(work, f"bed_{tag}.data"), p, steps, ranks)
                    times.setdefault(f"lammps_{ranks}", []).append(r["seconds"] / r["steps"])
                    if ranks == 1:
                        row["lammps_rss"], row["lammps_rank_mbytes"] = r["rss"], r["rank_mbytes"]
        for key, t in times.items():
            row[key], row[key + "_spread"] = min(t), max(t) / min(t)
        results.append(row)
        print(f"  {tag}: N = {n}, {steps} steps timed, done", flush=True)

    ns = lambda s, n: 1e9 * s / n
    print(f"\nns per particle-step (s/step / N), {'vdem (verlet_list)':>24} | "
          f"{'' if a.no_lammps else 'LAMMPS (bin + skin)'}")
    print(f"{'tiles':>6} {'N':>8} {'steps':>6} {'1 thread':>9} {'2 threads':>9}"
          + ("" if a.no_lammps else f" {'1 rank':>8} {'2 ranks':>8} {'vdem/LAMMPS 1':>13} "
             f"{'2':>5}"))
    for r in results:
        line = (f"{r['tiles']:>6} {r['n']:>8} {r['steps']:>6} {ns(r['vdem_1'], r['n']):>9.1f} "
                f"{ns(r['vdem_2'], r['n']):>9.1f}")
        if not a.no_lammps:
            line += (f" {ns(r['lammps_1'], r['n']):>8.1f} {ns(r['lammps_2'], r['n']):>8.1f} "
                     f"{r['lammps_1'] / r['vdem_1']:>12.2f}x {r['lammps_2'] / r['vdem_2']:>4.2f}x")
        print(line)
    if a.repeats > 1:
        keys = ["vdem_1", "vdem_2"] + ([] if a.no_lammps else ["lammps_1", "lammps_2"])
        print(f"(fastest of {a.repeats}; slowest / fastest: " + "; ".join(
            f"{r['tiles']} " + " ".join(f"{r[k + '_spread']:.2f}" for k in keys) for r in results)
            + ")")
    print(f"\n{'tiles':>6} {'N':>8} {'vdem peak RSS':>14} {'vdem run 10 steps':>18}"
          + ("" if a.no_lammps else f" {'LAMMPS peak RSS':>16} {'LAMMPS rank memory':>19}"))
    for r in results:
        line = (f"{r['tiles']:>6} {r['n']:>8} {r['vdem_rss'] / 1e6:>11.1f} MB "
                f"{r['vdem_run_seconds']:>16.2f} s")
        if not a.no_lammps:
            line += f" {r['lammps_rss'] / 1e6:>13.1f} MB {r['lammps_rank_mbytes']:>16.1f} MB"
        print(line)
    by_n = sorted(results, key=lambda r: r["n"])
    for lo, hi in zip(by_n, by_n[1:]):
        if hi["n"] > lo["n"]:
            dn = hi["n"] - lo["n"]
            line = (f"memory per particle from N = {lo['n']} to {hi['n']}: vdem "
                    f"{(hi['vdem_rss'] - lo['vdem_rss']) / dn:.0f} bytes")
            if not a.no_lammps:
                line += f", LAMMPS {(hi['lammps_rss'] - lo['lammps_rss']) / dn:.0f} bytes"
            print(line)
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"contacts_per_particle": cpp, "rows": results}, f, indent=1)
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, (ax, bx) = plt.subplots(1, 2, figsize=(10, 4))
        x = [r["n"] for r in by_n]
        series = [("vdem_1", "vdem, 1 thread", "C0", "-"), ("vdem_2", "vdem, 2 threads", "C0", "--")]
        if not a.no_lammps:
            series += [("lammps_1", "LAMMPS, 1 rank", "C3", "-"),
                       ("lammps_2", "LAMMPS, 2 ranks", "C3", "--")]
        for key, label, color, style in series:
            ax.plot(x, [ns(r[key], r["n"]) for r in by_n], style, color=color, marker="o",
                    label=label)
        ax.set_xscale("log")
        ax.set_ylim(bottom=0)
        ax.set_xlabel("particles N")
        ax.set_ylabel("ns per particle-step")
        ax.set_title("settled bed, periodic x, y: cost per particle-step")
        ax.legend()
        bx.plot(x, [r["vdem_rss"] / 1e6 for r in by_n], "-o", color="C0", label="vdem")
        if not a.no_lammps:
            bx.plot(x, [r["lammps_rss"] / 1e6 for r in by_n], "-o", color="C3",
                    label="LAMMPS (1 rank)")
        bx.set_xscale("log")
        bx.set_yscale("log")
        bx.set_xlabel("particles N")
        bx.set_ylabel("peak resident memory (MB)")
        bx.set_title("memory (the slope: bytes per particle)")
        bx.legend()
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print(f"plot: {a.plot}")


if __name__ == "__main__":
    main()
