"""benchmarks/analysis/crater_study.py's geometry against closed forms: the volume of
revolution of an eroded element (Pappus), the volume of a conical crater
from its surface points, the floor's depth at a radius, and the eroded gaps
in the FEM's surface that neither may bridge."""
import math
import unittest

import numpy as np

from benchmarks.analysis import crater_study as cs


class Geometry(unittest.TestCase):
    def test_ring_of_square_section_is_pappus(self):
        # A 1 × 1 square centred at x = 3: area 1, volume 2π · 3 · 1, either orientation.
        sq = np.array([(2.5, 0), (3.5, 0), (3.5, 1), (2.5, 1)], float)
        for poly in (sq, sq[::-1]):
            area, vol = cs.polygon_revolution(poly)
            self.assertAlmostEqual(area, 1.0, places=12)
            self.assertAlmostEqual(vol, 2 * math.pi * 3.0, places=12)
        # A triangle touching the axis: (0,0), (2,0), (0,3): centroid x = 2/3, area 3.
        _, vol = cs.polygon_revolution(np.array([(0, 0), (2, 0), (0, 3)], float))
        self.assertAlmostEqual(vol, 2 * math.pi * (2 / 3) * 3, places=12)

    def test_conical_crater_volume(self):
        # y = −d (1 − x/R) for x < R, 0 beyond: V = π R² d / 3. The trapezoid
        # rule of 2π x d(x) is second order: −6.25e-6 relative at spacing 0.025 R.
        R, d = 10.0, 4.0
        x = np.linspace(0, 15, 601)
        y = -d * np.clip(1 - x / R, 0, None)
        vol = cs.crater_volume(x, x, y)
        self.assertAlmostEqual(vol / (math.pi * R * R * d / 3), 1.0, delta=2e-5)

    def test_depth_at_radius_and_at_the_axis(self):
        x = np.array([0.2, 1.0, 2.0, 3.0])
        y = np.array([-5.0, -4.0, -3.0, -1.0])
        self.assertAlmostEqual(cs.depth_at(x, x, y, 1.5), 3.5, places=12)
        self.assertAlmostEqual(cs.depth_at(x, x, y, 0.0), 5.0, places=12)  # before the first point
        self.assertIsNone(cs.depth_at(x, x, y, 4.0))  # beyond the profile

    def test_eroded_gap_is_not_bridged(self):
        # Initial spacing 0.5 µm, the points from x0 = 2 to 4 eroded.
        x0_initial = np.arange(0.0, 5.75, 0.5)
        x0 = np.array([0.0, 0.5, 1.0, 1.5, 4.5, 5.0, 5.5])
        x = x0 * 1.1
        y = np.array([-3.0, -2.9, -2.8, -2.6, -0.5, 0.0, 0.1])
        self.assertEqual(cs.gaps(x0, x0_initial), {3})
        self.assertIsNone(cs.depth_at(x0, x, y, 3.0, x0_initial))  # inside the eroded span
        self.assertAlmostEqual(cs.depth_at(x0, x, y, 0.825, x0_initial), 2.85, places=12)  # x = 0.55 to 1.1
        self.assertIsNone(cs.crater_volume(x0, x, y, x0_initial))  # the crater crosses it
        # Above y = 0 a gap does not matter.
        y2 = np.array([-3.0, -2.9, -2.0, 0.0, 0.2, 0.1, 0.0])
        self.assertIsNotNone(cs.crater_volume(x0, x, y2, x0_initial))

    def test_graded_spacing_is_no_gap(self):
        # An FEM substrate mesh coarsens away from the impact: nothing missing, no gap.
        x0 = np.cumsum(np.r_[0.0, 0.42 * 1.15 ** np.arange(12)])
        self.assertEqual(cs.gaps(x0, x0.copy()), set())
        self.assertEqual(cs.gaps(x0), set())


class PeakLadder(unittest.TestCase):
    def test_estimates_compared_when_both_ladders_converge(self):
        # Peaks f = f* + C/r² on r = 20, 40, 80: the estimate is f* exactly;
        # SPH f* = 5.7, FEM f* = 6.0 → SPH/FEM − 1 = −5.0 %.
        runs, measured = [], {}
        for label, fstar, C in (("SPH", 5.7, -400.0), ("FEM", 6.0, 800.0)):
            for r in (20, 40, 80):
                run = f"{label}{r}"
                peak = fstar + C / r ** 2
                runs.append((label, run, {"velocity_m_s": 700.0, "resolution": r}))
                measured[run] = [{"crater_depth_m": 0.0}, {"crater_depth_m": peak * cs.UM},
                                 {"crater_depth_m": 0.9 * peak * cs.UM}]
        row = [l for l in cs.peak_ladder_lines(runs, measured, {}) if l.startswith("| 700")][0]
        self.assertIn("2.00, 5.700", row)
        self.assertIn("2.00, 6.000", row)
        self.assertTrue(row.endswith("| -5.0 % (estimates) |"), row)

    def test_finest_peaks_compared_when_one_does_not_converge(self):
        runs, measured = [], {}
        for label, peaks in (("SPH", {20: 5.0, 40: 5.5}), ("FEM", {20: 6.0, 40: 6.2, 80: 6.0})):
            for r, d in peaks.items():
                run = f"{label}{r}"
                runs.append((label, run, {"velocity_m_s": 500.0, "resolution": r}))
                measured[run] = [{"crater_depth_m": d * cs.UM}]
        row = [l for l in cs.peak_ladder_lines(runs, measured, {"FEM80": 3}) if l.startswith("| 500")][0]
        # FEM's r = 80 run is tangled: left out, so FEM has two rungs too.
        self.assertNotIn("80:", row)
        self.assertTrue(row.endswith(f"| {100 * (5.5 / 6.2 - 1):+.1f} % (finest peaks) |"), row)


if __name__ == "__main__":
    unittest.main()
