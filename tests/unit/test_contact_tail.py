"""benchmarks/analysis/contact_tail.py on a hand-made series: a contact that peaks at 20
pairs and ends with one pair lingering for two samples. Its bulk (≥ 10 % of
the peak, 2 pairs) ends at the last sample with 5 pairs, 3 ns after first
contact, with 1 pair left; any pair lasts 5 ns."""
import unittest

from benchmarks.analysis import contact_tail as ct

NS = 1e-9


class ContactTail(unittest.TestCase):
    def test_bulk_ends_before_the_lingering_pair(self):
        times = [k * NS for k in range(9)]
        t = ct.contact_tail(times, [0, 0, 2, 10, 20, 5, 1, 1, 0], 0.1)
        self.assertEqual(t["peak"], 20)
        self.assertAlmostEqual(t["any_s"], 5 * NS, delta=1e-15)
        self.assertAlmostEqual(t["bulk_s"], 3 * NS, delta=1e-15)
        self.assertEqual(t["left"], 1)

    def test_a_contact_that_ends_whole_has_no_tail(self):
        times = [k * NS for k in range(6)]
        t = ct.contact_tail(times, [0, 4, 8, 6, 0, 0], 0.1)
        self.assertAlmostEqual(t["any_s"], t["bulk_s"], delta=1e-15)
        self.assertEqual(t["left"], 0)

    def test_no_contact(self):
        self.assertIsNone(ct.contact_tail([0.0, NS], [0, 0], 0.1))


if __name__ == "__main__":
    unittest.main()
