#!/usr/bin/env python3
"""Regenerates doc/verification-report.md and its figures from fresh runs, in one command:

    cmake --build --preset default && /usr/bin/python3 tools/report/make_report.py

Runs `vdem verify --all` (every case, variant and point: the tables of the first section, and
each case variant's CSV beside them in out/report/suite/, which the sections after it draw),
`vdem study` of DEM02, DEM04 and DEM05 (and event_rk4 at DEM04's and DEM05's study points, which
those studies leave out), then draws with matplotlib (Agg): DEM02's seed figures, MFIX's way
beside MFIX's table and its work-precision diagram; DEM04's slip time and rolling speed against
mu beside the closed form and MFIX's table; DEM05's rebound angle and spin beside rigid-body
theory, MFIX's table and Kharaz et al.; THORNTON's sweep and its loop at 5 degrees
(tools/plots/thornton_loop.py); CHUNG_OOI_4 ... 8 in normalised variables; ROLLING's rates; the
friction studies' error against step. Then runs tools/bench/dem02.py (with LAMMPS when `lmp` is
installed: tools/install-deps.sh --bench) for the cost per step, the sweep's wall time and the
same point run in LAMMPS. `--reuse-runs` rewrites the page and figures from the files of the
last run in out/report/ without running anything (for editing the text). What it reads from the CSV files is in report_data.py beside it
(tested by tests/report/test_report_data.py on tests/data/report/).
"""
import json
import math
import os
import shutil
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import report_data as rd  # noqa: E402

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
VDEM = os.path.join(ROOT, "build", "apps", "vdem")
OUT = os.path.join(ROOT, "out", "report")
SUITE = os.path.join(OUT, "suite")
STUDY = os.path.join(OUT, "study")
IMG = os.path.join(ROOT, "doc", "images")
KN = [5e4, 5e5, 5e6]
INTEGRATORS = ["symplectic_euler", "velocity_verlet", "adams_bashforth_mfix", "event_rk4"]


def run(args, check=True, timeout=None):
    return subprocess.run([VDEM] + args, check=check, stdout=subprocess.DEVNULL,
                          stderr=subprocess.PIPE, text=True, cwd=ROOT, timeout=timeout)


# event_rk4's runs at the friction studies' points, each at most this long (s), then killed:
# at DEM05's sliding-throughout point (Hertz-Mindlin, 50 degrees) its first run, at t_c/50, did
# not finish in 150 s, and `vdem run` of that impact alone did not finish within 10 minutes, nor
# stop on SIGTERM (which vdem handles between steps): a step that never ends.
EVENT_RK4_TIMEOUT = 300


def suite_csv(case, variant="default"):
    return os.path.join(SUITE, f"{case}-{variant}.csv")


def by_point(data):
    from collections import defaultdict
    out = defaultdict(list)
    for r in data:
        out[(float(r["k_n"]), float(r["e_n"]))].append(r)
    return out


def save(fig, name):
    fig.tight_layout()
    fig.savefig(os.path.join(IMG, name), dpi=100)
    plt.close(fig)


def dem02_figures():
    default = by_point(rd.rows(suite_csv("DEM02")))
    mfix = by_point(rd.rows(suite_csv("DEM02", "mfix")))
    study, orders = rd.study(os.path.join(STUDY, "DEM02.csv"))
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
    save(fig, "dem02_apex.png")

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
    save(fig, "dem02_difference.png")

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
    save(fig, "dem02_mfix.png")

    # Work-precision and error against step.
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(12, 4.5))
    for integ in INTEGRATORS:
        pts = study[integ]
        err = [r["max_relative_error"] for r in pts]
        a1.loglog(err, [r["wall_seconds_median"] for r in pts], "o-", ms=3, label=integ)
        a2.loglog([r["fraction_of_collision_time"] for r in pts],
                  [r["rms_relative_error"] for r in pts], "o-", ms=3,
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
    save(fig, "dem02_work_precision.png")

    worst_default = max(abs(float(r["error_vs_exact_pct"])) for pts in default.values() for r in pts)
    peaks = {k: max(abs(float(r["diff_hs_sim_pct"])) for (kk, e), pts in default.items()
                    if kk == k and e < 1 for r in pts) for k in KN}
    all_runs = [dict(r, integrator=i) for i, rs in study.items() for r in rs]
    return dem02_text(worst_default, worst_mfix, peaks, orders, all_runs)


def dem02_text(worst_default, worst_mfix, peaks, orders, study):
    vv = [r for r in study if r["integrator"] == "velocity_verlet"]
    ev = [r for r in study if r["integrator"] == "event_rk4"]
    vv_fine = min(vv, key=lambda r: r["fraction_of_collision_time"])
    vv_wall = vv_fine["wall_seconds_median"]
    ev_near = min(ev, key=lambda r: abs(math.log(r["wall_seconds_median"] / vv_wall)))
    vv_ratio = vv_fine["max_relative_error"] / ev_near["max_relative_error"]

    def cheapest(level):  # per integrator, the least wall time of a run at or below `level`
        best = {}
        for r in study:
            if r["max_relative_error"] <= level:
                best[r["integrator"]] = min(best.get(r["integrator"], math.inf), r["wall_seconds_median"])
        return best

    finest = min(r["fraction_of_collision_time"] for r in study)

    def reaching(level):
        best = cheapest(level)
        if not best:
            return f"no run reaches {100 * level:g} %"
        return (f"the cheapest run reaching {100 * level:g} % took "
                + ", ".join(f"{k} {v * 1e3:.2f} ms" for k, v in sorted(best.items()))
                + ("" if len(best) == 4 else
                   f" (no run of the others does, down to dt = t_c/{1 / finest:.0f})"))
    return f"""# DEM02, the bouncing particle, in detail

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

Observed orders (`vdem study DEM02`, asserted by the `DEM02.order.*` tests):
{", ".join(f"{k} {v:.2f}" for k, v in orders.items())}. Every classic scheme is first order
across a contact, because the dashpot force switches on with a jump that none of them locates
inside its step (doc/physics.md section 3; Tuley et al. 2010 report the same). `event_rk4` locates each contact's start and end
inside the step (bisection on the substep, to 1e-13 of the step), integrates the frozen,
smooth contact with RK4 and free flight exactly, and keeps fourth order until round-off.
At equal wall time its error is {vv_ratio:.3g} times smaller than velocity Verlet's (the finest
velocity Verlet run, {vv_wall * 1e3:.1f} ms, against the event_rk4 run of nearest wall time).
It costs about four force evaluations a step and some 45 RK4 substeps per contact event, so
per step it is the dearest. Per accuracy: {reaching(1e-3)}; {reaching(1e-5)}.

"""
def case_yaml(folder):
    import yaml
    return yaml.safe_load(open(os.path.join(ROOT, "verification", "cases", folder, "case.yaml")))


def dem04_section():
    d = rd.dem04_points(suite_csv("DEM04"))
    m = rd.dem04_points(suite_csv("DEM04", "mfix_adams_bashforth"))
    mus = [p["mu"] for p in d]
    two7, five7 = 2.0 / 7.0, 5.0 / 7.0
    dev_t = [100 * (p["nd_time"] / two7 - 1) for p in d]
    dev_u = [100 * (p["nd_velocity"] / five7 - 1) for p in d]
    as_mfix_t = [100 * (p["vdem_ND_time_first_step"] / two7 - 1) for p in m]
    mfix_t = [100 * (p["mfix_ND_time"] / two7 - 1) for p in m]
    as_mfix_u = [100 * (p["vdem_ND_velocity_first_step"] / five7 - 1) for p in m]
    mfix_u = [100 * (p["mfix_ND_velocity"] / five7 - 1) for p in m]

    fig, (a0, a1, a2) = plt.subplots(1, 3, figsize=(15, 4.3))
    fine = [0.2 + 0.01 * i for i in range(81)]
    u0, g = d[0]["u0"], d[0]["mu_g"] / d[0]["mu"]
    a0.plot(fine, [1e3 * 2 * u0 / (7 * mu * g) for mu in fine], "k-", lw=1,
            label="2 u0 / (7 mu g)")
    a0.plot(mus, [1e3 * p["t_s"] for p in d], "o", ms=5, mfc="none", label="vdem (default)")
    a0.plot(mus, [1e3 * p["mfix_ND_time"] * p["u0"] / p["mu_g"] for p in m], "+", ms=8,
            c="tab:red", label="MFIX's table")
    a0.set_ylabel("slip time t_s (ms)")
    a0.set_title("slip time")
    for ax, vd, am, mf, what in ((a1, dev_t, as_mfix_t, mfix_t, "t_s mu g / u0 against 2/7"),
                                 (a2, dev_u, as_mfix_u, mfix_u, "u(t_s) / u0 against 5/7")):
        ax.axhline(0.0, c="k", lw=1, label="closed form (lever r)")
        ax.plot(mus, vd, "o", ms=5, mfc="none", label="vdem, resting start (default)")
        ax.plot(mus, am, "x", ms=6, c="tab:green", label="vdem run as MFIX runs it")
        ax.plot(mus, mf, "+", ms=9, c="tab:red", label="MFIX's table")
        ax.set_ylabel("difference (%)")
        ax.set_title(what)
    for ax in (a0, a1, a2):
        ax.set_xlabel("friction coefficient mu")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("DEM04: a sphere slipping, then rolling (u0 = 0.1 m/s)")
    save(fig, "dem04_slip_roll.png")

    table = "\n".join(
        f"| {p['mu']:.1f} | {1e3 * p['t_s']:.6f} | {p['nd_time']:.8f} | {p['nd_velocity']:.8f} | "
        f"{q['vdem_ND_time_first_step']:.8f} | {q['mfix_ND_time']:.8f} | "
        f"{q['vdem_ND_velocity_first_step']:.8f} | {q['mfix_ND_velocity']:.8f} |"
        for p, q in zip(d, m))
    worst_vs_mfix_t = max(abs(q["vdem_ND_time_first_step"] - q["mfix_ND_time"]) for q in m)
    worst_vs_mfix_u = max(abs(q["vdem_ND_velocity_first_step"] - q["mfix_ND_velocity"]) for q in m)
    return f"""## DEM04: slip, then roll

![DEM04 slip time and rolling speed](images/dem04_slip_roll.png)

From `vdem verify --all` (`DEM04-default.csv` and `DEM04-mfix_adams_bashforth.csv`,
verification/cases/dem04_slip_roll/README.md): the slip time is the zero of the line through
vdem's sliding samples of the slip u - a w, and u(t_s) vdem's sliding speed on its line at that
time (while it slides the forces are constant and every scheme is exact). From the resting
overlap (velocity Verlet, t_c/100) vdem's t_s lies within {max(abs(x) for x in dev_t):.2g} % of
2 u0 / (7 mu g) and u(t_s) within {max(abs(x) for x in dev_u):.2g} % of 5 u0 / 7 at all nine mu:
what is left is the lever r - delta/2 of vdem's contact point against the closed form's r
(the case's README). MFIX's published slip times differ from 2/7 by up to
{max(abs(x) for x in mfix_t):.2f} % and its speeds from 5/7 by up to {max(abs(x) for x in mfix_u):.3f} %;
run as MFIX runs it (Adams-Bashforth at TCOLL/50, starting at zero overlap, the first step past
zero slip) vdem gives MFIX's numbers to {worst_vs_mfix_t:.2g} (t_s mu g / u0) and
{worst_vs_mfix_u:.2g} (u / u0), against 8 printed decimals: MFIX's error is its start and its
detection at a whole step, not its friction.

| mu | vdem t_s (ms) | vdem t_s mu g / u0 | vdem u(t_s) / u0 | as MFIX: t_s mu g / u0 | MFIX | as MFIX: u / u0 | MFIX |
|---|---|---|---|---|---|---|---|
{table}

"""


def dem05_section():
    pts = rd.comparison(suite_csv("DEM05"))
    mu = float(case_yaml("dem05_oblique_impact")["settings"]["friction"])
    exp = rd.mfix_experiment(os.path.join(ROOT, "data", "mfix-reference", "DEM05_AUTOTEST_POST_ALPHA.dat"))
    laws = {}
    for label, p in pts.items():
        law, theta = label.split(".")[0], float(label.split("_")[-1])
        laws.setdefault(law, []).append((theta, p["q"]))
    for law in laws:
        laws[law].sort(key=lambda x: x[0])
    fig, (a0, a1, a2) = plt.subplots(1, 3, figsize=(16, 4.6))
    styles = {"lsd": ("o", "tab:blue", "linear spring (LSD)"), "hertz": ("^", "tab:orange", "Hertz-Mindlin")}
    stats = {}
    for law, rows_ in laws.items():
        mark, col, name = styles[law]
        th = [t for t, _ in rows_]
        e = [q[5][0] for _, q in rows_]
        rigid = [rd.rigid_oblique(t, mu, ee) for t, ee in zip(th, e)]
        a0.plot(th, [q[1][0] for _, q in rows_], mark, ms=4, mfc="none", c=col, label=f"vdem, {name}")
        a0.plot(th, [q[1][1] for _, q in rows_], "-", lw=0.8, c=col, label=f"fine integration, {name}")
        mf = [(t, q[6][1]) for t, q in rows_ if 6 in q]
        a0.plot([x for x, _ in mf], [y for _, y in mf], "+", ms=7, c=col, label=f"MFIX's table, {name}")
        a1.plot(th, [q[1][0] - r[0] for (_, q), r in zip(rows_, rigid)], mark, ms=4, mfc="none", c=col,
                label=f"vdem, {name}")
        a1.plot([t for t, q in rows_ if 6 in q], [q[6][1] - r[0] for (t, q), r in zip(rows_, rigid) if 6 in q],
                "+", ms=7, c=col, label=f"MFIX, {name}")
        a2.plot(th, [q[3][0] for _, q in rows_], mark, ms=4, mfc="none", c=col, label=f"vdem, {name}")
        a2.plot(th, [q[3][1] for _, q in rows_], "-", lw=0.8, c=col, label=f"fine integration, {name}")
        slide = math.degrees(math.atan(3.5 * mu * (1 + min(e))))
        kh = [q[1][0] - q[7][1] for _, q in rows_ if 7 in q]
        stats[law] = {
            "fine": max(abs(q[1][0] - q[1][1]) for _, q in rows_),
            "spin_fine": max(abs(q[3][0] - q[3][1]) for _, q in rows_),
            "rigid_slide": max(abs(q[1][0] - r[0]) for (t, q), r in zip(rows_, rigid) if t > slide),
            "mfix_stick": max(abs(q[1][0] - q[6][1]) for t, q in rows_ if 6 in q and t <= slide),
            "mfix_slide": max(abs(q[1][0] - q[6][1]) for t, q in rows_ if 6 in q and t > slide),
            "kharaz": (min(kh), max(kh)), "slide": slide}
    fine = [0.5 * i for i in range(131)]
    a0.plot(fine, [rd.rigid_oblique(t, mu, 1.0)[0] for t in fine], "k--", lw=1, label="rigid-body theory")
    a0.plot([x for x, _ in exp], [y for _, y in exp], "ks", ms=5, label="Kharaz et al. 2001")
    a1.axhline(0.0, c="k", ls="--", lw=1, label="rigid-body theory")
    a1.plot([x for x, _ in exp], [y - rd.rigid_oblique(x, mu, 1.0)[0] for x, y in exp], "ks", ms=5,
            label="Kharaz et al. 2001")
    a2.plot(fine, [rd.rigid_oblique(t, mu, 1.0)[1] for t in fine], "k--", lw=1, label="rigid-body theory")
    a0.set_ylabel("rebound angle of the centre (deg)")
    a1.set_ylabel("rebound angle - rigid-body theory (deg)")
    a2.set_ylabel("spin r w' / v")
    for ax in (a0, a1, a2):
        ax.set_xlabel("incident angle from the normal (deg)")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    fig.suptitle(f"DEM05: alumina sphere on a wall at 3.9 m/s, mu = {mu:g} (velocity Verlet, t_c/1000)")
    save(fig, "dem05_oblique.png")
    s_l, s_h = stats["lsd"], stats["hertz"]
    return f"""## DEM05: oblique impact on a wall

![DEM05 rebound angle and spin](images/dem05_oblique.png)

From `DEM05-default.csv` (quantities 1, 3, 5, 6 and 7 of verification/cases/dem05_oblique_impact/README.md),
rigid-body theory computed here with each point's v_n'/v_n (doc/physics.md section 10), Kharaz,
Gorham and Salman's nine measured angles read from MFIX's file
(data/mfix-reference/DEM05_AUTOTEST_POST_ALPHA.dat). vdem's rebound angle of the centre is within
{s_l['fine']:.2g} deg (LSD) and {s_h['fine']:.2g} deg (Hertz) of the fine integration of the same
contact at every angle, its spin r w'/v within {max(s_l['spin_fine'], s_h['spin_fine']):.2g}.
Above {s_l['slide']:.2f} deg the contact slides throughout, and vdem's angle is rigid-body
theory's to {max(s_l['rigid_slide'], s_h['rigid_slide']):.2g} deg; so is MFIX's (vdem - MFIX at most
{s_l['mfix_slide']:.2g} deg LSD, {s_h['mfix_slide']:.2g} deg Hertz there). Below it, where the contact
sticks and micro-slips, vdem and MFIX differ by up to {s_l['mfix_stick']:.3f} deg (LSD) and
{s_h['mfix_stick']:.3f} deg (Hertz): MFIX's step and its model conventions (the case's README). Against
Kharaz et al., interpolated to each angle, vdem is within {s_l['kharaz'][0]:+.2f} to
{s_l['kharaz'][1]:+.2f} deg (LSD) and {s_h['kharaz'][0]:+.2f} to {s_h['kharaz'][1]:+.2f} deg (Hertz), a
validation without a verdict.

"""


def psi_panel(ax_psi, ax_om, pts, title, rigid_omega):
    groups = {}
    for label, p in pts.items():
        groups.setdefault(label.split(".")[0], []).append(p["q"])
    worst = [0.0, 0.0]
    for i, (name, qs) in enumerate(sorted(groups.items())):
        qs.sort(key=lambda q: q[1][0])
        worst[0] = max([worst[0]] + [abs(q[2][0] - q[2][1]) for q in qs])
        worst[1] = max([worst[1]] + [abs(q[3][0] - q[3][1]) for q in qs])
        qs = [q for q in qs if abs(q[1][0]) <= 20.0]  # the axis is cut at |psi1| = 20
        psi1 = [q[1][0] for q in qs]
        col = f"C{i}"
        ax_psi.plot(psi1, [q[2][0] for q in qs], "o", ms=4, mfc="none", c=col, label=f"vdem, {name}")
        ax_psi.plot(psi1, [q[2][1] for q in qs], "-", lw=0.8, c=col, label=f"fine integration, {name}")
        ax_om.plot(psi1, [q[3][0] for q in qs], "o", ms=4, mfc="none", c=col, label=f"vdem, {name}")
        ax_om.plot(psi1, [q[3][1] for q in qs], "-", lw=0.8, c=col, label=f"fine integration, {name}")
    lo = min(p["q"][1][0] for p in pts.values())
    hi = max(p["q"][1][0] for p in pts.values())
    lo, hi = max(lo, -20.0), min(hi, 20.0)
    xs = [lo + (hi - lo) * i / 400 for i in range(401)]
    ax_psi.plot(xs, [rd.rigid_psi2(x) for x in xs], "k--", lw=1, label="rigid-body theory")
    if rigid_omega:
        ax_om.plot(xs, [rd.rigid_omega(x) for x in xs], "k--", lw=1, label="rigid-body theory")
    for ax, what in ((ax_psi, "psi2"), (ax_om, "Omega")):
        ax.set_xlim(lo - 0.5, hi + 0.5)
        ax.set_title(f"{title}: {what}")
        ax.set_xlabel("psi1")
        ax.set_ylabel(what)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7)
    return worst


def thornton_section():
    csv_path = suite_csv("THORNTON")
    pts = rd.comparison(csv_path)
    fig, (a0, a1) = plt.subplots(1, 2, figsize=(12, 4.5))
    worst = psi_panel(a0, a1, pts, "THORNTON, default variant", True)
    save(fig, "thornton_sweep.png")
    subprocess.run([sys.executable, os.path.join(ROOT, "tools", "plots", "thornton_loop.py"), csv_path,
                    os.path.join(IMG, "thornton_loop.png")], check=True, stdout=subprocess.DEVNULL, cwd=ROOT)
    loops = {label: p["q"] for label, p in pts.items() if 11 in p["q"]}
    loop_text = "; ".join(
        f"{label}: F_t {q[11][0]:.3g} N of {q[11][1]:.3g} N allowed, D {q[12][0]:.3g} m of {q[12][1]:.3g} m"
        for label, q in sorted(loops.items()))
    by_law = {}
    for label, p in pts.items():
        if 13 in p["q"]:
            by_law.setdefault(label.split(".")[0], []).append((float(label.split("_")[-1]), int(p["q"][13][0])))
    switches = "; ".join(f"{law}: " + ", ".join(f"{t:g} deg {n}" for t, n in sorted(v))
                         for law, v in sorted(by_law.items()))
    return f"""## THORNTON: Thornton, Cummins and Cleary's oblique impact

![THORNTON's sweep in normalised variables](images/thornton_sweep.png)

![F_t against D at 5 degrees](images/thornton_loop.png)

From `THORNTON-default.csv` (verification/cases/thornton_oblique_impact/README.md; the loop drawn
by tools/plots/thornton_loop.py from the same file). Over the sweep vdem's psi2 is within
{worst[0]:.2g} and its Omega within {worst[1]:.2g} of the fine integration of the same contact;
rigid-body theory (dashed) is psi2 = psi1 - 7, Omega = 5 where the contact slides throughout and
psi2 = 0, Omega = 5/7 psi1 where a rigid sphere leaves rolling, which a compliant contact does
not (doc/physics.md section 10). The fine integration's stick/slip switches per point:
{switches}. The loop at the loop angle, worst error against its allowance of one step's change
(quantities 11 and 12): {loop_text}.

"""


def chung_ooi_section():
    fig, axes = plt.subplots(2, 4, figsize=(20, 8.5))
    lines = []
    for col, (n, title, no_spin) in enumerate(((4, "CHUNG_OOI_4 (angle)", True), (5, "CHUNG_OOI_5 (v_t)", True),
                                               (6, "CHUNG_OOI_6 (spin, plane)", False),
                                               (8, "CHUNG_OOI_8 (spin, large sphere)", False))):
        pts = rd.comparison(suite_csv(f"CHUNG_OOI_{n}"))
        w = psi_panel(axes[0][col], axes[1][col], pts, title, no_spin)
        lines.append(f"| CHUNG_OOI_{n} | {len(pts)} | {w[0]:.2g} | {w[1]:.2g} |")
    save(fig, "chung_ooi.png")
    seven = rd.comparison(suite_csv("CHUNG_OOI_7"))
    ft = max(p["q"][11][0] for p in seven.values())
    dw = max(p["q"][12][0] for p in seven.values())
    table = "\n".join(lines)
    return f"""## CHUNG_OOI_4 ... 8: Chung and Ooi's oblique tests in normalised variables

![Chung and Ooi's tests 4, 5, 6 and 8](images/chung_ooi.png)

From `CHUNG_OOI_N-default.csv` (quantities 1-3 and 8, verification/cases/chung_ooi_4/README.md):
Maw, Barber and Fawcett's psi2 (rebound slip) and Omega (rebound spin) against psi1, vdem beside
the fine integration of the same contact, rigid-body theory dashed (psi2 for any spin; Omega
only without an initial spin, tests 4 and 5). The x axis is cut at |psi1| = 20 (test 4 reaches
{max(p["q"][1][0] for p in rd.comparison(suite_csv("CHUNG_OOI_4")).values()):.0f} at 85 degrees).
Largest differences from the fine integration:

| case | points | max \\|psi2 - ref\\| | max \\|Omega - ref\\| |
|---|---|---|---|
{table}

CHUNG_OOI_7 (two counter-rotating spheres, whose contact point does not slip) has no psi to
draw: over its points max |F_t| / max |F_n| is {ft:.2g} and the spins change by at most
{dw:.2g} of w0 (quantities 11 and 12).

"""


def rolling_section():
    variants = ["default", "oblique", "gravity_x"]
    data = {v: rd.comparison(suite_csv("ROLLING", v)) for v in variants}
    moving = [label for label, p in data["default"].items() if 2 in p["q"]]
    fig, (a0, a1) = plt.subplots(1, 2, figsize=(13, 4.5))
    marks = dict(zip(variants, ["o", "s", "^"]))
    for v in variants:
        xs = list(range(len(moving)))
        a0.semilogy(xs, [abs(data[v][m]["q"][2][0] / data[v][m]["q"][2][1] - 1) for m in moving], marks[v],
                    mfc="none", label=f"vdem's rate against the closed form, {v}")
        a1.semilogy(xs, [data[v][m]["q"][1][0] for m in moving], marks[v], mfc="none", label=v)
    a0.semilogy(range(len(moving)), [abs(data["default"][m]["q"][3][0] / data["default"][m]["q"][3][1] - 1)
                                     for m in moving], "kx", label="closed form, lever r - delta/2 against r")
    allowed = [(i, data["default"][m]["q"][1][1]) for i, m in enumerate(moving) if data["default"][m]["q"][1][1] > 0]
    a1.plot([i for i, _ in allowed], [a for _, a in allowed], "k_", ms=20, mew=2,
            label="the allowance (default; none: rounding only)")
    for ax in (a0, a1):
        ax.set_xticks(range(len(moving)))
        ax.set_xticklabels(moving, rotation=20, fontsize=8)
        ax.grid(True, alpha=0.3, which="both")
        ax.legend(fontsize=7)
    a0.set_ylabel("relative difference of the rate")
    a0.set_title("decay and incline: least-squares rate of the run")
    a1.set_ylabel("worst |w - w(t)| (rad/s) or |u - u(t)| (m/s)")
    a1.set_title("every step against the closed form")
    fig.suptitle("ROLLING: rolling resistance, models A (constant torque) and C (EPSD)")
    save(fig, "rolling.png")
    rows_ = "\n".join(
        f"| {m} | {data['default'][m]['q'][2][1]:.10g} | "
        + " | ".join(f"{data[v][m]['q'][2][0]:.10g}" for v in variants)
        + f" | {max(data[v][m]['q'][1][0] for v in variants):.3g} | "
        + (f"{data['default'][m]['q'][1][1]:.3g} |" if data["default"][m]["q"][1][1] > 0 else
           "rounding only (case.yaml) |")
        for m in moving)
    rest = [label for label, p in data["default"].items() if 4 in p["q"]]
    rest_text = "; ".join(
        f"{m}: moved {max(data[v][m]['q'][4][0] for v in variants):.3g} m (bound "
        f"{data['default'][m]['q'][4][1]:.3g} m)" for m in rest)
    return f"""## ROLLING: rolling resistance, spin decay, rolling decay and the incline

![ROLLING's rates and errors](images/rolling.png)

From `ROLLING-VARIANT.csv` (quantities 1-4 of verification/cases/rolling_resistance/README.md),
three orientations of the same planes. The rate is the least-squares slope of w (spin) or u
(roll, incline) over the run; the closed form's takes the lever r - delta/2 (doc/physics.md
section 12), and the black crosses show how far that lever moves it from the l = r form
(5/7 mu_r g and the like). vdem's rates differ from the closed form's by at most
{max(abs(data[v][m]['q'][2][0] / data[v][m]['q'][2][1] - 1) for v in variants for m in moving):.2g}
relative (units: rad/s^2 for spin, m/s^2 for roll and incline).

| point | closed form's rate (lever) | vdem default | oblique | gravity_x | worst error over every step | its allowance |
|---|---|---|---|---|---|---|
{rows_}

At rest on 10 degrees ({rest_text}).

"""
# The friction studies: (case, variant, CSV of the case's study, CSV of event_rk4 at its point,
# case folder, what the point is).
STUDIES = [("DEM04", "default", "DEM04.csv", "DEM04-event_rk4.csv", "dem04_slip_roll",
            "slip then roll"),
           ("DEM05", "default", "DEM05.csv", "DEM05-event_rk4.csv", "dem05_oblique_impact",
            "stick and micro-slip"),
           ("DEM05", "wall_z", "DEM05-wall_z.csv", "DEM05-wall_z-event_rk4.csv",
            "dem05_oblique_impact", "sliding throughout")]


def run_studies():
    """Every study the report draws, and event_rk4 at the friction studies' points (the cases
    leave it out of their studies: `--check-order event_rk4` runs it alone, once per step, and
    exits 1 since no order is expected of it; its CSV is written first). Returns, per study
    whose event_rk4 run did not write a CSV, the last line vdem printed."""
    os.makedirs(STUDY, exist_ok=True)
    run(["study", "DEM02", "--variant", "default", "-q", "--csv", os.path.join(STUDY, "DEM02.csv")])
    run(["study", "DEM04", "-q", "--csv", os.path.join(STUDY, "DEM04.csv")])
    run(["study", "DEM05", "-q", "--csv", os.path.join(STUDY, "DEM05.csv")])  # and DEM05-wall_z.csv
    refused = {}
    for case, variant, _, ev_csv, _, _ in STUDIES:
        path = os.path.join(STUDY, ev_csv)
        if os.path.exists(path):
            os.remove(path)
        try:
            r = run(["study", case, "--variant", variant, "--check-order", "event_rk4", "-q", "--csv", path],
                    check=False, timeout=EVENT_RK4_TIMEOUT)
        except subprocess.TimeoutExpired:
            refused[(case, variant)] = f"the study did not finish within {EVENT_RK4_TIMEOUT} s and was stopped"
            continue
        if r.returncode not in (0, 1) or not os.path.exists(path):
            lines = r.stderr.strip().splitlines()
            refused[(case, variant)] = lines[-1] if lines else f"exit {r.returncode}"
    return refused


def study_spec(folder, variant):
    spec = case_yaml(folder)["study"]
    for s in spec if isinstance(spec, list) else [spec]:
        if s.get("variant", "default") == variant:
            return s
    raise KeyError(f"{folder}: no study of variant {variant}")


def studies_section(refused):
    fig, axes = plt.subplots(2, 3, figsize=(17, 9))
    table, ev = [], {}
    for col, (case, variant, csv_name, ev_csv, folder, what) in enumerate(STUDIES):
        runs, orders = rd.study(os.path.join(STUDY, csv_name))
        ev_path = os.path.join(STUDY, ev_csv)
        if (case, variant) not in refused:
            r_ev, o_ev = rd.study(ev_path)
            runs.update(r_ev)
            orders.update(o_ev)
        spec = study_spec(folder, variant)
        point = next(iter(runs.values()))[0]["point"]
        for integ in INTEGRATORS:
            if integ not in runs:
                continue
            pts = sorted(runs[integ], key=lambda r: r["fraction_of_collision_time"])
            style = "o--" if integ == "event_rk4" else "o-"
            axes[0][col].loglog([r["fraction_of_collision_time"] for r in pts],
                                [r["max_relative_error"] for r in pts], style, ms=3,
                                label=f"{integ} (order {orders[integ]:.2f})")
            axes[1][col].loglog([r["max_relative_error"] for r in pts],
                                [r["wall_seconds_median"] for r in pts], style, ms=3, label=integ)
            expected = spec.get("expected_order", {}).get(integ)
            table.append(f"| {case} [{variant}] | {point} ({what}) | {integ} | {orders[integ]:.2f} | "
                         + (f"{expected:g} +- {spec['order_tolerance']:g}" if expected is not None
                            else "none (not in the case's study)")
                         + f" | {pts[-1]['max_relative_error']:.2g} at t_c x {pts[-1]['fraction_of_collision_time']:.3g}"
                         f" | {pts[0]['max_relative_error']:.2g} at t_c x {pts[0]['fraction_of_collision_time']:.3g} |")
            if integ == "event_rk4":
                ev[(case, variant)] = (orders[integ], pts)
        axes[0][col].axvline(spec["fit_below"], c="grey", lw=0.8, ls=":")
        axes[0][col].set_title(f"{case} [{variant}] {point}: {what}")
        axes[0][col].set_xlabel("dt / t_c")
        axes[0][col].set_ylabel("error (the study's, case README)")
        axes[1][col].set_xlabel("error")
        axes[1][col].set_ylabel("wall time of the run (s)")
        axes[1][col].set_title("work-precision")
        for a in (axes[0][col], axes[1][col]):
            a.grid(True, which="both", alpha=0.3)
            a.legend(fontsize=7)
    save(fig, "friction_work_precision.png")

    _, dem02_orders = rd.study(os.path.join(STUDY, "DEM02.csv"))
    ev02 = dem02_orders.get("event_rk4")

    def verdict(key, name):
        if key in refused:
            return f"{name}: no result ({refused[key]})."
        order, pts = ev[key]
        keeps = "keeps" if order >= 3.5 else "does not keep"
        return (f"{name}: observed order {order:.2f}, so it {keeps} the fourth order it shows on "
                f"DEM02 ({ev02:.2f}); its error runs from {pts[-1]['max_relative_error']:.2g} at "
                f"t_c x {pts[-1]['fraction_of_collision_time']:.3g} to {pts[0]['max_relative_error']:.2g} "
                f"at t_c x {pts[0]['fraction_of_collision_time']:.3g}.")
    rows_ = "\n".join(table)
    return f"""## Friction: error against step

![work-precision of the friction studies](images/friction_work_precision.png)

`vdem study DEM04` and `vdem study DEM05` (both of its studies), each error as the case's README
defines it (DEM04: the worst |u - u_exact(t)| over the run in units of the sticking
oscillation's amplitude; DEM05: the largest of |v_n' - ref|, |v_t' - ref|, r |w' - ref| over v,
the worst of four phases of first touch in the step); the orders are fitted below the dotted
line (`fit_below`) and asserted, for the integrators the case names, by `CASE.order.*`. The
cases leave event_rk4 out of their studies, so it is run here at the same points and steps
(`vdem study CASE --variant V --check-order event_rk4`, one run per step; its wall times are
single runs, the others' medians of three).

| study | point | integrator | observed order | expected (case.yaml) | error, coarsest step | error, finest step |
|---|---|---|---|---|---|---|
{rows_}

Does event_rk4 keep its order at stick-slip?

- {verdict(("DEM05", "default"), "DEM05, LSD at 10 degrees, where the contact sticks at first touch and micro-slips (its stick/slip switches are located events)")}
- {verdict(("DEM05", "wall_z"), "DEM05, Hertz at 50 degrees, sliding throughout")}
- {verdict(("DEM04", "default"), "DEM04 at mu = 0.4, against the closed form (case.yaml's why: event_rk4's continuous law sticks for mu m g / (k_t u0) at first touch, an offset from the closed form)")}

"""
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


def main():
    global plt
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt  # noqa: E402
    os.makedirs(OUT, exist_ok=True)
    os.makedirs(IMG, exist_ok=True)
    summary_csv = os.path.join(SUITE, "summary.csv")
    os.makedirs(SUITE, exist_ok=True)
    # Every case variant's CSV lands beside the summary; a failing case still writes them, and
    # its verdict is what the first section reports.
    # --reuse-runs: rewrite the page and figures from the files of the last run (out/report/),
    # running nothing; for editing the text. A committed page comes from a run without it.
    reuse = "--reuse-runs" in sys.argv[1:]
    refused_json = os.path.join(OUT, "event_rk4_refused.json")
    if reuse:
        refused = {tuple(k.split("/")): v for k, v in json.load(open(refused_json)).items()}
    else:
        suite_run = run(["verify", "--all", "-q", "--jobs", "2", "--csv", summary_csv], check=False)
        if suite_run.returncode not in (0, 1):
            sys.exit(f"make_report.py: vdem verify --all failed: {suite_run.stderr.strip()}")
        refused = run_studies()
        json.dump({"/".join(k): v for k, v in refused.items()}, open(refused_json, "w"))
    sections = [rd.suite_tables(rd.rows(summary_csv), rd.rows(os.path.join(SUITE, "summary-points.csv"))),
                "# Friction and rotation\n\n",
                dem04_section(), dem05_section(), thornton_section(), chung_ooi_section(),
                rolling_section(), studies_section(refused), dem02_figures()]
    bench_json = os.path.join(OUT, "dem02_bench.json")
    if not reuse:
        subprocess.run([sys.executable, os.path.join(ROOT, "tools", "bench", "dem02.py"), "--json", bench_json]
                       + ([] if shutil.which("lmp") else ["--no-lammps"]), check=True,
                       stdout=subprocess.DEVNULL, cwd=ROOT)
    sections.append(cost_section(json.load(open(bench_json))))
    head = """# Verification report

Generated by `tools/report/make_report.py` from fresh runs of `vdem verify --all`,
`vdem study` of DEM02, DEM04 and DEM05 and `tools/bench/dem02.py`; rerun it to regenerate this
page and its figures. Every number and figure below is from the run that wrote it; the per-case
CSV files it read are in out/report/suite/ and out/report/study/.

"""
    open(os.path.join(ROOT, "doc", "verification-report.md"), "w").write(head + "".join(sections))
    print("make_report.py: doc/verification-report.md and its figures in doc/images/ written")


if __name__ == "__main__":
    sys.exit(main())
