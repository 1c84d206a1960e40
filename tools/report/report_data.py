"""What tools/report/make_report.py reads from vdem's CSV files and derives from them, in plain
Python (no matplotlib, no numpy), so that tests/report/test_report_data.py can run it in CI on
the small files of tests/data/report/.

The files are those `vdem verify --all --csv DIR/summary.csv` writes (summary.csv,
summary-points.csv and DIR/CASE-VARIANT.csv per case variant, the latter as `vdem verify CASE`
writes them), `vdem study CASE --csv F` and MFIX's DEM05 table. Each case's README names the
columns and quantity ids read here.
"""
import csv
import math
from collections import defaultdict

COMPARISON = ("quantity", "simulated", "reference", "difference")


def rows(path):
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def comparison(path):
    """A case's comparison table (quantity, simulated, reference, difference per row), by point.

    Returns {point label: {"variant", "verdict", "values", "q", "all"}}: "q" maps each quantity id
    to (simulated, reference) of its last row, "all" to the list of every row's pair (THORNTON's
    loop samples repeat ids 20 and 21). The swept values between the point's label and the table
    are the union of every point's keys; a point leaves the keys it lacks empty (ROLLING's explicit
    points sweep different ones), and "values" holds only its own.
    """
    with open(path, newline="") as f:
        reader = csv.reader(f)
        header = next(reader)
        if tuple(header[-5:-1]) != COMPARISON or header[:3] != ["case", "variant", "point"]:
            raise ValueError(f"{path}: not a comparison table (header {','.join(header)})")
        keys = header[3:-5]
        points = {}
        for line_no, r in enumerate(reader, start=2):
            if len(r) != len(header):
                raise ValueError(f"{path}:{line_no}: {len(r)} fields, the header has {len(header)}")
            p = points.setdefault(r[2], {"variant": r[1], "verdict": r[-1], "q": {}, "all": defaultdict(list),
                                         "values": {k: float(v) for k, v in zip(keys, r[3:-5]) if v != ""}})
            q = int(float(r[-5]))
            pair = (float(r[-4]), float(r[-3]))
            p["q"][q] = pair
            p["all"][q].append(pair)
        return points


def fit_line(xs, ys):
    """Least-squares slope and intercept of ys against xs."""
    n = len(xs)
    if n < 2:
        raise ValueError("a line needs two points")
    mx, my = sum(xs) / n, sum(ys) / n
    sxx = sum((x - mx) ** 2 for x in xs)
    slope = sum((x - mx) * (y - my) for x, y in zip(xs, ys)) / sxx
    return slope, my - slope * mx


def dem04_points(path):
    """DEM04's nine friction coefficients from one variant's CSV (its README: the samples every
    t_s / 10 of time_s, u_exact_m_s, u_vdem_m_s, w_*, slip_m_s; with MFIX's tables also the
    normalised figures at the first step past zero slip and MFIX's).

    While the sphere slides the closed form is a line, u = u0 - mu g t, and so are vdem's u and
    slip (exact to rounding from the resting overlap): u0 and mu g are the exact column's
    intercept and slope, t_s the zero of the line through vdem's sliding slip samples (slip above
    5 % of u0), u(t_s) vdem's sliding u on that line at t_s. Returns one dict per mu, in order.
    """
    by_mu = defaultdict(list)
    for r in rows(path):
        by_mu[float(r["mu"])].append(r)
    out = []
    for mu in sorted(by_mu):
        pts = sorted(by_mu[mu], key=lambda r: float(r["time_s"]))
        u_first = float(pts[0]["u_exact_m_s"])
        sliding = [r for r in pts if float(r["slip_m_s"]) > 0.05 * u_first]
        t = [float(r["time_s"]) for r in sliding]
        slope_exact, u0 = fit_line(t, [float(r["u_exact_m_s"]) for r in sliding])
        mug = -slope_exact
        a, b = fit_line(t, [float(r["slip_m_s"]) for r in sliding])
        ts = -b / a
        su, iu = fit_line(t, [float(r["u_vdem_m_s"]) for r in sliding])
        d = {"mu": mu, "u0": u0, "mu_g": mug, "t_s": ts, "u_ts": iu + su * ts,
             "nd_time": ts * mug / u0, "nd_velocity": (iu + su * ts) / u0,
             "sliding_samples": len(sliding)}
        if "mfix_ND_time" in pts[0]:
            for k in ("vdem_ND_time_first_step", "mfix_ND_time", "vdem_ND_velocity_first_step",
                      "mfix_ND_velocity"):
                d[k] = float(pts[0][k])
        out.append(d)
    return out


def rigid_oblique(theta_deg, mu, e):
    """Rigid-body theory of a sphere without spin striking a wall (doc/physics.md section 10,
    after Maw, Barber and Fawcett 1976): the rebound angle of the centre (degrees) and r w' / v.
    Sliding throughout when tan(theta) >= 7/2 mu (1 + e): v_t' = v_t - mu (1 + e) v_n and
    r w' = 5/2 mu (1 + e) v_n; else it leaves rolling, v_t' = r w' = 5/7 v_t. v_n' = e v_n."""
    th = math.radians(theta_deg)
    tan, vn = math.tan(th), math.cos(th)
    if tan >= 3.5 * mu * (1.0 + e):
        vt_over_vn, spin = tan - mu * (1.0 + e), 2.5 * mu * (1.0 + e) * vn
    else:
        vt_over_vn, spin = 5.0 / 7.0 * tan, 5.0 / 7.0 * math.sin(th)
    return math.degrees(math.atan2(vt_over_vn, e)), spin


def rigid_psi2(psi1):
    """Rigid-body theory in Maw, Barber and Fawcett's variables for any two solid spheres or a
    sphere on a wall (doc/physics.md section 10): psi2 = psi1 - 7 s when |psi1| >= 7 (sliding
    throughout), else 0 (it leaves rolling)."""
    return psi1 - math.copysign(7.0, psi1) if abs(psi1) >= 7.0 else 0.0


def rigid_omega(psi1):
    """Omega of a sphere without initial spin on a wall: 5 sliding throughout, else 5/7 psi1."""
    return math.copysign(5.0, psi1) if abs(psi1) >= 7.0 else 5.0 / 7.0 * psi1


def mfix_experiment(path):
    """The first block of MFIX's DEM05_AUTOTEST_POST_ALPHA.dat: Kharaz et al.'s (impact angle,
    rebound angle) pairs in degrees, the rows of two numbers under 'Impact Angle  Experiment'."""
    pairs, inside = [], False
    with open(path) as f:
        for line in f:
            words = line.split()
            if "Experiment" in line:
                inside = True
                continue
            if inside:
                try:
                    nums = [float(w) for w in words]
                except ValueError:
                    nums = []
                if len(nums) == 2:
                    pairs.append(tuple(nums))
                elif pairs:
                    break
    if not pairs:
        raise ValueError(f"{path}: no 'Impact Angle  Experiment' block")
    return pairs


def study(path):
    """A `vdem study` CSV: {integrator: [runs, finest step last... as written]} and the orders."""
    runs, orders = defaultdict(list), {}
    for r in rows(path):
        runs[r["integrator"]].append({k: (float(v) if k not in ("case", "variant", "point", "integrator") else v)
                                      for k, v in r.items()})
        orders[r["integrator"]] = float(r["observed_order"])
    return dict(runs), orders


def cell(text):
    """A markdown table cell: '|' escaped, line breaks folded."""
    return str(text).replace("|", "\\|").replace("\n", " ")


def number(v):
    """A measured value or limit as the tables print it ('-' for an empty field)."""
    if v in ("", None):
        return "-"
    x = float(v)
    if math.isnan(x):
        return "nan"
    return f"{x:.3g}"


def suite_tables(summary, points):
    """The first section from `vdem verify --all`'s summary.csv and summary-points.csv: one
    overview row per case variant, then per case one table of every point of every variant."""
    lines = ["## Every case", "",
             "Each registered case, variant by variant, from `vdem verify --all` (the same points "
             "`ctest -L verification` runs one by one): its points, the check that came closest "
             "to its limit (measured value, limit, and the fraction of the limit used), and the "
             "verdict. Each case's README says what it checks and where its tolerances come from.",
             "", "| case | variant | points passed | worst check (where) | measured | limit | "
             "fraction of limit | verdict |", "|---|---|---|---|---|---|---|---|"]
    for r in summary:
        where = r["worst_where"] or "sweep"
        lines.append(f"| {cell(r['case'])} | {cell(r['variant'])} | {r['points_passed']}/{r['points']} | "
                     f"{cell(r['worst_check'])} ({cell(where)}) | {number(r['worst_measured'])} | "
                     f"{cell(r['worst_relation'])} {number(r['worst_limit'])} | "
                     f"{number(r['worst_fraction_of_limit'])} | {r['verdict']} |")
    cases = list(dict.fromkeys(r["case"] for r in summary))
    passed = sum(r["verdict"] == "PASS" for r in summary)
    n_points = len(points)
    points_passed = sum(p["verdict"] == "PASS" for p in points)
    lines += ["", f"{passed} of {len(summary)} case variants of {len(cases)} cases pass; "
              f"{points_passed} of {n_points} points.", "",
              "### Every point", "",
              "Per case, every point of every variant: its checks passed, its check closest to "
              "its limit, and its verdict (from `summary-points.csv`; a case's sweep checks are "
              "in the table above).", ""]
    by_case = defaultdict(list)
    for p in points:
        by_case[p["case"]].append(p)
    for c in cases:
        pts = by_case.get(c, [])
        ok = sum(p["verdict"] == "PASS" for p in pts)
        fractions = [float(p["worst_fraction_of_limit"]) for p in pts if p["worst_fraction_of_limit"]]
        worst = f"; largest fraction of a limit {max(fractions):.3g}" if fractions else ""
        lines += [f"<details><summary>{c}: {ok} of {len(pts)} points pass{worst}</summary>", "",
                  "| variant | point | checks passed | worst check | measured | limit | fraction | verdict |",
                  "|---|---|---|---|---|---|---|---|"]
        for p in pts:
            lines.append(f"| {cell(p['variant'])} | {cell(p['point'])} | {p['checks_passed']}/{p['checks']} | "
                         f"{cell(p['worst_check'])} | {number(p['worst_measured'])} | "
                         f"{cell(p['worst_relation'])} {number(p['worst_limit'])} | "
                         f"{number(p['worst_fraction_of_limit'])} | {p['verdict']} |")
        lines += ["", "</details>", ""]
    return "\n".join(lines) + "\n"
