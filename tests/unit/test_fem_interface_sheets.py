"""benchmarks/analysis/fem_interface_sheets.py on frames written as deal.II's DataOut
writes them (tests/unit/test_fem_interpenetration.py's writer): a particle
element 0.1 µm thick lying 0.05 µm above the substrate is an interface sheet
of thickness 0.1 h, pinned when all its corners are on the particle's
boundary (a part one element thick) and not when thicker elements above and
beside it leave corners inside; elements farther from the substrate than
0.5 h are not interface elements; evening a sheet's stretch of the interface
row gives its area over its interface length, and with the row behind it
both rows' area over twice that length."""
import os
import tempfile
import unittest

import numpy as np

from benchmarks.analysis import fem_interface_sheets as fs
from tests.unit.test_fem_interpenetration import write_frame


def substrate():
    # Three 2 µm squares side by side, top at y = 0.
    return [[(x, -2), (x + 2, -2), (x + 2, 0), (x, 0)] for x in (0, 2, 4)]


def row(y0, y1, xs):
    return [[(x0, y0), (x1, y0), (x1, y1), (x0, y1)] for x0, x1 in zip(xs, xs[1:])]


class InterfaceSheets(unittest.TestCase):
    def measure(self, particle, h=1.0, evened=False):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "frame_0000.h5")
            write_frame(path, substrate() + particle, [1] * 3 + [0] * len(particle))
            return fs.measure_frame(path, h, evened=evened)

    def test_thickness_is_area_over_the_longest_edge(self):
        quads = np.array([[(0, 0), (2, 0), (2, 0.1), (0, 0.1)], [(0, 0), (1, 0), (1.5, 1), (0.5, 1)]], float)
        np.testing.assert_allclose(fs.thickness(quads), [0.1, 1.0 / np.hypot(0.5, 1.0)])

    def test_a_lone_sheet_is_pinned(self):
        m = self.measure(row(0.05, 0.15, [2, 4]))
        self.assertAlmostEqual(m["particle"][0], 0.1, places=9)
        self.assertEqual(m["particle"][1:], (1, 1))
        self.assertAlmostEqual(m["substrate"][0], 2.0, places=9)  # its top squares, 2 h thick
        self.assertEqual(m["substrate"][1:], (0, 0))

    def test_sheets_under_thicker_elements_are_not_pinned(self):
        xs = [0, 2, 4, 6]
        m = self.measure(row(0.05, 0.15, xs) + row(0.15, 1.15, xs))
        self.assertAlmostEqual(m["particle"][0], 0.1, places=9)
        self.assertEqual(m["particle"][1:], (3, 0))  # each has a top corner inside the particle

    def test_evened_rows_of_three_sheets_under_a_thick_row(self):
        # Three 2 x 0.1 sheets (interface length 2 each) under three 2 x 1 elements,
        # all within the window of the middle one: one row 0.6 / 6, two rows
        # (0.6 + 6) / 12.
        xs = [0.0, 2.0, 4.0, 6.0]
        quads = np.array(row(0.0, 0.1, xs) + row(0.1, 1.1, xs), float)
        evened = fs.evened_rows(quads, np.arange(3), np.full(3, 2.0), np.arange(3, 6), [1], h=1.0)
        np.testing.assert_allclose(evened, [(0.1, 0.55, 2.0)], rtol=1e-12)

    def test_evened_rows_in_a_frame(self):
        # The frame of test_sheets_under_thicker_elements_are_not_pinned: the end
        # sheets' outer sides (0.1 long, beside the substrate's corners) are
        # interface edges too. The end sheets' windows (3 h) hold two sheets
        # (length 2.1 + 2) and touch all three thick elements; the middle one's
        # holds all three sheets (2.1 + 2 + 2.1).
        xs = [0, 2, 4, 6]
        evened = self.measure(row(0.05, 0.15, xs) + row(0.15, 1.15, xs), evened=True)["particle"][3]
        np.testing.assert_allclose(sorted(evened), sorted([(0.4 / 4.1, 6.4 / 8.2, 2.1), (0.6 / 6.2, 6.6 / 12.4, 2.0),
                                                           (0.4 / 4.1, 6.4 / 8.2, 2.1)]), rtol=1e-9)

    def test_elements_away_from_the_other_body_are_not_interface(self):
        m = self.measure(row(0.6, 0.7, [2, 4]))  # 0.6 h above the substrate
        self.assertNotEqual(m["particle"][0], m["particle"][0])  # NaN: none
        self.assertEqual(m["particle"][1:], (0, 0))


if __name__ == "__main__":
    unittest.main()
