#!/usr/bin/env python3
"""Regenerates doc/verification-report.md and its figures from fresh runs:

    cmake --build --preset default && /usr/bin/python3 tools/report/make_report.py

Runs `vdem verify --all` (every case, variant and point: the table of the first section),
`vdem verify DEM02` (both variants) and `vdem study DEM02`, then draws with matplotlib:
the seed's two figures from our runs (apex height against bounce with the hard-sphere lines;
percent difference against bounce, the three k_n side by side), MFIX's way beside MFIX's
published table, and the work-precision diagram with the error against the step. Then runs
tools/bench/dem02.py (with LAMMPS when `lmp` is installed: tools/install-deps.sh --bench) for
the cost per step, the sweep's wall time and the same point run in LAMMPS.
"""
import csv
import json
import math
import os
import shutil
import subprocess
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VDEM = os.path.join(ROOT, "build", "apps", "vdem")
OUT = os.path.join(ROOT, "out", "report")
IMG = os.path.join(ROOT, "doc", "images")
KN = [5e4, 5e5, 5e6]


def run(args):
    subprocess.run([VDEM] + args, check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL, cwd=ROOT)


def rows(path):
    return list(csv.DictReader(open(path)))


def by_point(data):
    out = defaultdict(list)
    for r in data:
        out[(float(r["k_n"]), float(r["e_n"]))].append(r)
    return out


def main():
    os.makedirs(OUT, exist_ok=True)
    os.makedirs(IMG, exist_ok=True)
    run(["verify", "DEM02", "--csv", os.path.join(OUT, "dem02.csv")])
    run(["verify", "DEM02", "--variant", "mfix", "--csv", os.path.join(OUT, "dem02_mfix.csv")])
    run(["study", "DEM02", "--variant", "default", "--csv", os.path.join(OUT, "dem02_study.csv")])
    default = by_point(rows(os.path.join(OUT, "dem02.csv")))
    mfix = by_point(rows(os.path.join(OUT, "dem02_mfix.csv")))
    study = rows(os.path.join(OUT, "dem02_study.csv"))
    ens = sorted({e for _, e in default}, reverse=True)
    colours = dict(zip(ens, plt.cm.viridis([i / (len(ens) - 1) for i in range(len(ens))])))

    # Seed fig. 4.5: apex against bounce, hard-sphere lines, our runs as symbols.
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    for ax, k in zip(axes, KN):
        for e in ens:
            pts = default[(k, e)]
            b = [int(float(r["bounce"])) for r in pts]
            ax.plot(b, [float(r["apex_hard_sphere_m"]) for r in pts], "-", c=colours[e], lw=1)
            ax.plot(b, [float(r["apex_sim_m"]) for r in pts], "o", c=colours[e], ms=4,
                    label=f"e_n = {e:g}")
        ax.set_title(f"k_n = {k:g} N/m")
        ax.set_xlabel("bounce k")
    axes[0].set_ylabel("apex height of the centre (m)")
    axes[0].legend(fontsize=8)
    fig.suptitle("DEM02: vdem (symbols) against the hard-sphere apex (lines), seed fig. 4.5")
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, "dem02_apex.png"), dpi=100)

    # Seed fig. 4.6: percent difference from the hard-sphere apex, with the exact soft model.
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    for ax, k in zip(axes, KN):
        for e in ens:
            if e >= 1.0:
                continue
            pts = default[(k, e)]
            b = [int(float(r["bounce"])) for r in pts]
            ax.plot(b, [abs(float(r["diff_hs_exact_pct"])) for r in pts], "-", c=colours[e], lw=1)
            ax.plot(b, [abs(float(r["diff_hs_sim_pct"])) for r in pts], "o", c=colours[e], ms=4,
                    label=f"e_n = {e:g}")
        ax.set_title(f"k_n = {k:g} N/m")
        ax.set_xlabel("bounce k")
    axes[0].set_ylabel("|apex - hard-sphere apex| / hard-sphere apex (%)")
    axes[0].legend(fontsize=8)
    fig.suptitle("DEM02: difference from the hard-sphere formula, vdem (symbols) and the exact "
                 "soft model (lines), seed fig. 4.6")
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, "dem02_difference.png"), dpi=100)

    # MFIX's way beside MFIX's table.
    fig, axes = plt.subplots(1, 3, figsize=(13, 4), sharey=True)
    worst_mfix = 0.0
    for ax, k in zip(axes, KN):
        for e in ens:
            pts = mfix[(k, e)]
            b = [int(float(r["bounce"])) for r in pts]
            ax.plot(b, [float(r["apex_mfix_m"]) for r in pts], "-", c=colours[e], lw=2, alpha=0.5)
            ax.plot(b, [float(r["apex_vdem_m"]) for r in pts], ".", c=colours[e], ms=4,
                    label=f"e_n = {e:g}")
            worst_mfix = max([worst_mfix] + [abs(float(r["vdem_vs_mfix_pct"])) for r in pts])
        ax.set_title(f"k_n = {k:g} N/m")
        ax.set_xlabel("apex number (MFIX's rule)")
    axes[0].set_ylabel("apex height (m)")
    axes[0].legend(fontsize=8)
    fig.suptitle("DEM02 run as MFIX runs it: vdem (dots) on MFIX's published heights (lines)")
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, "dem02_mfix.png"), dpi=100)

    # Work-precision and error against step.
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    orders = {}
    for integ in ["symplectic_euler", "velocity_verlet", "adams_bashforth_mfix", "event_rk4"]:
        pts = [r for r in study if r["integrator"] == integ]
        err = [float(r["max_relative_error"]) for r in pts]
        a1.loglog(err, [float(r["wall_seconds_median"]) for r in pts], "o-", ms=3, label=integ)
        orders[integ] = float(pts[0]["observed_order"])
        a2.loglog([float(r["fraction_of_collision_time"]) for r in pts],
                  [float(r["rms_relative_error"]) for r in pts], "o-", ms=3,
                  label=f"{integ} (order {orders[integ]:.2f})")
    a1.set_xlabel("max relative apex error vs the exact solution")
    a1.set_ylabel("wall time of the run (s, median)")
    a1.set_title("work-precision, DEM02 k_n = 5e5, e_n = 0.9")
    a2.set_xlabel("dt / t_c")
    a2.set_ylabel("rms relative apex error")
    a2.set_title("error against step, observed orders fitted below dt = t_c/50")
    for a in (a1, a2):
        a.grid(True, which="both", alpha=0.3)
        a.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, "dem02_work_precision.png"), dpi=100)

    worst_default = max(abs(float(r["error_vs_exact_pct"])) for pts in default.values() for r in pts)
    peaks = {k: max(abs(float(r["diff_hs_sim_pct"])) for (kk, e), pts in default.items()
                    if kk == k and e < 1 for r in pts) for k in KN}
    bench_json = os.path.join(OUT, "dem02_bench.json")
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "bench", "dem02.py"), "--json", bench_json]
                   + ([] if shutil.which("lmp") else ["--no-lammps"]), check=True,
                   stdout=subprocess.DEVNULL, cwd=ROOT)
    bench = json.load(open(bench_json))
    summary_csv = os.path.join(OUT, "suite", "summary.csv")
    os.makedirs(os.path.dirname(summary_csv), exist_ok=True)
    run(["verify", "--all", "-q", "--jobs", "2", "--csv", summary_csv])
    suite = rows(summary_csv)
    write_report(worst_default, worst_mfix, peaks, orders, study, bench, suite)
    print("make_report.py: doc/verification-report.md and doc/images/dem02_*.png written")


def cost_section(bench):
    point = bench["point"]
    steps = "\n".join(f"| {name} | {sec * 1e9:.1f} |" for name, sec in bench["step_seconds"].items())
    commands = "\n".join(f"| `{name.split(' (')[0]}` ({name.split(' (', 1)[1]} | {sec:.2f} |"
                          for name, sec in bench["command_seconds"].items())
    text = f"""## Cost per step, and the same point in LAMMPS

Printed by `tools/bench/dem02.py` in the run that wrote this page, every timed process pinned
to the faster core of a short probe. The machine is shared: its speed changes by up to 2x over
minutes (doc/performance.md), so compare figures within this run rather than across runs.

| DEM02, release to the 10th apex (`bench/bench_step.cpp`) | ns/step |
|---|---|
{steps}

| whole command | wall time (s) |
|---|---|
{commands}

"""
    if point.get("lammps_seconds_per_step") is None:
        return text + "LAMMPS was not installed when this page was generated (`tools/install-deps.sh --bench`).\n"
    ratio = point["lammps_seconds_per_step"] / point["vdem_seconds_per_step"]
    target = ("; the project's target of 50 times is met" if ratio >= 50 else
              "; the project's target is 50 times, not reached here")
    rows = "\n".join(
        f"| {a['bounce']} | {a['exact_m']:.10f} | {100 * (a['vdem_m'] - a['exact_m']) / a['exact_m']:+.6f} | "
        f"{100 * (a['lammps_m'] - a['exact_m']) / a['exact_m']:+.6f} | {abs(a['vdem_m'] - a['lammps_m']):.2g} |"
        for a in point["apexes"])
    worst = point["worst_error_percent"]
    return text + f"""The point k_n = 5e5 N/m, e_n = 0.9 (`data/scenes/dem02.yaml`), velocity Verlet at
dt = {point['dt']:.6g} s (t_c/{1 / point['fraction_of_collision_time']:.0f}), {point['steps']} steps, run by vdem and by LAMMPS
(`bench/dem02/in.dem02.lmp`: the same box of six granular walls, `hooke` with `damping velocity`
and the same eta_n, `fix nve/sphere`, no pair style since one particle has no pairs), each
timed by its own loop timer without output:

| code | ns/step |
|---|---|
| vdem (`vdem bench`) | {point['vdem_seconds_per_step'] * 1e9:.1f} |
| LAMMPS (`Loop time`) | {point['lammps_seconds_per_step'] * 1e9:.1f} |

LAMMPS takes {ratio:.0f} times longer per step{target}.

| bounce | exact apex (m) | vdem error (%) | LAMMPS error (%) | vdem - LAMMPS (m) |
|---|---|---|---|---|
{rows}

Both codes' error at this step is {worst['vdem']:.3g} % at worst, and their apexes agree to
{worst['difference_m']:.2g} m: the same scheme (forces from the half-step velocity) on the same
model gives the same trajectory to round-off, so this table checks vdem's velocity Verlet and
LAMMPS' against each other, and both against the exact solution.
"""


def suite_section(suite):
    """Every case variant's verdict and its worst check, from `vdem verify --all`'s summary."""
    lines = ["## Every case", "",
             "Each registered case, variant by variant, from `vdem verify --all` (the same points "
             "`ctest -L verification` runs one by one): its points, the check that came closest "
             "to its limit (measured value, limit, and the fraction of the limit used), and the "
             "verdict. Each case's README says what it checks and where its tolerances come from.",
             "", "| case | variant | points passed | worst check (where) | measured | limit | "
             "fraction of limit | verdict |", "|---|---|---|---|---|---|---|---|"]
    for r in suite:
        where = r["worst_where"] or "sweep"
        lines.append(f"| {r['case']} | {r['variant']} | {r['points_passed']}/{r['points']} | "
                     f"{r['worst_check']} ({where}) | {float(r['worst_measured']):.3g} | "
                     f"{r['worst_relation']} {float(r['worst_limit']):.3g} | "
                     f"{float(r['worst_fraction_of_limit']):.3f} | {r['verdict']} |")
    cases = len({r["case"] for r in suite})
    passed = sum(r["verdict"] == "PASS" for r in suite)
    lines += ["", f"{passed} of {len(suite)} case variants of {cases} cases pass.", "", ""]
    return "\n".join(lines)


def write_report(worst_default, worst_mfix, peaks, orders, study, bench, suite):
    vv = [r for r in study if r["integrator"] == "velocity_verlet"]
    ev = [r for r in study if r["integrator"] == "event_rk4"]
    vv_fine = min(vv, key=lambda r: float(r["fraction_of_collision_time"]))
    vv_wall = float(vv_fine["wall_seconds_median"])
    ev_near = min(ev, key=lambda r: abs(math.log(float(r["wall_seconds_median"]) / vv_wall)))
    vv_ratio = float(vv_fine["max_relative_error"]) / float(ev_near["max_relative_error"])
    def cheapest(level):  # per integrator, the least wall time of a run at or below `level`
        best = {}
        for r in study:
            if float(r["max_relative_error"]) <= level:
                w = float(r["wall_seconds_median"])
                best[r["integrator"]] = min(best.get(r["integrator"], math.inf), w)
        return best

    finest = min(float(r["fraction_of_collision_time"]) for r in study)

    def reaching(level):
        best = cheapest(level)
        if not best:
            return f"no run reaches {100 * level:g} %"
        return (f"the cheapest run reaching {100 * level:g} % took "
                + ", ".join(f"{k} {v * 1e3:.2f} ms" for k, v in sorted(best.items()))
                + ("" if len(best) == 4 else
                   f" (no run of the others does, down to dt = t_c/{1 / finest:.0f})"))
    text = f"""# Verification report

Generated by `tools/report/make_report.py` from fresh runs of `vdem verify --all`,
`vdem verify DEM02` (both variants), `vdem study DEM02` and `tools/bench/dem02.py`; rerun it to
regenerate this page and its figures. Numbers below are from the run that wrote it.

""" + suite_section(suite) + f"""# DEM02, the bouncing particle, in detail

## The seed's figures, from our runs

![apex heights](images/dem02_apex.png)

![difference from the hard-sphere formula](images/dem02_difference.png)

With velocity Verlet at dt = t_c/2000 every apex of the 18 points is within
{worst_default:.3f} % of the exact soft-contact solution (the case's bound: 0.1 %). What remains
between the symbols and the hard-sphere lines is the soft model itself, not the integrator:
the exact soft model's curves (lines in the second figure) lie on our symbols. The peak
difference falls as k_n grows, as the seed reports: {peaks[5e4]:.2f} % at k_n = 5e4,
{peaks[5e5]:.2f} % at 5e5, {peaks[5e6]:.2f} % at 5e6 (the manual: about 8.1-8.5, 2.1-3.2 and
0.7-1.1 %, which include MFIX's resting heights after the particle stops).

## MFIX's way, beside MFIX's table

![MFIX's way](images/dem02_mfix.png)

Run as MFIX's test deck runs it (Adams-Bashforth, dt = particle-particle TCOLL/50, apex at every
sign change of v_z, g = 9.80665, 10 s), vdem reproduces MFIX's published heights
(data/mfix-reference/POST_HEIGHT.dat) to within {worst_mfix:.2g} %, the rounding of the table's
8 printed decimals, at all 18 points and every listed apex: the same model, scheme and step give
the same numbers.

## Speed against error

![work-precision](images/dem02_work_precision.png)

Observed orders (asserted by the `DEM02.order.*` tests):
{", ".join(f"{k} {v:.2f}" for k, v in orders.items())}. Every classic scheme is first order
across a contact, because the dashpot force switches on with a jump that none of them locates
inside its step (doc/physics.md section 3; Tuley et al. 2010 report the same). `event_rk4` locates each contact's start and end
inside the step (bisection on the substep, to 1e-13 of the step), integrates the frozen,
smooth contact with RK4 and free flight exactly, and keeps fourth order until round-off.
At equal wall time its error is {vv_ratio:.3g} times smaller than velocity Verlet's (the finest
velocity Verlet run, {vv_wall * 1e3:.1f} ms, against the event_rk4 run of nearest wall time).
It costs about four force evaluations a step and some 45 RK4 substeps per contact event, so
per step it is the dearest. Per accuracy: {reaching(1e-3)}; {reaching(1e-5)}.

""" + cost_section(bench)
    open(os.path.join(ROOT, "doc", "verification-report.md"), "w").write(text)


if __name__ == "__main__":
    sys.exit(main())
