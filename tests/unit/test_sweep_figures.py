"""The generalised Richardson extrapolation of benchmarks/analysis/derived.py
(sweep_figures.py's convergence step): exact on f = f* + C h^p for any
resolution ratios, and it refuses non-monotone or non-converging triples
instead of inventing a number."""
import argparse
import json
import os
import tempfile
import unittest

from benchmarks.analysis import derived, sweep_figures


class Richardson(unittest.TestCase):
    def test_recovers_order_and_limit_for_unequal_ratios(self):
        h = [1 / 12, 1 / 16, 1 / 20]  # the convergence step's resolutions (ratios 4/3, 5/4)
        for p_true, f_true in ((1.0, 650.0), (1.5, 700.0), (2.0, 900.0)):
            p, f = derived.richardson(h, [f_true + 4000.0 * x ** p_true for x in h])
            self.assertAlmostEqual(p, p_true, delta=1e-6)
            self.assertAlmostEqual(f, f_true, delta=1e-6)

    def test_order_of_the_input_does_not_matter(self):
        h = [1 / 20, 1 / 12, 1 / 16]
        p, f = derived.richardson(h, [800.0 - 3000.0 * x ** 2 for x in h])
        self.assertAlmostEqual(p, 2.0, delta=1e-6)
        self.assertAlmostEqual(f, 800.0, delta=1e-6)

    def test_refuses_non_monotone_and_non_converging(self):
        h = [1 / 12, 1 / 16, 1 / 20]
        self.assertEqual(derived.richardson(h, [784.0, 700.0, 760.0]), (None, "non-monotone"))
        # Equal steps on shrinking spacings: the differences do not shrink.
        self.assertEqual(derived.richardson(h, [784.0, 884.0, 984.0]), (None, "not converging"))


class ConvergenceTable(unittest.TestCase):
    """A resolution with two deposition windows keeps all four transitions in
    the table and gets no Richardson number (which transition continues which
    would be a guess); a clean series of three gets one."""

    def sweep(self, root, name, res, transitions):
        d = os.path.join(root, name)
        os.makedirs(d)
        recs = [{"method": "sph", "resolution": res, "cohesion": True, "status": "ok",
                 "bonded": True, "velocity_m_s": 600.0}]
        trans = [{"method": "sph", "resolution": res, "cohesion": True, "kind": k,
                  "estimate_m_s": v, "lo_m_s": v - 3.125, "hi_m_s": v + 3.125}
                 for k, v in transitions]
        with open(os.path.join(d, "sweep.json"), "w") as f:
            json.dump({"records": recs, "transitions": trans}, f)
        return d

    def test_two_windows_at_one_resolution(self):
        with tempfile.TemporaryDirectory() as root:
            dirs = [f"A={self.sweep(root, 'r12', 12, [('maximum', 784.4)])}",
                    f"A={self.sweep(root, 'r16', 16, [('critical', 534.4), ('maximum', 690.6), ('critical', 746.9), ('maximum', 884.4)])}",
                    f"A={self.sweep(root, 'r20', 20, [('critical', 540.6), ('maximum', 984.4)])}",
                    f"B={self.sweep(root, 'b12', 12, [('maximum', 800.0)])}",
                    f"B={self.sweep(root, 'b16', 16, [('maximum', 760.0)])}",
                    f"B={self.sweep(root, 'b20', 20, [('maximum', 740.0)])}"]
            args = argparse.Namespace(dirs=dirs, out=root)
            sweep_figures.cmd_convergence(args)
            with open(os.path.join(root, "convergence.md")) as f:
                text = f.read()
            self.assertTrue(os.path.exists(os.path.join(root, "convergence.png")))
        for v in ("534.4", "690.6", "746.9", "884.4"):
            self.assertIn(f"| A | sph | {'critical' if v in ('534.4', '746.9') else 'maximum'} | 16 | {v} |", text)
        self.assertIn("| A | sph | maximum | n/a: several maximum transitions at r = 16 | n/a |", text)
        # B: 800, 760, 740 at r = 12, 16, 20 converges; its limit lies below 740.
        row = [line for line in text.splitlines() if line.startswith("| B | sph | maximum | ") and "n/a" not in line]
        self.assertEqual(len(row), 4)  # three table rows and one Richardson row
        self.assertLess(float(row[-1].split("|")[5]), 740.0)


if __name__ == "__main__":
    unittest.main()
