#!/usr/bin/env python3
"""What tools/report/make_report.py reads and derives (tools/report/report_data.py), on the small
files of tests/data/report/ and on MFIX's DEM05 table: CTest `report.parsing`. Plain Python, no
matplotlib: the report's figures are not drawn here.

The DEM04 files are samples of an exact slip then roll (u0 = 0.1 m/s, g = 9.81 m/s^2, lever r:
the slip falls at 7/2 mu g, t_s = u0 / (7/2 mu g), then u = 5/7 u0), printed to 12 significant
digits as vdem prints its tables.
"""
import math
import os
import sys
import tempfile
import unittest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
sys.path.insert(0, os.path.join(ROOT, "tools", "report"))
import report_data as rd  # noqa: E402

DATA = os.path.join(ROOT, "tests", "data", "report")


def data(name):
    return os.path.join(DATA, name)


class Dem04(unittest.TestCase):
    def test_slip_time_and_rolling_speed_from_the_sliding_samples(self):
        # 12 printed digits: each sample is rounded by at most 5e-13 relative, and a line
        # through ten of them moves its zero by about that much; 1e-10 leaves a margin of 200.
        points = rd.dem04_points(data("DEM04-v.csv"))
        self.assertEqual([p["mu"] for p in points], [0.2, 0.5])
        for p in points:
            mug = p["mu"] * 9.81
            self.assertEqual(p["sliding_samples"], 10)  # t = 1e-7 and k t_s / 10, k = 1 ... 9
            self.assertLess(abs(p["u0"] / 0.1 - 1), 1e-10)
            self.assertLess(abs(p["mu_g"] / mug - 1), 1e-10)
            self.assertLess(abs(p["t_s"] / (0.1 / (3.5 * mug)) - 1), 1e-10)
            self.assertLess(abs(p["nd_time"] / (2 / 7) - 1), 1e-10)
            self.assertLess(abs(p["nd_velocity"] / (5 / 7) - 1), 1e-10)
            self.assertNotIn("mfix_ND_time", p)

    def test_mfix_columns_are_read_when_present(self):
        (p,) = rd.dem04_points(data("DEM04-mfix.csv"))
        self.assertEqual(p["mfix_ND_time"], 0.28593282)
        self.assertEqual(p["vdem_ND_velocity_first_step"], 0.71427216)
        self.assertEqual(p["mfix_ND_velocity"], 0.71427215)


class Comparison(unittest.TestCase):
    def test_points_with_different_keys_leave_the_others_empty(self):
        # ROLLING's explicit points have different keys: the header holds them all (end, mu,
        # mu_r), spin.constant_torque leaves mu empty.
        pts = rd.comparison(data("ROLLING-default.csv"))
        self.assertEqual(sorted(pts), ["roll.epsd", "spin.constant_torque"])
        spin, roll = pts["spin.constant_torque"], pts["roll.epsd"]
        self.assertEqual(spin["values"], {"end": 0.016, "mu_r": 0.05})
        self.assertEqual(roll["values"], {"end": 0.02, "mu": 0.5, "mu_r": 0.05})
        self.assertEqual(roll["q"][1], (8.78e-06, 1.42e-05))
        self.assertEqual(roll["q"][2], (-0.3503662, -0.35035762))
        self.assertEqual(roll["verdict"], "FAIL")
        self.assertEqual(spin["q"][2], (-490.5, -490.5))

    def test_a_table_that_is_not_a_comparison_is_refused(self):
        with self.assertRaises(ValueError):
            rd.comparison(data("DEM04-v.csv"))

    def test_a_row_of_another_length_than_the_header_is_refused(self):
        # What vdem wrote before its CSV header held every point's keys.
        path = os.path.join(tempfile.mkdtemp(), "short.csv")
        with open(path, "w") as f:
            f.write("case,variant,point,end,quantity,simulated,reference,difference,point_verdict\n"
                    "R,default,a,0.1,0.2,1,2,3,-1,PASS\n")
        with self.assertRaisesRegex(ValueError, "short.csv:2: 10 fields, the header has 9"):
            rd.comparison(path)


class Theory(unittest.TestCase):
    def test_rigid_oblique_impact_is_continuous_where_sliding_begins(self):
        # At tan(theta) = 7/2 mu (1 + e) both branches give v_t' = 5/7 v_t and r w' = 5/7 v_t.
        mu, e = 0.092, 0.8
        edge = math.degrees(math.atan(3.5 * mu * (1 + e)))
        below, above = rd.rigid_oblique(edge - 1e-9, mu, e), rd.rigid_oblique(edge + 1e-9, mu, e)
        self.assertAlmostEqual(below[0], above[0], delta=1e-7)
        self.assertAlmostEqual(below[1], above[1], delta=1e-9)
        self.assertEqual(rd.rigid_oblique(0.0, mu, e), (0.0, 0.0))

    def test_rigid_oblique_impact_sliding_and_rolling(self):
        # Sliding at 60 degrees (mu = 0.092, e = 1): tan(theta') = tan 60 - 0.184, 57.1386 degrees
        # in DEM05's README, where vdem meets rigid-body theory to 4.4e-15 v (4 decimals printed).
        angle, spin = rd.rigid_oblique(60.0, 0.092, 1.0)
        self.assertAlmostEqual(angle, 57.1386, delta=5e-5)
        self.assertAlmostEqual(spin, 2.5 * 0.184 * 0.5, delta=1e-15)
        # Rolling at 10 degrees: v_t' = 5/7 v_t, v_n' = v_n.
        angle, spin = rd.rigid_oblique(10.0, 0.092, 1.0)
        self.assertAlmostEqual(math.tan(math.radians(angle)), 5 / 7 * math.tan(math.radians(10)), delta=1e-15)
        self.assertAlmostEqual(spin, 5 / 7 * math.sin(math.radians(10)), delta=1e-15)

    def test_normalised_rigid_body_theory(self):
        for psi1, psi2, omega in ((10.0, 3.0, 5.0), (-10.0, -3.0, -5.0), (7.0, 0.0, 5.0), (3.5, 0.0, 2.5)):
            self.assertEqual(rd.rigid_psi2(psi1), psi2)
            self.assertEqual(rd.rigid_omega(psi1), omega)

    def test_least_squares_line(self):
        slope, intercept = rd.fit_line([0.0, 1.0, 2.0, 4.0], [1.0, 3.0, 5.0, 9.0])
        self.assertEqual((slope, intercept), (2.0, 1.0))


class Files(unittest.TestCase):
    def test_kharaz_measurements_from_mfix_dem05_table(self):
        pairs = rd.mfix_experiment(os.path.join(ROOT, "data", "mfix-reference", "DEM05_AUTOTEST_POST_ALPHA.dat"))
        self.assertEqual(len(pairs), 9)
        self.assertEqual(pairs[0], (0.2397, 0.1194))
        self.assertEqual(pairs[-1], (60.0571, 57.3652))

    def test_study(self):
        runs, orders = rd.study(data("study.csv"))
        self.assertEqual(orders, {"velocity_verlet": 2.0, "event_rk4": 4.0})
        self.assertEqual([r["max_relative_error"] for r in runs["velocity_verlet"]], [4e-4, 1e-4])
        self.assertEqual(runs["event_rk4"][0]["point"], "p")


class Suite(unittest.TestCase):
    def test_tables_escape_bars_and_count_verdicts(self):
        text = rd.suite_tables(rd.rows(data("summary.csv")), rd.rows(data("summary-points.csv")))
        self.assertIn("1 of 2 case variants of 2 cases pass; 2 of 3 points.", text)
        self.assertIn("A: 2 of 2 points pass; largest fraction of a limit 0.5", text)
        self.assertIn("B: 0 of 1 points pass</summary>", text)
        rows = [line for line in text.splitlines() if line.startswith("| A | default | a.1 |")
                or line.startswith("| default | a.1 |")]
        self.assertEqual(len(rows), 1)
        self.assertIn("max \\|x - x(t)\\|, every step", rows[0])
        # Eight columns: nine bars that are not escaped.
        self.assertEqual(rows[0].replace("\\|", "").count("|"), 9)
        self.assertIn("| 3/3 |", rows[0])
        self.assertIn("| B | default | 0/1 | every sample reached (b.1) | 0 | == 1 | - | FAIL |", text)


if __name__ == "__main__":
    unittest.main()
