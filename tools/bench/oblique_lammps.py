#!/usr/bin/env python3
"""The oblique impact sweep run by vdem and by LAMMPS in one command, side by side.

    /usr/bin/python3 tools/bench/oblique_lammps.py      # table; out/oblique_lammps/*.csv, figure
    /usr/bin/python3 tools/bench/oblique_lammps.py --mu 0.5 --png doc/images/oblique_lammps.png

The scene (MFIX DEM05 and Chung and Ooi's test 4, after Kharaz, Gorham and Salman 2001): a
solid alumina sphere, d = 5 mm, rho = 4000 kg/m^3, hits a flat wall at 3.9 m/s, at angles from
the normal of 5 to 85 degrees, without spin or gravity. Two contact models, each elastic (e = 1)
and damped (e = 0.5, the force allowed to pull, and clamped):
- linear: linear spring-dashpot, k_n = 1.72e7 N/m, Cundall-Strack tangential spring
  k_t = 1.48e7 N/m (DEM05's ratio 1.48/1.72), no tangential dashpot;
- mindlin: damped Hertz (sphere E = 380 GPa, nu = 0.23; wall 70 GPa, 0.25) with Mindlin's
  no-slip stiffness 8 G* sqrt(R delta) on the whole displacement.
Each point runs through `vdem run` (a scene written to a temporary folder; the rebound from the
last frame of its trajectory CSV, which holds the spin of rotating scenes) and through LAMMPS
(bench/oblique/in.oblique.lmp: fix wall/gran granular, fix nve/sphere), both velocity Verlet at
the same step, for the same number of steps. How each of vdem's parameters maps to LAMMPS', and
where the two models differ, is doc/performance.md "Friction"; the script predicts those
differences from an independent integration of the normal contact (below) and prints them beside
the measured ones. Last, each code's time per step on one impact held in contact (a step 1e4
times smaller), both pinned to the same core.
Needs a build (cmake --build --preset default) and Debian's lammps (tools/install-deps.sh
--bench); the figure needs matplotlib (/usr/bin/python3 has it).
"""
import argparse
import csv
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
LAMMPS_INPUT = os.path.join(ROOT, "bench", "oblique", "in.oblique.lmp")

D, RHO, SPEED = 5e-3, 4000.0, 3.9
R = D / 2
MASS = RHO * math.pi / 6 * D**3
INERTIA = 0.4 * MASS * R * R
K_N, K_T = 1.72e7, 1.48e7  # linear law, N/m
E_S, NU_S, E_W, NU_W = 3.8e11, 0.23, 7.0e10, 0.25  # Hertz: sphere, wall
E_STAR = 1 / ((1 - NU_S**2) / E_S + (1 - NU_W**2) / E_W)
G_STAR = 1 / (2 * (2 - NU_S) * (1 + NU_S) / E_S + 2 * (2 - NU_W) * (1 + NU_W) / E_W)
# (label, law, e, end_of_contact): LAMMPS gets limit_damping with clamp.
CONFIGS = [("linear, e = 1", "linear", 1.0, "pull"),
           ("linear, e = 0.5, pull", "linear", 0.5, "pull"),
           ("linear, e = 0.5, clamp", "linear", 0.5, "clamp"),
           ("mindlin, e = 1", "mindlin", 1.0, "pull"),
           ("mindlin, e = 0.5, pull", "mindlin", 0.5, "pull"),
           ("mindlin, e = 0.5, clamp", "mindlin", 0.5, "clamp")]


def fail(msg):
    sys.exit(f"oblique_lammps.py: {msg}")


def beta(e):
    """|ln e| / sqrt(pi^2 + ln^2 e): the damping ratio of the linear law with restitution e."""
    return 0.0 if e >= 1.0 else -math.log(e) / math.sqrt(math.pi**2 + math.log(e) ** 2)


def tsuji_alpha(e):
    """LAMMPS' `damping tsuji` turns its restitution argument into this factor of
    sqrt(m* k_n(delta)) (its fit to Tsuji, Tanaka and Ishida 1992)."""
    c = [1.2728, -4.2783, 11.087, -22.348, 27.467, -18.022, 4.8218]
    return sum(ci * e**i for i, ci in enumerate(c))


def tsuji_argument_for(alpha):
    """The argument of `damping tsuji` whose factor is alpha (bisection; the fit decreases
    monotonically from 1.27 at 0 to 0 at 1)."""
    lo, hi = 0.0, 1.0
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        if tsuji_alpha(mid) > alpha:
            lo = mid
        else:
            hi = mid
    return 0.5 * (lo + hi)


def hertz_stiffness(delta):
    """k_n(delta) = 4/3 E* sqrt(R delta): F = k_n delta (wall: R* = R)."""
    return 4.0 / 3.0 * E_STAR * math.sqrt(R * max(delta, 0.0))


def normal_force(law, e, delta, rate):
    """Spring and dashpot parts of the normal force (rate = d(delta)/dt), vdem's laws."""
    if law == "linear":
        return K_N * delta, 2 * beta(e) * math.sqrt(MASS * K_N) * rate
    k = hertz_stiffness(delta)
    # 2 sqrt(5/6) |beta| sqrt(S_n m*) with S_n = 2 E* sqrt(R delta) = 3/2 k_n
    return k * delta, math.sqrt(5.0) * beta(e) * math.sqrt(MASS * k) * rate


def contact_time(law, vn):
    if law == "linear":
        return math.pi / math.sqrt(K_N / MASS)
    return 2.868 * (MASS**2 / (R * E_STAR**2 * vn)) ** 0.2


def predicted_ratios(law, e, end, vn):
    """LAMMPS / vdem of the change of v_t and of the spin for an impact that slides throughout,
    from a fine RK4 of the normal contact alone (on a wall it does not feel the tangential
    force). Sliding, F_t = mu F_b at every instant, so dv_t = mu int(F_b)/m and
    dw = mu int(l F_b)/I. vdem: F_b = the spring part with pull, max(F_n, 0) with clamp, lever
    l = R - delta/2. LAMMPS 2022: F_b = |F_n| (with limit_damping F_n is clamped first, so
    max(F_n, 0)), lever R."""
    n = 20000
    h = 2.5 * contact_time(law, vn) / n

    def acc(delta, rate):
        s, d = normal_force(law, e, delta, rate)
        f = s + d
        if end == "clamp":
            f = max(f, 0.0)
        return -f / MASS

    delta, rate = 0.0, vn
    i_v = i_l = i_lmp = 0.0
    for _ in range(n):
        def integrands(dl, rt):
            s, d = normal_force(law, e, dl, rt)
            f = s + d
            if end == "clamp":
                fb_v = fb_l = max(f, 0.0)
            else:
                fb_v, fb_l = s, abs(f)
            return fb_v, (R - dl / 2) * fb_v, R * fb_l

        # RK4 on (delta, rate, the three integrals)
        def deriv(dl, rt):
            return (rt, acc(dl, rt)) + integrands(dl, rt)

        k1 = deriv(delta, rate)
        k2 = deriv(delta + h / 2 * k1[0], rate + h / 2 * k1[1])
        k3 = deriv(delta + h / 2 * k2[0], rate + h / 2 * k2[1])
        k4 = deriv(delta + h * k3[0], rate + h * k3[1])
        step = [h / 6 * (a + 2 * b + 2 * c + d) for a, b, c, d in zip(k1, k2, k3, k4)]
        delta, rate = delta + step[0], rate + step[1]
        i_v += step[2]
        i_l += step[3]
        i_lmp += step[4]
        if delta < 0.0:
            break
    return {"dvt": (i_lmp / R) / i_v, "spin": i_lmp / i_l}


# The sphere starts GAP_STEPS steps of flight above the wall, so that both codes first see the
# contact at an overlap of half a step's travel: started touching (overlap 0), one code counts
# the linear dashpot's force at zero overlap in the first half kick and the other does not
# (seen as 0.34 % in the normal restitution at t_c/200).
GAP_STEPS = 10.5


def start_height(vz, dt):
    return R + GAP_STEPS * dt * abs(vz)


def vdem_scene(law, e, end, mu, vx, vz, dt, steps, csv_path):
    t_end = steps * dt
    if law == "linear":
        contact = (f"  law: linear_spring_dashpot\n  k_n: {K_N!r}\n  e_n: {e!r}\n"
                   f"  end_of_contact: {end}\n"
                   f"  tangential: {{law: linear, k_t: {K_T!r}, damping: 0.0, friction: {mu!r}}}\n")
    else:
        contact = (f"  law: hertz\n  e_n: {e!r}\n  end_of_contact: {end}\n"
                   f"  wall: {{youngs_modulus: {E_W!r}, poisson_ratio: {NU_W!r}}}\n"
                   f"  tangential: {{law: mindlin, friction: {mu!r}}}\n")
    return (f"gravity: [0.0, 0.0, 0.0]\n"
            f"materials:\n  - {{name: alumina, density: {RHO!r}, youngs_modulus: {E_S!r}, "
            f"poisson_ratio: {NU_S!r}}}\n"
            f"contact:\n{contact}"
            f"walls:\n  - plane: {{point: [0, 0, 0], normal: [0, 0, 1], name: floor}}\n"
            f"particles:\n  - {{position: [0.0, 0.0, {start_height(vz, dt)!r}], velocity: [{vx!r}, 0.0, {vz!r}], "
            f"angular_velocity: [0.0, 0.0, 0.0], radius: {R!r}, material: alumina}}\n"
            f"integrator: velocity_verlet\n"
            f"time_step: {{value: {dt!r}}}\n"
            f"end_time: {t_end * (1 + 1e-12)!r}\n"
            f"outputs:\n  trajectory_csv: {{file: {csv_path}, every_time: {t_end * (1 - 1e-9)!r}}}\n")


def lammps_model(law, e, end, mu, tangential_damping=True):
    """The same model in `fix wall/gran granular` words (doc/performance.md, "Friction");
    tangential_damping=False drops LAMMPS' tangential dashpot (a diagnostic, not vdem's model)."""
    limit = " limit_damping" if end == "clamp" else ""
    if law == "linear":
        eta = 2 * beta(e) * math.sqrt(MASS * K_N)  # N s/m, `damping velocity` takes it as is
        return (f"hooke {K_N!r} {eta!r} tangential linear_history {K_T!r} 0 {mu!r} "
                f"damping velocity{limit}")
    if e >= 1.0:
        damping, arg = "velocity", 0.0
    else:  # vdem's factor of sqrt(m* k_n(delta)) is sqrt(5) |beta|; tsuji's is a fit of e
        damping, arg = "tsuji", tsuji_argument_for(math.sqrt(5.0) * beta(e))
    x_gamma_t = 2 * math.sqrt(G_STAR / E_STAR) if e < 1.0 else 0.0  # eta_t / eta_n of vdem's rule
    if not tangential_damping:
        x_gamma_t = 0.0
    return (f"hertz {4.0 / 3.0 * E_STAR!r} {arg!r} tangential mindlin {8 * G_STAR!r} "
            f"{x_gamma_t!r} {mu!r} damping {damping}{limit}")


def run(cmd, **kw):
    r = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if r.returncode != 0:
        fail(f"{' '.join(cmd[:3])} ... failed (exit {r.returncode}):\n{r.stdout[-2000:]}{r.stderr[-2000:]}")
    return r.stdout


def run_vdem(vdem, work, tag, scene_text):
    path = os.path.join(work, tag + ".yaml")
    with open(path, "w") as f:
        f.write(scene_text)
    run([vdem, "run", path, "--quiet"])
    rows = list(csv.DictReader(open(os.path.join(work, tag + ".csv"))))
    if not rows or "wy" not in rows[-1]:
        fail(f"{tag}.csv: no spin columns (wx, wy, wz) in vdem's trajectory")
    last = rows[-1]
    return {k: float(last[k]) for k in ("time", "z", "vx", "vz", "wy")}


def run_lammps(lmp, work, tag, model, vx, vz, dt, steps, pin):
    out = os.path.join(work, tag + ".dump")
    text = run(pin + [lmp, "-in", LAMMPS_INPUT, "-log", "none", "-var", "d", repr(D), "-var", "rho",
                      repr(RHO), "-var", "z0", repr(start_height(vz, dt)), "-var", "vx", repr(vx),
                      "-var", "vz", repr(vz), "-var", "model",
                      model, "-var", "dt", repr(dt), "-var", "nrun", str(steps), "-var", "out", out],
               cwd=work)
    m = re.search(r"Loop time of ([0-9.eE+-]+) on \d+ procs for (\d+) steps", text)
    lines = open(out).read().split("\n")
    head = lines[8].split()[2:]  # ITEM: ATOMS id x y ...
    vals = dict(zip(head, map(float, lines[9].split())))
    return {"z": vals["z"], "vx": vals["vx"], "vz": vals["vz"], "wy": vals["omegay"],
            "loop_seconds": float(m.group(1)) if m else float("nan")}


def observables(vx0, vz0, res):
    """Rebound angle of the centre (deg from the normal), spin, v_t'/v_t and v_n'/v_n, and the
    height at the end (the same in both codes when their normal forces are the same)."""
    return {"z": res["z"], "angle": math.degrees(math.atan2(res["vx"], res["vz"])), "spin": res["wy"],
            "et": res["vx"] / vx0, "en": -res["vz"] / vz0}


def timing(vdem, lmp, work, pin, steps):
    """Time per step of each code on a 45-degree impact held in contact for all `steps` (the
    step is the contact's half duration over `steps`), e = 0.5 with pull."""
    rows = []
    th = math.radians(45.0)
    vx, vz = SPEED * math.sin(th), -SPEED * math.cos(th)
    for law in ("linear", "mindlin"):
        dt = 0.5 * contact_time(law, SPEED * math.cos(th)) / steps
        tag = f"timing_{law}"
        scene = vdem_scene(law, 0.5, "pull", 0.092, vx, vz, dt, steps, os.path.join(work, tag + ".csv"))
        scene = scene[:scene.index("outputs:")]
        path = os.path.join(work, tag + ".yaml")
        with open(path, "w") as f:
            f.write(scene)
        out = run(pin + [vdem, "bench", path, "--steps", str(steps), "--search", "verlet_list",
                         "--threads", "1", "--json"])
        per_vdem = [float(x) for x in re.findall(r'"seconds_per_step": ([0-9.eE+-]+)', out)][0]
        res = run_lammps(lmp, work, tag, lammps_model(law, 0.5, "pull", 0.092), vx, vz, dt, steps, pin)
        rows.append((law, steps, per_vdem, res["loop_seconds"] / steps))
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--vdem", default=os.path.join(ROOT, "build", "apps", "vdem"))
    ap.add_argument("--mu", type=float, default=0.092)
    ap.add_argument("--angles", default="5,15,25,35,45,55,65,75,85")
    ap.add_argument("--steps-per-contact", type=int, default=200)
    ap.add_argument("--timing-steps", type=int, default=1000000)
    ap.add_argument("--core", type=int, default=0, help="core the timed runs are pinned to")
    ap.add_argument("--no-lammps-tangential-damping", action="store_true",
                    help="diagnostic: LAMMPS without its Mindlin tangential dashpot")
    ap.add_argument("--csv", default=os.path.join(ROOT, "out", "oblique_lammps", "oblique_lammps.csv"))
    ap.add_argument("--png", default=os.path.join(ROOT, "out", "oblique_lammps", "oblique_lammps.png"))
    a = ap.parse_args()
    lmp = shutil.which("lmp")
    if not lmp:
        fail("LAMMPS (lmp) not found: tools/install-deps.sh --bench installs it")
    if not os.access(a.vdem, os.X_OK):
        fail(f"{a.vdem}: no vdem program (cmake --build --preset default)")
    try:
        angles = [float(x) for x in a.angles.split(",")]
    except ValueError:
        fail(f"--angles: '{a.angles}' is not a comma-separated list of degrees")
    if not all(0 < x < 90 for x in angles) or not a.mu > 0:
        fail("--angles must lie strictly between 0 and 90 degrees and --mu must be positive")
    pin = ["taskset", "-c", str(a.core)] if shutil.which("taskset") else []
    work = tempfile.mkdtemp(prefix="vdem_oblique_")
    slide = math.degrees(math.atan(3.5 * a.mu * 2.0))  # e = 1; e = 0.5: atan(3.5 mu 1.5)
    print(f"oblique impact: d = {D} m, rho = {RHO}, {SPEED} m/s, mu = {a.mu}; both codes velocity "
          f"Verlet, dt = t_c/{a.steps_per_contact}; work folder {work}")
    print(f"rigid theory: slides throughout above {slide:.2f} deg (e = 1), "
          f"{math.degrees(math.atan(3.5 * a.mu * 1.5)):.2f} deg (e = 0.5)")
    table = []
    for label, law, e, end in CONFIGS:
        dt = contact_time(law, SPEED) / a.steps_per_contact
        model = lammps_model(law, e, end, a.mu, not a.no_lammps_tangential_damping)
        print(f"\n{label}  (LAMMPS: {model})")
        print(f"{'angle':>5} | {'rebound angle (deg)':^21} | {'spin (rad/s)':^29} | {'pred.':>7} | "
              f"{'v_t`/v_t':^17} | {'pred.':>7} | {'v_n`/v_n':^17}")
        print(f"{'':>5} | {'vdem':>10} {'LAMMPS':>10} | {'vdem':>9} {'LAMMPS':>9} {'L/v':>9} | "
              f"{'L/v':>7} | {'vdem':>8} {'LAMMPS':>8} | {'L/v dvt':>7} | {'vdem':>8} {'LAMMPS':>8}")
        dz = 0.0
        for th in angles:
            t = math.radians(th)
            vx, vz = SPEED * math.sin(t), -SPEED * math.cos(t)
            steps = int(math.ceil(3.0 * contact_time(law, -vz) / dt + GAP_STEPS))
            tag = f"{law}_e{e}_{end}_{th:g}"
            v = observables(vx, vz, run_vdem(a.vdem, work, tag, vdem_scene(
                law, e, end, a.mu, vx, vz, dt, steps, os.path.join(work, tag + ".csv"))))
            l = observables(vx, vz, run_lammps(lmp, work, tag, model, vx, vz, dt, steps, []))
            dz = max(dz, abs(v["z"] - l["z"]))
            sliding = math.tan(t) >= 3.5 * a.mu * (1 + e)
            pred = predicted_ratios(law, e, end, -vz) if sliding else None
            p_spin = f"{pred['spin']:7.5f}" if pred else f"{'stick':>7}"
            p_dvt = f"{pred['dvt']:7.5f}" if pred else f"{'stick':>7}"
            dvt_ratio = (1 - l["et"]) / (1 - v["et"]) if v["et"] != 1 else float("nan")
            print(f"{th:5g} | {v['angle']:10.5f} {l['angle']:10.5f} | {v['spin']:9.4f} "
                  f"{l['spin']:9.4f} {l['spin'] / v['spin']:9.6f} | {p_spin} | {v['et']:8.5f} "
                  f"{l['et']:8.5f} | {p_dvt} | {v['en']:8.5f} {l['en']:8.5f}   "
                  f"(dvt L/v {dvt_ratio:.5f})")
            table.append({"config": label, "law": law, "e": e, "end_of_contact": end, "mu": a.mu,
                          "angle": th, "dt": dt, "steps": steps,
                          **{f"vdem_{k}": x for k, x in v.items()},
                          **{f"lammps_{k}": x for k, x in l.items()},
                          "lammps_over_vdem_spin": l["spin"] / v["spin"],
                          "lammps_over_vdem_dvt": dvt_ratio,
                          "predicted_spin": pred["spin"] if pred else "",
                          "predicted_dvt": pred["dvt"] if pred else ""})
        print(f"largest |z vdem - z LAMMPS| after the same steps: {dz:.3g} m")
    print("\ntime per step, one impact held in contact, pinned to one core:")
    print(f"{'law':<8} {'steps':>8} {'vdem (s/step)':>14} {'LAMMPS (s/step)':>16} {'LAMMPS / vdem':>14}")
    for law, n, tv, tl in timing(a.vdem, lmp, work, pin, a.timing_steps):
        print(f"{law:<8} {n:>8} {tv:>14.4g} {tl:>16.4g} {tl / tv:>14.1f}")
    os.makedirs(os.path.dirname(os.path.abspath(a.csv)), exist_ok=True)
    with open(a.csv, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(table[0]))
        w.writeheader()
        w.writerows(table)
    print(f"\nwrote {a.csv}")
    plot(table, a.png, a.mu)


def plot(table, png, mu):
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("no matplotlib: no figure (/usr/bin/python3 has it)")
        return
    fig, axes = plt.subplots(2, 3, figsize=(14, 7.5))
    for row, law in enumerate(("linear", "mindlin")):
        for label in [c[0] for c in CONFIGS if c[1] == law]:
            rows = [r for r in table if r["config"] == label]
            th = [r["angle"] for r in rows]
            for ax, key, name in zip(axes[row], ("angle", "spin", "et"),
                                     ("rebound angle (deg)", "spin after (rad/s)", "v_t' / v_t")):
                (line,) = ax.plot(th, [r[f"vdem_{key}"] for r in rows], "-", label=f"vdem, {label}")
                ax.plot(th, [r[f"lammps_{key}"] for r in rows], "o", mfc="none",
                        color=line.get_color(), label=f"LAMMPS, {label}")
                ax.set_xlabel("incidence angle from the normal (deg)")
                ax.set_ylabel(name)
        axes[row][0].legend(fontsize=7)
        axes[row][1].set_title(f"{law}: lines vdem, circles LAMMPS (mu = {mu})")
    fig.tight_layout()
    os.makedirs(os.path.dirname(os.path.abspath(png)), exist_ok=True)
    fig.savefig(png, dpi=100)
    print(f"wrote {png}")


if __name__ == "__main__":
    main()
