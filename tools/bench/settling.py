#!/usr/bin/env python3
"""The many-particle settling benchmark: vdem and LAMMPS on the same scene, in one run.

    tools/bench/settling.py                      # N = 10,000, landing segment (steps 20k-30k)
    tools/bench/settling.py --segment settled    # the settled bed (steps 50k-60k)
    tools/bench/settling.py --n 50000            # L = 45 d
    tools/bench/settling.py --mu 0.5             # with friction (below)
    tools/bench/settling.py --mu 0.5 --rolling 0.1   # and rolling resistance

Scene and LAMMPS inputs: bench/settling/ (copied from the project's shared bench-settling
definition). Both codes start from the same generated lattice, settle untimed to the start of
the segment, then time the segment: vdem by `vdem bench` for each neighbour search and thread
count, LAMMPS by its own loop timer on 1 and 2 MPI ranks. Prints particle-steps per second and
the ratios. Needs the Debian packages lammps and openmpi-bin (tools/install-deps.sh --bench).

--mu MU adds friction to every contact, pair and wall, in both codes: vdem's linear tangential
law with k_t = 2/7 k_n (LAMMPS' default for its older pair gran/hooke/history) and no
tangential dashpot; LAMMPS' `tangential linear_history k_t 0 MU` (bench/settling/
common_friction.lmp). The two bound the tangential force differently while the normal force
pulls (vdem: its spring part, LAMMPS: |F_n|) and take the lever at r - delta/2 (vdem) or r
(LAMMPS' walls): the same cost per contact, not the same trajectories.

--rolling MU_R (with --mu) adds rolling resistance with a spring, a Coulomb-like cap at
mu_r R* |F_n| and no dashpot: vdem's `epsd` law (damping 0, k_r = 2.25 mu_r^2 R*^2 k_n) and
LAMMPS' `rolling sds k_roll 0 MU_R`, whose spring acts on a rolling displacement (a length,
R* times the rolled angle) with the torque R* F_roll, so k_roll = 2.25 mu_r^2 k_n is the same
angular stiffness.
"""
import argparse
import json
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BENCH = os.path.join(ROOT, "bench", "settling")
SEGMENTS = {"landing": (20000, 10000), "settled": (50000, 10000)}


def params():
    out = subprocess.run([sys.executable, os.path.join(BENCH, "params.py")], check=True,
                         capture_output=True, text=True).stdout
    return dict(line.split("=") for line in out.split())


def run(cmd, cwd, log):
    with open(log, "w") as f:
        r = subprocess.run(cmd, cwd=cwd, stdout=f, stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"settling.py: {' '.join(cmd)} failed (exit {r.returncode}); see {log}")
    return open(log).read()


def lammps(work, data, p, L, settle, steps, ranks, mu, mu_r):
    lmp = shutil.which("lmp")
    if not lmp:
        sys.exit("settling.py: LAMMPS (lmp) not found: tools/install-deps.sh --bench installs it")
    common = ["-var", "kn", p["KN"], "-var", "etapp", p["ETAPP"], "-var", "etapw", p["ETAPW"],
              "-var", "dt", p["DT"], "-var", "L", str(L), "-var", "thermo", "10000", "-log", "none"]
    if mu is not None:
        common += ["-var", "common", "common_friction.lmp", "-var", "kt",
                   repr(2.0 / 7.0 * float(p["KN"])), "-var", "mu", repr(mu), "-var", "rolling",
                   "" if mu_r is None else
                   f"rolling sds {2.25 * mu_r * mu_r * float(p['KN'])!r} 0 {mu_r!r}"]
    mpi = ["mpirun", "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), "--bind-to",
           "core"] if ranks > 1 else []
    tag = f"lmp{ranks}"
    for f in ("common.lmp", "common_friction.lmp", "in.settle.lmp", "in.timed.lmp"):
        shutil.copy(os.path.join(BENCH, f), work)
    run(mpi + [lmp, "-in", "in.settle.lmp", "-var", "data", data, "-var", "nsettle", str(settle),
               "-var", "tag", tag + "_settle"] + common, work, os.path.join(work, tag + "_settle.log"))
    out = run(mpi + [lmp, "-in", "in.timed.lmp", "-var", "rst", tag + "_settle.restart",
                     "-var", "nrun", str(steps), "-var", "tag", tag + "_timed"] + common,
              work, os.path.join(work, tag + "_timed.log"))
    m = re.search(r"Loop time of ([0-9.eE+-]+) on (\d+) procs for (\d+) steps with (\d+) atoms", out)
    if not m:
        sys.exit(f"settling.py: no 'Loop time' line in LAMMPS' output ({work}/{tag}_timed.log)")
    seconds, nsteps, atoms = float(m.group(1)), int(m.group(3)), int(m.group(4))
    return {"code": "LAMMPS", "search": "bin + skin", "threads": ranks, "steps": nsteps,
            "seconds": seconds, "particle_steps_per_second": atoms * nsteps / seconds}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=10000, choices=[10000, 50000])
    ap.add_argument("--segment", choices=sorted(SEGMENTS), default="landing")
    ap.add_argument("--vdem", default=os.path.join(ROOT, "build", "apps", "vdem"))
    ap.add_argument("--searches", default="verlet_list,cell_list,all_pairs")
    ap.add_argument("--no-lammps", action="store_true")
    ap.add_argument("--mu", type=float, help="friction coefficient (default: frictionless)")
    ap.add_argument("--rolling", type=float, metavar="MU_R",
                    help="rolling friction coefficient (with --mu; default: none)")
    a = ap.parse_args()
    if a.mu is not None and not a.mu > 0:
        sys.exit(f"settling.py: --mu must be positive, got {a.mu}")
    if a.rolling is not None and (a.mu is None or not a.rolling > 0):
        sys.exit(f"settling.py: --rolling needs --mu and must be positive, got {a.rolling}")
    L_over_d = {10000: 20, 50000: 45}[a.n]
    L = L_over_d * 1e-3
    settle, steps = SEGMENTS[a.segment]
    work = tempfile.mkdtemp(prefix="vdem_bench_")
    subprocess.run([sys.executable, os.path.join(BENCH, "gen_scene.py"), str(a.n), str(L_over_d),
                    "--prefix", os.path.join(work, "scene")], check=True, capture_output=True)
    # The vdem scene: data/scenes/settling_10k.yaml with this N's particle file and walls.
    scene = open(os.path.join(ROOT, "data", "scenes", "settling_10k.yaml")).read()
    # Only the walls' 0.02 (the box side): the step's fraction_of_collision_time is 0.02 too (an
    # earlier version replaced both, so --n 50000 ran at 2.25 times the step).
    if scene.count("[0.02, 0, 0]") != 1 or scene.count("[0, 0.02, 0]") != 1:
        sys.exit("settling.py: data/scenes/settling_10k.yaml's walls are not where this script "
                 "expects them (x_max at [0.02, 0, 0], y_max at [0, 0.02, 0])")
    scene = (scene.replace("settling_10k.xyzr", "scene.xyzr")
             .replace("[0.02, 0, 0]", f"[{L!r}, 0, 0]").replace("[0, 0.02, 0]", f"[0, {L!r}, 0]"))
    if a.mu is not None:
        plain = "end_of_contact: pull}"
        if plain not in scene:
            sys.exit("settling.py: data/scenes/settling_10k.yaml has no 'end_of_contact: pull}' "
                     "to add friction after")
        scene = scene.replace(plain, "end_of_contact: pull,\n          tangential: {law: linear, "
                              f"k_t_ratio: {2.0 / 7.0!r}, damping: 0.0, friction: {a.mu!r}}}" +
                              ("}" if a.rolling is None else
                               f",\n          rolling: {{law: epsd, friction: {a.rolling!r}, damping: 0.0}}}}"))
    with open(os.path.join(work, "scene.yaml"), "w") as f:
        f.write(scene)
    p = params()
    print(f"settling benchmark: N = {a.n}, L = {L_over_d} d, "
          f"{'frictionless' if a.mu is None else f'mu = {a.mu}, k_t = 2/7 k_n'}"
          f"{'' if a.rolling is None else f', rolling mu_r = {a.rolling} (epsd / sds)'}, segment '{a.segment}' = steps "
          f"{settle}-{settle + steps}, dt = {float(p['DT']):.4g} s; work folder {work}")
    out = subprocess.run([a.vdem, "bench", os.path.join(work, "scene.yaml"), "--settle", str(settle),
                          "--steps", str(steps), "--search", a.searches, "--threads", "1,2",
                          "--all-pairs-steps", "20", "--json"],
                         check=True, capture_output=True, text=True).stdout
    lines = [json.loads(l) for l in out.splitlines() if l.startswith("{")]
    rows = [dict(l, code="vdem") for l in lines if "search" in l]
    round_off = [l for l in lines if "round_off_check_steps" in l]
    if not a.no_lammps:
        for ranks in (1, 2):
            rows.append(lammps(work, os.path.join(work, "scene.data"), p, L, settle, steps, ranks,
                               a.mu, a.rolling))
    print(f"\n{'code':<7} {'search':<12} {'threads':>7} {'steps':>6} {'s/step':>10} "
          f"{'particle-steps/s':>17}")
    for r in rows:
        print(f"{r['code']:<7} {r['search']:<12} {r['threads']:>7} {r['steps']:>6} "
              f"{r['seconds'] / r['steps']:>10.4g} {r['particle_steps_per_second']:>17.4g}")
    best = {(r["code"], r["threads"]): r for r in rows
            if r["code"] == "LAMMPS" or r["search"] == "verlet_list"}
    print()
    for t in (1, 2):
        if ("vdem", t) in best and ("LAMMPS", t) in best:
            ratio = best[("vdem", t)]["particle_steps_per_second"] / best[("LAMMPS", t)]["particle_steps_per_second"]
            print(f"vdem (verlet_list, {t} thread{'s' if t > 1 else ''}) / LAMMPS ({t} rank{'s' if t > 1 else ''}): "
                  f"{ratio:.2f}x particle-steps per second")
    if ("vdem", 1) in best and ("vdem", 2) in best:
        v1, v2 = best[("vdem", 1)], best[("vdem", 2)]
        print(f"vdem speed-up on 2 threads: {v2['particle_steps_per_second'] / v1['particle_steps_per_second']:.2f}x")
    for r in round_off:
        print(f"vdem {r['threads']} threads vs 1 after {r['round_off_check_steps']} steps: largest position "
              f"difference {r['max_position_difference']:.3g} m (round-off; chaos amplifies it over "
              f"thousands of steps)")


if __name__ == "__main__":
    main()
