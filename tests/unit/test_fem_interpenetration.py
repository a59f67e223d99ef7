"""benchmarks/analysis/fem_interpenetration.py on a frame written as deal.II's DataOut
writes it (one vertex per cell corner, positions in m, cell fields repeated
per vertex): a particle node pushed into the substrate by a known depth is
counted deep with that depth, one pushed by a penalty's few nanometres is
not, and a particle node moved inside its neighbour element is a fold."""
import os
import tempfile
import unittest

import h5py
import numpy as np

from benchmarks.analysis import fem_interpenetration as fi

UM = 1e-6


def write_frame(path, quads, bodies):
    """quads: corner lists in VTK (counter-clockwise) order, µm."""
    nodes, cells, body = [], [], []
    for q, b in zip(quads, bodies):
        cells.append(list(range(len(nodes), len(nodes) + 4)))
        nodes.extend(q)
        body.extend([b] * 4)
    with h5py.File(path, "w") as f:
        f["nodes"] = np.array(nodes, float) * UM
        f["cells"] = np.array(cells, np.uint32)
        f["body"] = np.array(body, float)[:, None]
        f["eroded"] = np.zeros((len(nodes), 1))


def substrate():
    # Two 2 µm squares side by side, top at y = 0: the boundary is their outline.
    return [[(0, -2), (2, -2), (2, 0), (0, 0)], [(2, -2), (4, -2), (4, 0), (2, 0)]]


class Interpenetration(unittest.TestCase):
    def measure(self, quads, bodies, threshold=0.25):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "frame_0000.h5")
            write_frame(path, quads, bodies)
            return fi.measure_frame(path, threshold)

    def test_deep_node_and_its_depth(self):
        # A particle quad whose lower-right corner is 0.8 µm into the substrate,
        # 0.8 µm from the top and 1.2 from the nearest other edge.
        particle = [[(1, 0.001), (1.9, -0.8), (2, 1), (1, 1)]]
        m = self.measure(substrate() + particle, [1, 1, 0])
        self.assertEqual(m["nodes"], 4)
        self.assertEqual(m["deep"], 1)
        self.assertAlmostEqual(m["max_depth"], 0.8, places=9)
        self.assertEqual(m["deepest_at"], (1.9, -0.8))
        self.assertEqual(m["folded"], 0)

    def test_penalty_overlap_is_not_deep(self):
        particle = [[(1, -0.005), (2, -0.005), (2, 1), (1, 1)]]  # 5 nm in, as a penalty allows
        m = self.measure(substrate() + particle, [1, 1, 0])
        self.assertEqual(m["deep"], 0)
        self.assertAlmostEqual(m["max_depth"], 0.005, places=9)

    def test_fold(self):
        # Two particle quads sharing the edge x = 2; the right one's top-right
        # corner is pulled back over the left one.
        left = [(1, 1), (2, 1), (2, 2), (1, 2)]
        right = [(2, 1), (3, 1), (1.5, 1.5), (2, 2)]
        m = self.measure(substrate() + [left, right], [1, 1, 0, 0])
        self.assertEqual(m["folded"], 1)
        self.assertEqual(m["deep"], 0)


if __name__ == "__main__":
    unittest.main()
