#!/usr/bin/python3
"""scripts/sph_interpenetration.py on a hand-made frame: a substrate whose
top row of points (spacing 1 µm, half size 0.5 µm) is the surface, and
powder particles placed against it. One resting on the surface, one in the
dip of a stretched surface, one pushed 1.5 µm under it: only the last is
deep, with its depth under the surface's polyline."""
import os
import sys
import unittest

import numpy as np

HERE = os.path.dirname(__file__)
sys.path.insert(0, os.path.join(HERE, "..", "..", "scripts"))
import sph_interpenetration as si  # noqa: E402

UM = 1e-6
A = 0.5  # half size [µm]


def frame(surface_x, particles):
    """Substrate: a top row at the given x (initial x0 = 0, 1, 2, ...), y = −A,
    and a second row under it; particles: (x, y) centres [µm]."""
    n = len(surface_x)
    x0 = np.arange(n, dtype=float)
    top = np.c_[surface_x, -A * np.ones(n)]
    below = np.c_[x0, -3 * A * np.ones(n)]
    par = np.array(particles, float)
    pos = np.vstack([top, below, par])
    init = np.vstack([np.c_[x0, -A * np.ones(n)], below, par])
    body = np.r_[np.ones(2 * n), np.zeros(len(par))]
    z = np.zeros((len(pos), 1))
    return (np.hstack([pos, z]) * UM, np.hstack([init, z]) * UM, A * UM * np.ones(len(pos)), body)


class SphInterpenetration(unittest.TestCase):
    def test_resting_particle_is_outside(self):
        m = si.measure_frame(*frame(np.arange(9.0), [(4.0, A)]))  # centre a half size above the tops
        self.assertEqual(m["deep"], 0)
        self.assertEqual(m["max_depth"], 0.0)

    def test_particle_in_the_dip_of_a_stretched_surface_is_not_deep(self):
        # Surface points 4 and 5 moved 1.9 µm apart; a particle 1 µm (its
        # contact distance) from both sits 0.31 µm above their centres, so
        # 0.19 µm under the line through their tops: inside, not deep.
        xs = np.arange(9.0)
        xs[5:] += 0.9
        h = np.sqrt(1.0 - 0.95 ** 2)
        m = si.measure_frame(*frame(xs, [(4.95, -A + h)]))
        self.assertEqual(m["deep"], 0)
        self.assertAlmostEqual(m["max_depth"], A - h, places=9)

    def test_particle_through_the_surface_is_deep_with_its_depth(self):
        m = si.measure_frame(*frame(np.arange(9.0), [(4.0, A), (6.5, -1.5)]))  # 1.5 µm under the tops
        self.assertEqual(m["deep"], 1)
        self.assertAlmostEqual(m["max_depth"], 1.5, places=9)
        self.assertEqual(m["deepest_at"], (6.5, -1.5))


if __name__ == "__main__":
    unittest.main()
