#!/usr/bin/env python3
"""Silo discharge against Beverloo's correlation: a validation study, over orifice sizes and seeds.

    tools/validation/beverloo.py                       # D0/d = 5, 6, 7, 8; seeds 1, 2, 3
    tools/validation/beverloo.py --plot doc/images/beverloo.png --json beverloo.json
    tools/validation/beverloo.py --seeds 1 --orifices 6 --count 3000   # a quick look

Beverloo, Leniger and van de Velde (1961) found the mass rate of a granular material through
a circular orifice of diameter D0 in a flat-bottomed silo to be

    W = C rho_b sqrt(g) (D0 - k d)^(5/2)

with rho_b the bulk density, d the particle diameter, C near 0.58 and k about 1.4-1.5 for
spheres (the values most quoted since Nedderman, Tuzun, Savage and Houlsby's review, 1982;
reported C from 0.55 to 0.65, k from about 1 to 3 over materials). The rate does not depend on
the fill height once the head is more than a few orifice diameters (here the bed is some 65 mm,
2.7 D0 at 8 d, and falls by a sixth during that run), and the correlation is stated for D0
above about 6 d, with the silo wide enough (its diameter above about 2.5 D0: the 8 d orifice is
at that limit) that its wall does not reach the flow. This script checks vdem against it
as a validation (an empirical law, not an exact one): a frictional bed is poured into a
cylinder (`insert:`, one seed each), settled with the floor closed and written with
`outputs.end_state`; for each orifice a run starts from that bed with the floor's `opening`
cut, and an outlet below logs each sphere (`outputs.discharge_csv`). The rate is the
least-squares slope of the discharged mass over the window after the start-up transient (the
times are when spheres reach the outlet 20 mm below the floor, some 0.05 s after the orifice;
and the bed, read back without its tangential springs, sags a little as the floor opens: the
window starts at 0.1 s to leave both behind);
rho_b is measured in the settled bed (the spheres' volume with centres in a core region away
from the wall, floor and top, times the density). Printed: each orifice's rate over seeds
(mean, standard deviation) beside Beverloo's with C = 0.58, k = 1.5, and the C and k that fit
the means (W^(2/5) is linear in D0: the slope gives C, the intercept k), over D0 >= 6 d and
over all sizes. A run whose spheres stop leaving before the window ends (an arch over the
orifice) is reported as clogged and left out. --reuse keeps the runs a work folder holds.

The scene: spheres of diameter 2.7-3.3 mm (uniform radii, so that the bed does not crystallise),
glass (2500 kg/m^3), linear spring-dashpot k_n = 2000 N/m, e_n = 0.5, linear tangential law
(k_t = 0.8 k_n, damping 0.5, friction 0.5 with each other and the walls), no rolling
resistance; a cylinder of radius 30 mm (D_s = 20 d = 2.5 D0 at D0 = 8 d), a flat floor, 8000
spheres (a bed some 65 mm deep, 2.7 D0 at 8 d). Velocity Verlet at t_c/50.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
from concurrent.futures import ThreadPoolExecutor

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "bench"))
from end_state_file import read_end_state  # noqa: E402
D, RHO, R_SILO, G = 3.0e-3, 2500.0, 0.03, 9.81
C_BEVERLOO, K_BEVERLOO = 0.58, 1.5


def scene(end_time, particles, floor_extra="", extra="", threads=1):
    return f"""# tools/validation/beverloo.py
gravity: [0.0, 0.0, -9.81]
materials:
  - {{name: glass, density: {RHO}}}
contact:
  law: linear_spring_dashpot
  k_n: 2.0e3
  e_n: 0.5
  tangential: {{law: linear, k_t_ratio: 0.8, damping: 0.5, friction: 0.5}}
walls:
  - cylinder: {{point: [0.0, 0.0, 0.0], axis: [0.0, 0.0, 1.0], radius: {R_SILO}, side: inside,
               name: silo}}
  - plane: {{point: [0.0, 0.0, 0.0], normal: [0.0, 0.0, 1.0], name: floor{floor_extra}}}
{particles}
neighbor_search: {{method: verlet_list}}
integrator: velocity_verlet
time_step: {{fraction_of_collision_time: 0.02}}
end_time: {end_time!r}
threads: {threads}
{extra}"""


def run(vdem, work, name, text):
    path = os.path.join(work, name + ".yaml")
    with open(path, "w") as f:
        f.write(text)
    with open(os.path.join(work, name + ".log"), "w") as log:
        r = subprocess.run([vdem, "run", path, "--quiet"], cwd=work, stdout=log,
                           stderr=subprocess.STDOUT)
    if r.returncode != 0:
        sys.exit(f"beverloo.py: vdem run {path} failed (exit {r.returncode}); see "
                 f"{os.path.join(work, name + '.log')}")


def bulk_density(columns, rows):
    """rho times the spheres' volume with centres in the core (r < R - 3 d, 3 d above the floor,
    3 d below the highest centre) over the core's volume, and the bed's height."""
    ix, iy, iz, ir = (columns.index(c) for c in ("x", "y", "z", "r"))
    top = max(float(r[iz]) for r in rows)
    lo, hi, rc = 3 * D, top - 3 * D, R_SILO - 3 * D
    vol = sum(4.0 / 3.0 * math.pi * float(r[ir]) ** 3 for r in rows
              if lo < float(r[iz]) < hi and math.hypot(float(r[ix]), float(r[iy])) < rc)
    return RHO * vol / (math.pi * rc * rc * (hi - lo)), top


class Clogged(Exception):
    pass


def rate(csv_path, window):
    """Least-squares slope of the cumulative discharged mass against time over the window, kg/s,
    and the mass that left in all; Clogged if the flow stopped within the window (no sphere in
    its last fifth, or fewer than 20 in it)."""
    t, m, total = [], [], 0.0
    with open(csv_path) as f:
        next(f)
        for line in f:
            w = line.split(",")
            total += float(w[4])
            if window[0] <= float(w[0]) <= window[1]:
                t.append(float(w[0]))
                m.append(total)
    if len(t) < 20 or t[-1] < window[1] - 0.2 * (window[1] - window[0]):
        raise Clogged(f"{len(t)} spheres in the window, the last at t = "
                      f"{t[-1] if t else float('nan'):.3g} s")
    tm, mm = sum(t) / len(t), sum(m) / len(m)
    slope = sum((a - tm) * (b - mm) for a, b in zip(t, m)) / sum((a - tm) ** 2 for a in t)
    return slope, total


def beverloo(d0, rho_b, c=C_BEVERLOO, k=K_BEVERLOO):
    return c * rho_b * math.sqrt(G) * (d0 - k * D) ** 2.5


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vdem", default=os.path.join(ROOT, "build", "apps", "vdem"))
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--orifices", default="5,6,7,8", help="D0 / d, comma-separated")
    ap.add_argument("--count", type=int, default=8000)
    ap.add_argument("--fill-time", type=float, default=0.45, help="s, pouring and settling")
    ap.add_argument("--discharge-time", type=float, default=0.35, help="s after opening")
    ap.add_argument("--window", default="0.1,0.35", help="s: the fit's window after opening")
    ap.add_argument("--jobs", type=int, default=2, help="runs at once (each on one thread)")
    ap.add_argument("--work", help="work folder (default: a new temporary one)")
    ap.add_argument("--json", help="write the results to this file")
    ap.add_argument("--plot", help="draw the rates against D0 with Beverloo's to this PNG")
    ap.add_argument("--reuse", action="store_true",
                    help="keep the fills and discharges the work folder already holds")
    a = ap.parse_args()
    seeds = [int(s) for s in a.seeds.split(",")]
    ratios = sorted({float(s) for s in a.orifices.split(",")})
    if len(seeds) != len(set(seeds)) or min(ratios) <= K_BEVERLOO + 1.0:
        sys.exit(f"beverloo.py: seeds must differ, and D0/d exceed {K_BEVERLOO + 1.0:g} "
                 "(Beverloo's D0 - k d must be positive)")
    window = tuple(float(s) for s in a.window.split(","))
    if len(window) != 2 or not 0 <= window[0] < window[1] <= a.discharge_time:
        sys.exit(f"beverloo.py: --window must be two times in [0, --discharge-time], got {a.window}")
    work = a.work or tempfile.mkdtemp(prefix="vdem_beverloo_")
    os.makedirs(work, exist_ok=True)
    print(f"Beverloo validation: {a.count} spheres, d = {D * 1e3:g} mm (radii 1.35-1.65 mm), "
          f"silo D_s = {2e3 * R_SILO:g} mm, D0/d = {a.orifices}, seeds {a.seeds}; work folder {work}",
          flush=True)

    def fill(seed):
        insert = (f"insert:\n  - region: {{cylinder: {{base: [0.0, 0.0, 0.002], axis: [0.0, 0.0, "
                  f"1.0], radius: {R_SILO}, length: 0.25}}}}\n    count: {a.count}\n"
                  f"    radius: {{uniform: {{min: 0.00135, max: 0.00165}}}}\n"
                  f"    material: glass\n    seed: {seed}")
        if not (a.reuse and os.path.exists(os.path.join(work, f"fill_{seed}.txt"))):
            run(a.vdem, work, f"fill_{seed}",
                scene(a.fill_time, insert,
                      extra=f"outputs: {{end_state: {{file: fill_{seed}.txt}}}}\n"))
        columns, rows = read_end_state(os.path.join(work, f"fill_{seed}.txt"))
        iv = [columns.index(c) for c in ("vx", "vy", "vz")]
        vmax = max(math.sqrt(sum(float(r[i]) ** 2 for i in iv)) for r in rows)
        rho_b, top = bulk_density(columns, rows)
        return columns, rho_b, top, vmax

    def discharge(seed, ratio, columns):
        d0 = ratio * D
        name = f"discharge_{seed}_{ratio:g}"
        particles = (f"particles: {{file: fill_{seed}.txt, columns: [{', '.join(columns)}]}}\n"
                     "allow_initial_overlap: true")
        outlet = ("outlets:\n  - {name: below, region: {half_space: {point: [0.0, 0.0, -0.02], "
                  "normal: [0.0, 0.0, -1.0]}}}\n")
        if not (a.reuse and os.path.exists(os.path.join(work, name + ".csv"))):
            run(a.vdem, work, name,
                scene(a.discharge_time, particles, f", opening: {0.5 * d0!r}",
                      outlet + f"outputs: {{discharge_csv: {{file: {name}.csv}}}}\n"))
        try:
            return rate(os.path.join(work, name + ".csv"), window)
        except Clogged as e:
            print(f"seed {seed}, D0 = {ratio:g} d: clogged ({e}), left out", flush=True)
            return None

    with ThreadPoolExecutor(max_workers=max(1, a.jobs)) as pool:
        fills = dict(zip(seeds, pool.map(fill, seeds)))
        for s, (_, rho_b, top, vmax) in fills.items():
            print(f"seed {s}: settled bed {top * 1e3:.1f} mm high (highest centre), bulk density "
                  f"{rho_b:.1f} kg/m^3 (solid fraction {rho_b / RHO:.3f}), fastest sphere "
                  f"{vmax:.3g} m/s", flush=True)
        jobs = {(s, q): pool.submit(discharge, s, q, fills[s][0]) for s in seeds for q in ratios}
        rates = {key: f.result() for key, f in jobs.items()}
    rates = {key: r for key, r in rates.items() if r is not None}

    rho_b = sum(f[1] for f in fills.values()) / len(fills)
    print(f"\nbulk density over seeds: {rho_b:.1f} kg/m^3; window {window[0]}-{window[1]} s after "
          "opening")
    print(f"{'D0/d':>5} {'D0 (mm)':>8} {'W vdem (kg/s)':>14} {'sd over seeds':>14} "
          f"{'Beverloo':>9} {'vdem / Beverloo':>16}")
    rows = []
    for q in ratios:
        w = [rates[(s, q)][0] for s in seeds if (s, q) in rates]
        if not w:
            print(f"{q:>5g} {q * D * 1e3:>8.1f}   every seed clogged")
            continue
        mean = sum(w) / len(w)
        sd = math.sqrt(sum((x - mean) ** 2 for x in w) / (len(w) - 1)) if len(w) > 1 else 0.0
        wb = beverloo(q * D, rho_b)
        rows.append({"D0_over_d": q, "rates": w, "mean": mean, "sd": sd, "beverloo": wb})
        print(f"{q:>5g} {q * D * 1e3:>8.1f} {mean:>14.4g} {sd:>14.2g} {wb:>9.4g} {mean / wb:>16.3f}")
    def fit_of(rows_in):
        """C and k from a straight line through (D0, W^(2/5)); None with fewer than 2 sizes."""
        if len(rows_in) < 2:
            return None
        x = [r["D0_over_d"] * D for r in rows_in]
        y = [r["mean"] ** 0.4 for r in rows_in]
        xm, ym = sum(x) / len(x), sum(y) / len(y)
        slope = sum((p - xm) * (q - ym) for p, q in zip(x, y)) / sum((p - xm) ** 2 for p in x)
        if not slope > 0:
            return None
        return {"C": slope ** 2.5 / (rho_b * math.sqrt(G)), "k": -(ym - slope * xm) / (slope * D)}

    fit = fit_of([r for r in rows if r["D0_over_d"] >= 6])
    fit_all = fit_of(rows)
    print()
    for label, f in (("D0 >= 6 d", fit), ("every size", fit_all)):
        if f:
            print(f"fit of W^(2/5) = (C rho_b sqrt(g))^(2/5) (D0 - k d) to the means, {label}: "
                  f"C = {f['C']:.3f}, k = {f['k']:.2f}")
    print(f"(Beverloo as quoted: C = {C_BEVERLOO}, k = {K_BEVERLOO}; reported C 0.55-0.65, "
          "k about 1-3)")
    if a.json:
        with open(a.json, "w") as f:
            json.dump({"bulk_density": rho_b, "fills": {str(s): list(v[1:]) for s, v in fills.items()},
                       "rows": rows, "fit_from_6d": fit, "fit_all": fit_all, "window": window},
                      f, indent=1)
    if a.plot:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
        fig, ax = plt.subplots(figsize=(6, 4.2))
        for s in seeds:
            qs = [q for q in ratios if (s, q) in rates]
            ax.plot(qs, [rates[(s, q)][0] for q in qs], "o", color="C0", alpha=0.5,
                    label="vdem, each seed" if s == seeds[0] else None)
        ax.errorbar([r["D0_over_d"] for r in rows], [r["mean"] for r in rows],
                    yerr=[r["sd"] for r in rows], fmt="s", color="C0", capsize=3,
                    label="vdem, mean and sd over seeds")
        lo_q = max(min(ratios) - 0.5, K_BEVERLOO + 0.5)
        qq = [lo_q + i * (max(ratios) + 0.5 - lo_q) / 50 for i in range(51)]
        ax.plot(qq, [beverloo(q * D, rho_b) for q in qq], "-", color="C3",
                label=f"Beverloo, C = {C_BEVERLOO}, k = {K_BEVERLOO}")
        ax.fill_between(qq, [beverloo(q * D, rho_b, 0.55, 1.6) for q in qq],
                        [beverloo(q * D, rho_b, 0.65, 1.3) for q in qq], color="C3", alpha=0.15,
                        label="C 0.55-0.65 with k 1.6-1.3")
        if fit:
            ax.plot(qq, [beverloo(q * D, rho_b, fit["C"], fit["k"]) for q in qq], "--", color="C0",
                    label=f"fit from 6 d: C = {fit['C']:.2f}, k = {fit['k']:.2f}")
        if min(qq) < 6:
            ax.axvspan(min(qq), 6, color="0.9", zorder=0, label="D0 < 6 d: outside the stated range")
        ax.set_xlabel("orifice diameter D0 / d")
        ax.set_ylabel("discharge rate W (kg/s)")
        ax.set_title("silo discharge: vdem against Beverloo")
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(a.plot, dpi=110)
        print(f"plot: {a.plot}")


if __name__ == "__main__":
    main()
