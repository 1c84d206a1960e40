#!/usr/bin/env python3
"""Recomputes the numbers quoted in doc/physics.md from first principles (standard library only).

Each block names the section of doc/physics.md it checks and prints what it computed beside the
value the document quotes. Run: python3 tools/physics/check_formulas.py
"""
import cmath
import math
import os

PI = math.pi
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
failures = []


def check(label, got, want, rel=None, abs_=None):
    ok = (abs(got - want) <= abs_) if abs_ is not None else (abs(got - want) <= rel * abs(want))
    print(f"  {'ok ' if ok else 'BAD'} {label}: {got:.6g} (doc: {want:.6g})")
    if not ok:
        failures.append(label)


def zeta_of(e):
    return -math.log(e) / math.sqrt(PI**2 + math.log(e) ** 2) if e < 1 else 0.0


def rk4(f, y, t, dt):
    k1 = f(t, y)
    k2 = f(t + dt / 2, [a + dt / 2 * b for a, b in zip(y, k1)])
    k3 = f(t + dt / 2, [a + dt / 2 * b for a, b in zip(y, k2)])
    k4 = f(t + dt, [a + dt * b for a, b in zip(y, k3)])
    return [a + dt / 6 * (b + 2 * c + 2 * d + e) for a, b, c, d, e in zip(y, k1, k2, k3, k4)]


def contact(force, v0, m, dt, clamp=False):
    """Integrates one normal contact from delta = 0, delta' = v0 until it ends; returns
    (exit speed, contact time). force(delta, rate) is the repulsive force; with clamp, the force
    is kept >= 0 and the contact ends when it would pull."""
    y, t = [0.0, v0], 0.0

    def f(_t, s):
        fn = force(s[0], s[1])
        if clamp:
            fn = max(fn, 0.0)
        return [s[1], -fn / m]

    while True:
        y1 = rk4(f, y, t, dt)
        ended = y1[0] <= 0.0 or (clamp and t > 0 and force(y1[0], y1[1]) <= 0.0)
        if ended and t > 0:
            # halve the last step until the end is located to round-off
            lo, hi, ylo = 0.0, dt, y
            for _ in range(60):
                mid = (lo + hi) / 2
                ym = rk4(f, ylo, t, mid)
                e = ym[0] <= 0.0 or (clamp and force(ym[0], ym[1]) <= 0.0)
                hi, lo = (mid, lo) if e else (hi, mid)
            ye = rk4(f, y, t, hi)
            return -ye[1], t + hi
        y, t = y1, t + dt


print("Section 1: linear spring-dashpot")
m_star, k = 1.0, 1.0
for e in (0.9, 0.5, 0.1):
    z = zeta_of(e)
    w0 = math.sqrt(k / m_star)
    beta = z * w0
    wd = w0 * math.sqrt(1 - z * z)
    tc = PI / wd
    check(f"e = {e}: exp(-beta t_c)", math.exp(-beta * tc), e, rel=1e-12)
    check(f"e = {e}: t_c = sqrt(m*/k) sqrt(pi^2 + ln^2 e)", tc,
          math.sqrt(m_star / k) * math.sqrt(PI**2 + math.log(e) ** 2), rel=1e-12)
    eta = 2 * z * math.sqrt(m_star * k)
    vout, tsim = contact(lambda d, r: k * d + eta * r, 1.0, m_star, 1e-3)
    check(f"e = {e}: integrated restitution (force may pull)", vout, e, rel=1e-8)
    check(f"e = {e}: integrated contact time", tsim, tc, rel=1e-8)
print("  restitution when the force is clamped at zero (Schwager and Poschel 2007):")
for e, want in ((0.1, 0.253), (0.3, 0.397), (0.5, 0.550), (0.7, 0.718), (0.9, 0.902)):
    eta = 2 * zeta_of(e) * math.sqrt(m_star * k)
    vout, _ = contact(lambda d, r: k * d + eta * r, 1.0, m_star, 1e-3, clamp=True)
    check(f"requested {e}, clamped", vout, want, abs_=6e-4)

print("Section 2: the exact bounce on a floor with gravity")
g, r, h0, rho = 9.81, 0.1, 0.5, 2600.0
m = rho * PI * (2 * r) ** 3 / 6


def exact_bounce(kn, e, v_in, clamp=False):
    """Closed form of section 2: returns (rebound speed, overlap at exit)."""
    z = zeta_of(e)
    w0 = math.sqrt(kn / m)
    beta = z * w0
    wd = w0 * math.sqrt(1 - z * z)
    eta = 2 * beta * m
    A = -g / w0**2
    B = (v_in + beta * A) / wd

    def d(t):
        return g / w0**2 + math.exp(-beta * t) * (A * math.cos(wd * t) + B * math.sin(wd * t))

    def dd(t):
        ex = math.exp(-beta * t)
        return ex * (-beta * (A * math.cos(wd * t) + B * math.sin(wd * t))
                     + wd * (-A * math.sin(wd * t) + B * math.cos(wd * t)))

    end = (lambda t: kn * d(t) + eta * dd(t)) if clamp else d
    # the overlap peaks before half a damped period; the end lies between there and a period
    lo, hi = 0.5 * PI / wd, 1.5 * PI / wd
    for _ in range(200):
        mid = (lo + hi) / 2
        lo, hi = (mid, hi) if end(mid) > 0 else (lo, mid)
    return -dd(hi), d(hi)


def apex1(kn, e):
    v_in = math.sqrt(2 * g * (h0 - r))
    vout, dend = exact_bounce(kn, e, v_in)
    return (r - dend) + vout**2 / (2 * g)


for kn, e, want in ((5e4, 0.9, 1.163), (5e4, 0.5, 6.858), (5e5, 0.9, 0.358), (5e5, 0.5, 2.130),
                    (5e6, 0.9, 0.112), (5e6, 0.5, 0.670)):
    h1 = (h0 - r) * e**2 + r
    check(f"k_n = {kn:g}, e = {e}: apex 1 below h_1, %", 100 * (h1 - apex1(kn, e)) / h1, want,
          abs_=6e-4)
check("e = 1: apex 1 equals h0", apex1(5e4, 1.0), h0, rel=1e-12)
# cross-check of the closed form against a direct integration of the contact
kn, e = 5e4, 0.5
eta = 2 * zeta_of(e) * math.sqrt(m * kn)
v_in = math.sqrt(2 * g * (h0 - r))
vout_num, _ = contact(lambda d, rate: kn * d + eta * rate - m * g, v_in, m, 1e-6)
check("closed form vs RK4 rebound speed (k_n = 5e4, e = 0.5)", exact_bounce(kn, e, v_in)[0],
      vout_num, rel=1e-9)

print("Section 2.1: MFIX DEM01")
g_mfix = 9.80665
t1 = math.sqrt(2 * (h0 - r) / g_mfix)
check("stage 1 ends at t_1, s", t1, 0.28562, rel=2e-5)
check("impact speed g t_1, m/s", g_mfix * t1, 2.8009, rel=2e-5)
check("0.5 - g t^2/2 at t = 0.00586813, g = 9.80665", 0.5 - 0.5 * g_mfix * 0.00586813**2,
      0.49983115, abs_=5e-9)
check("the same with g = 9.81", 0.5 - 0.5 * 9.81 * 0.00586813**2, 0.49983110, abs_=5e-9)


def tcoll50(kn, e):
    mp = m / 2
    eta = 2 * zeta_of(e) * math.sqrt(mp * kn)
    return PI / math.sqrt(kn / mp - eta**2 / (4 * mp * mp)) / 50


check("TCOLL/50 at k_n = 1e4, e_n = 0.6, s", tcoll50(1e4, 0.6), 1.4855e-3, rel=1e-4)
check("TCOLL/50 at k_n = 1e5, e_n = 1, s", tcoll50(1e5, 1.0), 4.6366e-4, rel=1e-4)
check("TCOLL/50 at k_n = 1e4, e_n = 0.9, s", tcoll50(1e4, 0.9), 1.46703e-3, rel=1e-5)


def mfix_rows(dt, usr_dt=5e-3, tstop=0.5):
    """The steps MFIX's output manager writes: at the first step with t + 0.1 dt at or past the
    next multiple of USR_DT, and at the step that passes TSTOP."""
    steps, nxt = [0], (int(0.1 * dt / usr_dt) + 1) * usr_dt
    last = math.ceil(tstop / dt)
    for n in range(1, last + 1):
        t = n * dt
        if t + 0.1 * dt >= nxt or n == last:
            steps.append(n)
            nxt = (int((t + 0.1 * dt) / usr_dt) + 1) * usr_dt
    return steps


rows = mfix_rows(tcoll50(1e4, 0.9))
check("first written steps at dt = 1.46703e-3 s are 0, 4, 7, 11, 14, 17",
      float(rows[:6] == [0, 4, 7, 11, 14, 17]), 1.0, abs_=0)
# Every block of MFIX's position table: its times are exactly these steps (to its 8 decimals).
table = os.path.join(os.path.dirname(__file__), "..", "..", "data", "mfix-reference",
                     "DEM01_AUTOTEST_POST_POS.dat")
blocks, kn_now, en_now = [], None, None
with open(table) as f:
    for line in f:
        w = line.split()
        if len(w) == 3 and w[0] == "KN" and w[1] == "=":
            kn_now = float(w[2])
        elif len(w) == 3 and w[0] == "DES_EN_INPUT":
            en_now = float(w[2])
            blocks.append((kn_now, en_now, []))
        elif len(w) == 6 and blocks:
            try:
                blocks[-1][2].append(float(w[0]))
            except ValueError:
                pass
worst = 0.0
for kn, e, times in blocks:
    dt = tcoll50(kn, e)
    steps = mfix_rows(dt)
    if len(steps) != len(times):
        worst = math.inf
        continue
    worst = max(worst, max(abs(t - n * dt) for t, n in zip(times, steps)))
print(f"  {len(blocks)} blocks: max |t_row - n dt| over the rows MFIX's rule writes: {worst:.4g} s")
check("  within the tables' rounding to 8 decimals", float(worst <= 5e-9), 1.0, abs_=0)


def clamped_end(kn, e, v_in, clamp):
    """Closed form of section 2 from delta = 0, delta' = v_in: the end of contact by a scan of
    the first damped period and bisection; None if it never ends."""
    z = zeta_of(e)
    w0 = math.sqrt(kn / m)
    beta, wd = z * w0, w0 * math.sqrt(1 - z * z)
    eta = 2 * beta * m
    A = -g / w0**2
    B = (v_in + beta * A) / wd

    def d(t):
        return g / w0**2 + math.exp(-beta * t) * (A * math.cos(wd * t) + B * math.sin(wd * t))

    def dd(t):
        return math.exp(-beta * t) * ((wd * B - beta * A) * math.cos(wd * t)
                                      - (beta * B + wd * A) * math.sin(wd * t))

    def end(t):
        return kn * d(t) + eta * dd(t) if clamp else d(t)

    prev, n = 0.0, 4096
    for i in range(1, n + 1):
        t = 2 * PI / wd * i / n
        if end(t) <= 0:
            lo, hi = prev, t
            for _ in range(200):
                mid = (lo + hi) / 2
                lo, hi = (mid, hi) if end(mid) > 0 else (lo, mid)
            return -dd(hi), d(hi), eta
        prev = t
    return None


v_drop = math.sqrt(2 * g * 0.008)
vout, dend, eta = clamped_end(5e4, 0.5, v_drop, True)
check("clamped, k_n = 5e4, e_n = 0.5, 8 mm drop: release speed, m/s", vout, 0.0900, abs_=5e-5)
check("  overlap at release, mm", 1e3 * dend, 0.573, abs_=5e-4)
check("  overlap at release = eta v_out / k_n, mm", 1e3 * eta * vout / 5e4, 1e3 * dend, rel=1e-9)
check("  2 eta g / k_n, m/s", 2 * eta * g / 5e4, 0.1248, abs_=5e-5)
check("  caught again: v_out^2 < 2 g delta_e", float(vout**2 < 2 * g * dend), 1.0, abs_=0)
check("  unclamped, the same drop never leaves",
      float(clamped_end(5e4, 0.5, v_drop, False) is None), 1.0, abs_=0)

print("Section 3 and 6: MFIX's DEM02 step TCOLL/50 with m* = m/2")
for kn, want in ((5e4, 6.56e-4), (5e5, 2.07e-4), (5e6, 6.56e-5)):
    mp = m / 2
    check(f"e = 1, k_n = {kn:g}: dt", PI / math.sqrt(kn / mp) / 50, want, rel=3e-3)
check("resting-apex difference 100 m g/(k_n r) at k_n = 5e5, %", 100 * m * g / (5e5 * r),
      100 * (m * g / 5e5) / r, rel=1e-12)


def spectral_radius(mat):
    """Largest |eigenvalue|: characteristic polynomial by Faddeev-LeVerrier, roots by
    Durand-Kerner (small matrices only)."""
    n = len(mat)
    ident = [[1.0 if i == j else 0.0 for j in range(n)] for i in range(n)]

    def mul(a, b):
        return [[sum(a[i][k] * b[k][j] for k in range(n)) for j in range(n)] for i in range(n)]

    coeffs, mk = [1.0], [row[:] for row in ident]  # monic: x^n + c1 x^(n-1) + ...
    for k in range(1, n + 1):
        am = mul(mat, mk)
        c = -sum(am[i][i] for i in range(n)) / k
        coeffs.append(c)
        mk = [[am[i][j] + (c if i == j else 0.0) for j in range(n)] for i in range(n)]
    roots = [complex(0.4, 0.9) ** i for i in range(n)]
    for _ in range(300):
        new = []
        for i, x in enumerate(roots):
            p = 0
            for c in coeffs:
                p = p * x + c
            q = 1
            for j, y in enumerate(roots):
                if i != j:
                    q *= x - y
            new.append(x - p / q)
        roots = new
    return max(abs(x) for x in roots)


def step_matrix(step, dim):
    cols = []
    for i in range(dim):
        s = [0.0] * dim
        s[i] = 1.0
        cols.append(step(s))
    return [[cols[j][i] for j in range(dim)] for i in range(dim)]


def verlet(wdt, z):
    # LAMMPS-style velocity Verlet on x'' = -x - 2 z x' (omega0 = 1, dt = wdt); the damping sees
    # the half-step velocity. State (x, v, a).
    h = wdt

    def step(s):
        x, v, a = s
        vh = v + h / 2 * a
        x1 = x + h * vh
        a1 = -x1 - 2 * z * vh
        return [x1, vh + h / 2 * a1, a1]
    return step


def euler(wdt, z):
    h = wdt

    def step(s):
        x, v = s
        v1 = v + h * (-x - 2 * z * v)
        return [x + h * v1, v1]
    return step


def ab_mfix(wdt, z):
    # MFIX: v += dt/2 (3 a - a_prev); x += dt/2 (v_old + v_new). State (x, v, a_prev) with
    # a = a(x, v) evaluated at the start of the step.
    h = wdt

    def step(s):
        x, v, ap = s
        a = -x - 2 * z * v
        v1 = v + h / 2 * (3 * a - ap)
        return [x + h / 2 * (v + v1), v1, a]
    return step


def ab2_plain(wdt, z):
    # two-step Adams-Bashforth on both x and v. State (x, v, v_prev, a_prev).
    h = wdt

    def step(s):
        x, v, vp, ap = s
        a = -x - 2 * z * v
        return [x + h / 2 * (3 * v - vp), v + h / 2 * (3 * a - ap), v, a]
    return step


def limit(scheme, dim, z, lo=1e-3, hi=3.0):
    # largest omega0 dt with spectral radius <= 1 (+1e-12), by scanning then bisecting
    w = lo
    while w < hi and spectral_radius(step_matrix(scheme(w, z), dim)) <= 1 + 1e-12:
        w += 1e-2
    a, b = w - 1e-2, w
    for _ in range(40):
        mid = (a + b) / 2
        a, b = (mid, b) if spectral_radius(step_matrix(scheme(mid, z), dim)) <= 1 + 1e-12 else (a, mid)
    return a


print("Section 4: stability limits (spectral radius of one step on the damped oscillator)")
for e, want in ((0.9, 1.93), (0.5, 1.615), (0.1, 1.14)):
    z = zeta_of(e)
    formula = 2 * (math.sqrt(1 + z * z) - z)
    check(f"e = {e}: 2 (sqrt(1 + zeta^2) - zeta)", formula, want, abs_=5e-3)
    check(f"e = {e}: velocity Verlet's limit", limit(verlet, 3, z), formula, rel=1e-6)
    check(f"e = {e}: symplectic Euler's limit", limit(euler, 2, z), formula, rel=1e-6)
check("e -> 0 (zeta = 1): limit 2 (sqrt 2 - 1)", 2 * (math.sqrt(2) - 1), 0.828, abs_=1e-3)
for wdt in (0.02, 0.05):
    rho_m = spectral_radius(step_matrix(ab_mfix(wdt, 0.0), 3))
    rho_p = spectral_radius(step_matrix(ab2_plain(wdt, 0.0), 4))
    check(f"omega0 dt = {wdt}: MFIX AB growth per step / (omega0 dt)^4", (rho_m - 1) / wdt**4,
          1 / 8, rel=0.02)
    check(f"omega0 dt = {wdt}: plain AB2 growth per step / (omega0 dt)^4", (rho_p - 1) / wdt**4,
          1 / 4, rel=0.02)
# with the growth per contact held to 1 % (doc/stability.md), MFIX's scheme at e = 1:
w = 0.2
for _ in range(40):
    rho_m = spectral_radius(step_matrix(ab_mfix(w, 0.0), 3))
    w *= (math.log(1.01) / (PI / w * math.log(rho_m))) ** (1 / 3)
check("MFIX AB, e = 1: omega0 dt with 1 % growth per contact", w, 0.29, abs_=5e-3)
for z, want in ((0.02, 0.42), (0.1, 0.65)):
    check(f"zeta = {z}: plain AB2 stable window", limit(ab2_plain, 4, z), want, abs_=0.01)
for z, want in ((0.02, 0.56), (0.1, 1.03)):
    check(f"zeta = {z}: MFIX AB stable window", limit(ab_mfix, 3, z), want, abs_=0.01)

print("Section 5: Hertz")
gamma = math.gamma
integral = math.sqrt(PI) * gamma(7 / 5) / gamma(9 / 10)  # int_0^1 dx / sqrt(1 - x^(5/2))
const = 2 * integral * (15 / 16) ** 0.4
check("contact time constant", const, 2.868, abs_=5e-4)


def hertz_impact(Es, Rs, ms, v):
    dmax = (15 * ms * v**2 / (16 * Es * math.sqrt(Rs))) ** 0.4
    fmax = 4 / 3 * Es * math.sqrt(Rs) * dmax**1.5
    tc = const * (ms**2 / (Rs * Es**2 * v)) ** 0.2
    return dmax, fmax, tc


# Chung and Ooi test 1: two glass spheres at +-10 m/s
E, nu, rho_g, R = 48e9, 0.2, 2800.0, 0.01
mg = rho_g * 4 / 3 * PI * R**3
dmax, fmax, tc = hertz_impact(E / (2 * (1 - nu**2)), R / 2, mg / 2, 20.0)
check("Chung-Ooi 1: delta_max, um", dmax * 1e6, 274.1, rel=2e-3)
check("Chung-Ooi 1: F_max, kN", fmax * 1e-3, 10.70, rel=2e-3)
check("Chung-Ooi 1: t_c, us", tc * 1e6, 40.3, rel=3e-3)
# the same impact integrated
Es, Rs, ms = E / (2 * (1 - nu**2)), R / 2, mg / 2
vout, tsim = contact(lambda d, rate: 4 / 3 * Es * math.sqrt(Rs) * max(d, 0) ** 1.5, 20.0, ms, 1e-8)
check("Chung-Ooi 1: integrated t_c, us", tsim * 1e6, tc * 1e6, rel=1e-6)
# Chung and Ooi test 2: Al alloy sphere on a rigid plane at 0.2 m/s
E, nu, rho_a, R = 70e9, 0.3, 2699.0, 0.1
ma = rho_a * 4 / 3 * PI * R**3
dmax, fmax, tc = hertz_impact(E / (1 - nu**2), R, ma, 0.2)
print(f"  Chung-Ooi 2: delta_max {dmax * 1e6:.4g} um, F_max {fmax * 1e-3:.4g} kN, "
      f"t_c {tc * 1e6:.4g} us")
# Damped Hertz with the restitution-based coefficient: restitution and speed
print("  damped Hertz (gamma_n = 2 sqrt(5/6) |beta| sqrt(S_n m*)), force may pull:")
for e in (0.9, 0.5, 0.1):
    beta = math.log(e) / math.sqrt(math.log(e) ** 2 + PI**2)
    outs = []
    for v in (0.1, 1.0, 10.0):
        def fn(d, rate, beta=beta):
            dpos = max(d, 0.0)
            sn = 2 * Es * math.sqrt(Rs * dpos)
            gam = -2 * math.sqrt(5 / 6) * beta * math.sqrt(sn * ms)
            return 4 / 3 * Es * math.sqrt(Rs) * dpos**1.5 + gam * rate
        _, _, tc_v = hertz_impact(Es, Rs, ms, v)
        vo, _ = contact(fn, v, ms, tc_v / 4000)
        outs.append(vo / v)
    print(f"    requested e = {e}: e_out at 0.1, 1, 10 m/s = "
          + ", ".join(f"{x:.7f}" for x in outs))

print("Section 6.1: Chung and Ooi test 3 (restitution in against out)")


def graded_contact(force, v0, m, hmax, clamp=False):
    """As contact(), with the step cut to 2 % of the time the overlap needs to reach zero, so
    that Hertz's delta^(1/4) dashpot, not smooth at zero overlap, is followed at both ends."""
    y, t = [0.0, v0], 0.0

    def f(_t, s):
        fn = force(s[0], s[1])
        return [s[1], -(max(fn, 0.0) if clamp else fn) / m]

    def ended(s):
        return s[0] <= 0.0 or (clamp and s[1] < 0 and force(s[0], s[1]) <= 0.0)

    while True:
        h = hmax if y[1] == 0 else min(hmax, max(1e-9 * hmax, 0.02 * y[0] / abs(y[1])))
        y1 = rk4(f, y, t, h)
        if ended(y1):
            lo, hi = 0.0, h
            for _ in range(80):
                mid = (lo + hi) / 2
                hi, lo = (mid, lo) if ended(rk4(f, y, t, mid)) else (hi, mid)
            return -rk4(f, y, t, hi)[1] / v0
        y, t = y1, t + h


def lsd_clamped(e):
    """Closed form: the contact ends where omega0^2 d + 2 beta d' = 0 (section 6.1)."""
    z = zeta_of(e)
    wd = math.sqrt(1 - z * z)  # omega0 = 1
    theta = PI - math.atan2(2 * z, (1 - 2 * z * z) / wd)
    return -math.exp(-z * theta / wd) * (math.cos(theta) - z / wd * math.sin(theta))


# alumina on a rigid plane, R = 2.5 mm (Chung and Ooi test 3)
R3 = 2.5e-3
m3 = 4000 * 4 / 3 * PI * R3**3
E3 = 3.8e11 / (1 - 0.23**2)
_, _, tc3 = hertz_impact(E3, R3, m3, 3.9)
k3 = m3 * (PI / tc3) ** 2
check("LSD stiffness matching the Hertz duration at 3.9 m/s (alumina), N/m", k3, 6.9e7, rel=0.01)
E3i = 1.0e11 / (1 - 0.25**2)
m3i = 7000 * 4 / 3 * PI * R3**3
_, _, tc3i = hertz_impact(E3i, R3, m3i, 3.9)
check("the same for cast iron, N/m", m3i * (PI / tc3i) ** 2, 2.7e7, rel=0.01)
for e, want in ((0.01, 0.1729), (0.1, 0.2527), (0.3, 0.3971), (0.5, 0.5503), (0.7, 0.7182),
                (0.9, 0.9020)):
    check(f"e_in = {e}: clamped LSD closed form", lsd_clamped(e), want, abs_=6e-5)
    eta = 2 * zeta_of(e) * math.sqrt(m3 * k3)
    check(f"e_in = {e}: clamped LSD integrated", graded_contact(
        lambda d, r: k3 * d + eta * r, 3.9, m3, PI * math.sqrt(m3 / k3) / 4000, clamp=True),
        lsd_clamped(e), abs_=1e-10)
    beta = zeta_of(e)
    for clamp, want_h in ((False, e), (True, lsd_clamped(e))):
        for v in (0.39, 39.0):
            def fh(d, r, beta=beta):
                dp = max(d, 0.0)
                sn = 2 * E3 * math.sqrt(R3 * dp)
                return 4 / 3 * E3 * math.sqrt(R3) * dp**1.5 + 2 * math.sqrt(5 / 6) * beta * math.sqrt(
                    sn * m3) * r
            _, _, tcv = hertz_impact(E3, R3, m3, v)
            check(f"e_in = {e}: damped Hertz {'clamped' if clamp else 'pulling'} at {v} m/s",
                  graded_contact(fh, v, m3, tcv / 4000, clamp), want_h, abs_=1e-10)
check("e_in -> 0 (zeta -> 1): clamped limit e^-2", lsd_clamped(1e-300), math.exp(-2), abs_=1e-3)
check("e^-2", math.exp(-2), 0.1353, abs_=5e-5)
check("e_in = 0.01: t_c / undamped t_c = sqrt(pi^2 + ln^2 e) / pi",
      math.sqrt(PI**2 + math.log(0.01) ** 2) / PI, 1.774, abs_=5e-4)

print("section 7: drag of a uniform gas (MFIX DEM06)")
rho_g, mu_g, u_g, d6, rho_s = 1.2, 1.8e-5, 0.4, 1e-4, 2000.0


def sn_accel(v, g, buoyancy=True):
    w = u_g - v
    re = rho_g * d6 * abs(w) / mu_g
    net = g * ((rho_s - rho_g) / rho_s if buoyancy else 1.0)
    return net + 18 * mu_g * (1 + 0.15 * re**0.687) * w / (rho_s * d6 * d6)


def root(f, lo, hi):
    for _ in range(200):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if f(mid) > 0 else (lo, mid)
    return 0.5 * (lo + hi)


def history(g, h=1e-5, t_end=0.35):
    out, v = [0.0], 0.0
    per = round(0.01 / h)
    for n in range(1, round(t_end / h) + 1):
        k1 = sn_accel(v, g)
        k2 = sn_accel(v + h / 2 * k1, g)
        k3 = sn_accel(v + h / 2 * k2, g)
        k4 = sn_accel(v + h * k3, g)
        v += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4)
        if n % per == 0:
            out.append(v)
    return out


tau_st = rho_s * d6 * d6 / (18 * mu_g)
check("DEM06: tau_St, ms", tau_st * 1e3, 61.7, rel=1e-3)
vt = root(lambda v: sn_accel(v, -9.81), -1.0, 1.0)
check("DEM06: v_t at g = 9.81, m/s", vt, -0.0575355, rel=1e-6)
check("DEM06: v_t at g = 9.80665, m/s", root(lambda v: sn_accel(v, -9.80665), -1.0, 1.0),
      -0.0574017, rel=1e-6)
wt = u_g - vt
re_t = rho_g * d6 * wt / mu_g
check("DEM06: terminal slip, m/s", wt, 0.4575, rel=1e-4)
check("DEM06: terminal Re", re_t, 3.05, rel=2e-3)
tau_relax = tau_st / (1 + 0.15 * 1.687 * re_t**0.687)
check("DEM06: relaxation time at the terminal Re, ms", tau_relax * 1e3, 40.0, rel=2e-3)
vt_nb = root(lambda v: sn_accel(v, -9.81, buoyancy=False), -1.0, 1.0)
check("DEM06: v_t change without buoyancy, m/s", abs(vt_nb - vt), 2.35e-4, rel=1e-2)
m6 = rho_s * PI / 6 * d6**3
check("DEM06: MFIX TCOLL/50 at KN = 0.1, us", PI * math.sqrt(m6 / 2 / 0.1) / 50 * 1e6, 4.55,
      rel=2e-3)
# MFIX's RK4 column against our RK4 at either gravity
table = []
with open(os.path.join(ROOT, "data/mfix-reference/DEM06_AUTOTEST_POST_VEL.dat")) as f:
    for line in f.read().split("\n")[12:48]:
        cols = line.split()
        if len(cols) == 4:
            table.append(float(cols[1]))
for g, want in ((-9.81, 1.3e-4), (-9.80665, 7.2e-9)):
    diff = max(abs(a - b) for a, b in zip(history(g), table))
    check(f"DEM06: max |RK4 - MFIX's RK4 column| at g = {-g}, m/s", diff, want, rel=0.05)
# Stability on v' = -v / tau: the largest z = dt / tau with |amplification| <= 1
rk4_amp = lambda z: abs(1 - z + z**2 / 2 - z**3 / 6 + z**4 / 24)
check("relaxation limit, RK4", root(lambda z: 1 - rk4_amp(z) + 1e-300, 2.0, 3.0), 2.7853, rel=1e-4)

print("Section 9: friction and rotation")
# kappa = 1 + m* (r1^2/I1 + r2^2/I2) = 7/2 for any two solid spheres
for m1, r1, m2, r2 in ((1.0, 0.01, 3.0, 0.02), (0.02, 0.01, 0.2, 0.03), (5.0, 0.1, 5.0, 0.1)):
    ms = m1 * m2 / (m1 + m2)
    check(f"kappa, m = {m1}, {m2}", 1 + ms * (r1**2 / (0.4 * m1 * r1**2) + r2**2 / (0.4 * m2 * r2**2)),
          3.5, rel=1e-14)
check("DEM05: sliding throughout above, deg", math.degrees(math.atan(3.5 * 0.092 * 2)), 32.78,
      abs_=5e-3)
nu9, mu9 = 0.3, 0.1
es_over_gs = (1 / (1 - nu9**2)) / (1 / (2 * (2 - nu9) * (1 + nu9)))  # E*/G*, sphere on rigid wall
check("stick at first touch, vdem's Mindlin (secant), deg",
      math.degrees(math.atan(mu9 * 4 / 3 * es_over_gs / 8)), 4.63, abs_=5e-3)
check("stick at first touch, incremental Mindlin (tangent), deg",
      math.degrees(math.atan(mu9 * es_over_gs / 4)), 6.92, abs_=5e-3)
kt_kn = 2 * (1 - nu9) / (2 - nu9)
for e, want in ((1.0, 0.5821), (0.5, 0.6813)):
    z = zeta_of(e)
    check(f"small-angle limit cos(w_t t_c), e = {e}",
          math.cos(math.sqrt(3.5 * kt_kn) * PI / math.sqrt(1 - z * z)), want, abs_=5e-5)
# Impulses of the normal force over a pulling linear contact (m* = k = v = 1, closed form of
# section 1, midpoint rule): elastic part = P_n; |F_n| and max(F_n, 0) exceed it.
e9 = 0.5
z = zeta_of(e9)
wd = math.sqrt(1 - z * z)
n9 = 200000
h9 = PI / wd / n9
imp = {"F": 0.0, "abs": 0.0, "pos": 0.0, "el": 0.0}
for i in range(n9):
    t = (i + 0.5) * h9
    d = math.exp(-z * t) * math.sin(wd * t) / wd
    r = math.exp(-z * t) * (math.cos(wd * t) - z * math.sin(wd * t) / wd)
    f = d + 2 * z * r
    imp["F"] += f * h9
    imp["abs"] += abs(f) * h9
    imp["pos"] += max(f, 0.0) * h9
    imp["el"] += d * h9
check("e = 0.5: normal impulse / (1 + e)", imp["F"] / (1 + e9), 1.0, rel=1e-9)
check("e = 0.5: impulse of the elastic part / P_n", imp["el"] / imp["F"], 1.0, rel=1e-9)
check("e = 0.5: impulse of |F_n| / P_n", imp["abs"] / imp["F"], 1.0670, abs_=5e-5)
check("e = 0.5: impulse of max(F_n, 0) / P_n", imp["pos"] / imp["F"], 1.0335, abs_=5e-5)
for mu_s, want in ((0.2, 14.56), (0.4, 7.28), (0.6, 4.85), (0.8, 3.64), (1.0, 2.91)):
    check(f"DEM04: t_s at mu = {mu_s}, ms", 2 * 0.1 / (7 * mu_s * 9.81) * 1e3, want, abs_=5e-3)

print("Section 11: Thornton's oblique impact")
m11 = 2650 * 4 / 3 * PI * 0.025**3
es11 = 70e9 / (1 - 0.3**2)
tc11 = 2.868 * (m11**2 / (0.025 * es11**2 * 5.0)) ** 0.2  # section 5's elastic contact time
check("THORNTON: sphere mass, kg", m11, 0.17344, rel=1e-4)
check("THORNTON: Hertz contact time at 5 m/s, s", tc11, 9.538e-5, rel=1e-3)
check("THORNTON: linear k_n = pi^2 m / t_c^2, N/m", PI**2 * m11 / tc11**2, 1.882e8, rel=1e-3)
check("THORNTON: k_t, N/m", PI**2 * m11 / tc11**2 * kt_kn, 1.550e8, rel=1e-3)
check("THORNTON: k_t / k_n = 4 G* / E*", kt_kn, 4 / es_over_gs, rel=1e-14)
check("THORNTON: linear law sticks at first touch up to, deg",
      math.degrees(math.atan(0.1 / kt_kn)), 6.92, abs_=5e-3)
for e, want in ((1.0, 34.99), (0.5, 27.70)):
    check(f"THORNTON: sliding throughout above, e = {e}, deg",
          math.degrees(math.atan(3.5 * 0.1 * (1 + e))), want, abs_=5e-3)

print("Section 12: rolling resistance on a plane")
r12, g12 = 2.5e-3, 9.81
m12 = 2500 * 4 / 3 * PI * r12**3
check("ROLLING: spin decay 5/2 mu_r g / r at mu_r = 0.05, rad/s^2", 2.5 * 0.05 * g12 / r12, 490.5,
      rel=1e-12)
check("ROLLING: 5/7 mu_r g at mu_r = 0.05, m/s^2", 5 / 7 * 0.05 * g12, 0.35036, abs_=5e-6)
th12 = math.radians(10.0)
check("ROLLING: 5/7 g (sin - mu_r cos) at 10 deg, mu_r = 0.1, m/s^2",
      5 / 7 * g12 * (math.sin(th12) - 0.1 * math.cos(th12)), 0.52671, abs_=5e-6)
check("ROLLING: mu_r = 1.5 tan(10 deg)", 1.5 * math.tan(th12), 0.2645, abs_=5e-5)
check("ROLLING: model A's kick M dt / I at rest, rad/s",
      0.2645 * r12 * m12 * g12 * math.cos(th12) * 1e-6 / (0.4 * m12 * r12**2), 2.555e-3, rel=1e-3)
check("ROLLING: normal period 2 pi sqrt(m / k_n) / dt", 2 * PI * math.sqrt(m12 / 1e5) / 1e-6, 254,
      abs_=0.5)
check("ROLLING: least-squares slope bound, E sum|t - tm| / sum (t - tm)^2 x T / E",
      (lambda ts: sum(abs(t - 0.5) for t in ts) / sum((t - 0.5) ** 2 for t in ts))(
          [(i + 0.5) / 100000 for i in range(100000)]), 3.0, rel=1e-6)

# Section 13: Chung and Ooi's tests 4 to 8.
check("test 4: sliding throughout above, deg", math.degrees(math.atan(3.5 * 0.092 * 1.98)), 32.52,
      abs_=5e-3)
check("test 5: sliding throughout above, m/s", 3.5 * 0.3 * 2 * 5.0, 10.5, rel=1e-12)
check("tests 6, 8: sliding throughout above, rad/s", 3.5 * 0.4 * 1.5 * 0.2 / 0.1, 4.2, rel=1e-12)
for label, nu_s, e_s, want in (("steel", 0.30, 1.0, 0.81), ("polyethylene", 0.40, 1.0, 0.89),
                               ("alumina", 0.23, 0.98, 0.77), ("Al alloy", 0.33, 0.98, 0.84),
                               ("Al alloy", 0.33, 0.5, 1.11), ("nylon", 0.40, 0.5, 1.19)):
    check(f"initial stick |psi1| limit, {label}, e = {e_s}",
          2 * (2 - nu_s) / (3 * (1 - nu_s) * (1 + e_s)), want, abs_=5e-3)
# E*/G* = 2 (2 - nu) / (1 - nu) for a sphere on a rigid plane and for two bodies of one material
for nu_s in (0.23, 0.33, 0.4):
    E_s = 1e9
    G_s = E_s / (2 * (1 + nu_s))
    plane = (E_s / (1 - nu_s ** 2)) / (G_s / (2 - nu_s))
    pair = (E_s / (2 * (1 - nu_s ** 2))) / (G_s / (2 * (2 - nu_s)))
    check(f"E*/G*, plane, nu = {nu_s}", plane, 2 * (2 - nu_s) / (1 - nu_s), rel=1e-12)
    check(f"E*/G*, pair, nu = {nu_s}", pair, 2 * (2 - nu_s) / (1 - nu_s), rel=1e-12)
for label, E_s, nu_s, rho_s, v_s, want in (("alumina", 3.8e11, 0.23, 4000, 3.9, 0.0032),
                                           ("polyethylene", 1e9, 0.40, 1400, 5.0, 0.027)):
    m_s = rho_s * 4 / 3 * PI * 0.01 ** 3
    d_s = hertz_impact(E_s / (1 - nu_s ** 2), 0.01, m_s, v_s)[0] / 0.01
    check(f"delta_max / R on the plane, {label}", d_s, want, rel=0.02)
    check(f"delta_max / R = (5 pi rho v^2 / (4 E*))^(2/5), {label}", d_s,
          (5 * PI * rho_s * v_s ** 2 / (4 * E_s / (1 - nu_s ** 2))) ** 0.4, rel=1e-12)
for label, E_s, nu_s, rho_s, d_pair, d_plane, turn in (("Al alloy", 7e10, 0.33, 2700, 6.7e-4,
                                                        4.9e-4, 1.0e-4),
                                                       ("nylon", 2.5e9, 0.40, 1000, 1.7e-3, 1.2e-3,
                                                        2.5e-4)):
    r1, r2 = 0.1, 0.5
    m1 = rho_s * 4 / 3 * PI * r1 ** 3
    m2 = 1000 * rho_s * 4 / 3 * PI * r2 ** 3
    ms = m1 * m2 / (m1 + m2)
    Ep = E_s / (2 * (1 - nu_s ** 2))
    pair_d, _, pair_t = hertz_impact(Ep, r1 * r2 / (r1 + r2), ms, 0.2)
    plane_d = hertz_impact(E_s / (1 - nu_s ** 2), r1, m1, 0.2)[0]
    check(f"test 8, {label}: m1 / (m1 + m2)", m1 / (m1 + m2), 8.0e-6, rel=1e-3)
    check(f"test 8, {label}: delta_max / r1 on the sphere", pair_d / r1, d_pair, rel=0.05)
    check(f"test 8, {label}: delta_max / r1 on the plane", plane_d / r1, d_plane, rel=0.05)
    # the turn of the line of centres, v_t' t_c / (2 (r1 + r2)), v_t' = mu (1 + e) v_n
    check(f"test 8, {label}: line of centres' turn, rad", 0.4 * 1.5 * 0.2 * pair_t / (2 * (r1 + r2)),
          turn, rel=0.05)
check("test 6: centre's rebound angle sliding throughout, deg",
      math.degrees(math.atan(0.4 * 1.5 / 0.5)), 50.19, abs_=5e-3)

print("FAILED: " + ", ".join(failures) if failures else "all checks agree")
raise SystemExit(1 if failures else 0)
