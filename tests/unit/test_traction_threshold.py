"""The bisection of benchmarks/analysis/traction_threshold.py and its report
(sweep_figures.py threshold): against a known threshold function the driver's
next-traction logic converges to it within the tolerance, extends the range
when a bracket is missing, and the report reads the windows off correctly."""
import argparse
import json
import os
import tempfile
import unittest

from benchmarks.analysis import threshold_report
from benchmarks.analysis import traction_threshold as tt


def bisect_against(true_threshold, lo=10.0, hi=40.0, tol=1.25, seed=None, start=None):
    """Runs the driver's logic against an oracle: bonded iff sigma > threshold."""
    outcomes = dict(seed or {})
    for _ in range(40):
        t = tt.threshold(outcomes)
        if t and t[1] - t[0] <= tol:
            return t, len(outcomes)
        nxt, state = tt.bracket(outcomes, lo, hi, start)
        if nxt is None:
            return state, len(outcomes)
        outcomes[nxt] = nxt > true_threshold
    raise AssertionError("did not terminate")


class Bisection(unittest.TestCase):
    def test_a_start_inside_the_range_extends_both_ways(self):
        # First run at 100 MPa of 30-500: a threshold of 47 is reached downwards
        # (100, 66.7, 44.4) and one of 260 upwards (100, 150, 225, 337.5).
        for true, first_steps in ((47.0, [100.0, 100.0 / 1.5]), (260.0, [100.0, 150.0])):
            outcomes, runs = {}, []
            for _ in range(2):
                nxt, _ = tt.bracket(outcomes, 30.0, 500.0, 100.0)
                runs.append(nxt)
                outcomes[nxt] = nxt > true
            self.assertEqual(runs, first_steps)
            (lo, hi, _), n = bisect_against(true, 30.0, 500.0, 12.5, start=100.0)
            self.assertLess(lo, true)
            self.assertGreater(hi, true)
            self.assertLessEqual(hi - lo, 12.5)
            self.assertLessEqual(n, 8)

    def test_brackets_the_threshold_within_the_tolerance(self):
        for true in (11.0, 17.3, 22.2, 29.9, 39.0):
            (lo, hi, monotone), _ = bisect_against(true)
            self.assertTrue(monotone)
            self.assertLessEqual(hi - lo, 1.25)
            self.assertLess(lo, true)
            self.assertGreaterEqual(hi, true)

    def test_seeded_bracket_needs_two_runs_for_5_MPa(self):
        # Seeds at 20 (rebound), 25 and 30 (bonded): 22.5, then 21.25 or 23.75.
        (lo, hi, _), n = bisect_against(21.0, seed={20.0: False, 25.0: True, 30.0: True})
        self.assertEqual((lo, hi), (20.0, 21.25))
        self.assertEqual(n, 5)

    def test_outside_the_range(self):
        self.assertEqual(bisect_against(5.0)[0], "always bonded")
        self.assertEqual(bisect_against(50.0)[0], "never bonded")

    def test_non_monotone_outcomes_are_flagged(self):
        lo, hi, monotone = tt.threshold({20.0: False, 22.5: True, 25.0: False, 30.0: True})
        self.assertEqual((lo, hi, monotone), (20.0, 22.5, False))

    def test_directory_names_are_stable(self):
        self.assertEqual(tt.sigma_name(21.25), "21.25MPa")
        self.assertEqual(tt.sigma_name(20.0), "20MPa")
        self.assertEqual(tt.sigma_name(1.0 / 3.0 * 60), "20MPa")


FAKE_CSBENCH = r"""#!/usr/bin/python3
# Stands in for `csbench sweep` with one velocity: bonded iff the traction
# exceeds 20 + (v - 600)/50 MPa; the run at 28.125 MPa and 900 m/s fails.
import json, os, sys
a = sys.argv[1:]
get = lambda k: a[a.index(k) + 1]
v, r = float(get("--velocities")), int(get("--resolutions"))
sigma = float(get("--set").split("=")[1].split()[0])
run = os.path.join(get("--out"), f"{get('--methods')}_v{v:g}_r{r}_coh-on")
os.makedirs(run, exist_ok=True)
status = "failed: NaN in sigma_xx" if (sigma == 28.125 and v == 900.0) else "ok"
with open(os.path.join(run, "summary.json"), "w") as f:
    json.dump({"method": get("--methods"), "resolution": r, "velocity_m_s": v, "cohesion": True,
               "status": status, "bonded": sigma > 20.0 + (v - 600.0) / 50.0}, f)
with open(os.path.join(os.path.dirname(run), "calls.log"), "a") as f:
    f.write("run\n")
"""


class Driver(unittest.TestCase):
    """main() end to end against a stand-in csbench: brackets, a failed run
    reported as such, and a restart that runs nothing again."""

    def test_brackets_failures_and_restart(self):
        with tempfile.TemporaryDirectory() as d:
            fake = os.path.join(d, "csbench")
            with open(fake, "w") as f:
                f.write(FAKE_CSBENCH)
            os.chmod(fake, 0o755)
            out = os.path.join(d, "thr")
            argv = ["--csbench", fake, "--deck", "deck.toml", "--resolutions", "12",
                    "--velocities", "600,700,900", "--range", "10:40", "--tolerance", "1",
                    "--jobs", "2", "--out", out]
            self.assertEqual(tt.main(argv), 0)
            with open(os.path.join(out, "threshold.json")) as f:
                rows = {r["velocity_m_s"]: r for r in json.load(f)["rows"]}
            for v, true in ((600.0, 20.0), (700.0, 22.0)):
                self.assertLess(rows[v]["lo_MPa"], true)
                self.assertGreaterEqual(rows[v]["hi_MPa"], true)
                self.assertLessEqual(rows[v]["hi_MPa"] - rows[v]["lo_MPa"], 1.0)
            # 900 m/s (threshold 26 MPa): 10, 15, 22.5 rebound, 33.75 bonds, the midpoint 28.125 fails.
            self.assertEqual(rows[900.0]["state"], "wider than the tolerance; run at 28.125 MPa failed: NaN in sigma_xx")
            self.assertEqual((rows[900.0]["lo_MPa"], rows[900.0]["hi_MPa"]), (22.5, 33.75))
            calls = sum(len(open(p).read().split()) for p in _logs(out))
            self.assertEqual(tt.main(argv), 0)  # restart: only the failed run is retried
            self.assertEqual(sum(len(open(p).read().split()) for p in _logs(out)), calls + 1)
            # A later invocation for one velocity keeps the other rows in threshold.json.
            argv[argv.index("--velocities") + 1] = "600"
            self.assertEqual(tt.main(argv), 0)
            with open(os.path.join(out, "threshold.json")) as f:
                self.assertEqual([r["velocity_m_s"] for r in json.load(f)["rows"]], [600.0, 700.0, 900.0])


def _logs(out):
    import glob
    return glob.glob(os.path.join(out, "r*_v*", "*MPa", "calls.log"))


class Report(unittest.TestCase):
    def test_table_windows_and_richardson(self):
        # Threshold 20 + 2000 h^2 MPa at 600 m/s (converging, order 2) and 30 MPa elsewhere.
        rows = []
        for r in (12, 16, 20):
            for v, s in ((500.0, 30.0), (600.0, 20.0 + 2000.0 / r ** 2), (700.0, 30.0)):
                rows.append({"resolution": r, "velocity_m_s": v, "lo_MPa": s - 0.5, "hi_MPa": s + 0.5,
                             "monotone": True, "state": "bracketed", "runs": []})
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "threshold.json"), "w") as f:
                json.dump({"tolerance_MPa": 1.0, "range_MPa": [10, 40], "rows": rows}, f)
            threshold_report.cmd_threshold(argparse.Namespace(dirs=[d], out=d, tractions=[28.0, 35.0], no_cohesion=[], delta_c=0.2e-6))
            with open(os.path.join(d, "threshold.md")) as f:
                text = f.read()
            self.assertTrue(os.path.exists(os.path.join(d, "threshold.png")))
        row600 = [l for l in text.splitlines() if l.startswith("| 600 |")][0].split("|")
        self.assertAlmostEqual(float(row600[-3]), 2.0, places=3)   # observed order
        self.assertAlmostEqual(float(row600[-2]), 20.0, places=1)  # extrapolated threshold
        self.assertIn("| 28 MPa | none | 600-600 | 600-600 |", text)
        self.assertIn("| 35 MPa | 500-700 | 500-700 | 500-700 |", text)


if __name__ == "__main__":
    unittest.main()
