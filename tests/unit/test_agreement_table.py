"""benchmarks/analysis/agreement_table.py: the observed order and Richardson
estimate of a ladder built from a known f(h) = f* + C h^p, the reasons when
there is none, the crater that erosion took, and a whole table from two
synthetic ladders (SPH and FEM records written as csbench writes them)."""
import json
import os
import subprocess
import sys
import tempfile
import unittest

from benchmarks.analysis import agreement_table as at

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
# The table as its callers run it: a module of the package, from the repository root.
SCRIPT = [sys.executable, "-m", "benchmarks.analysis.agreement_table"]


def record(method, v, r, flattening, crater=5e-6, cor=0.05, tangled=0, lost=0, error=0.001):
    """A record as csbench writes it, its validity verdict with `tangled`
    points deep in the substrate and `lost` top points eroded."""
    e0 = 0.5 * 2e-11 * v * v
    return {"method": method, "velocity_m_s": v, "resolution": r, "cohesion": False, "status": "ok",
            "flattening_ratio": flattening, "crater_depth_m": crater, "penetration_depth_m": 4.5e-6,
            "contact_time_s": 40e-9, "cor": cor, "max_eqps": 1.0, "max_temperature_K": 600.0,
            "energy": {"total_error_rel": error}, "wall_s": 1.0, "n_steps": 100,
            "validity": {"initial_energy": e0, "rebound_energy": cor * cor * e0,
                         "energy_error_over_rebound": error / cor ** 2 if cor > 0 else None,
                         "interpenetration_m": 0.8e-6 if tangled else 0.0, "tangle_depth_m": 12.5e-6 / r,
                         "tangled_points": tangled, "tangled": tangled > 0,
                         "lost_top_points": lost, "crater_lost": lost > 0}}


class Convergence(unittest.TestCase):
    def test_recovers_order_and_limit(self):
        # f = 1.5 - 2 h^2 at h = 1/20, 1/30, 1/40: order 2, limit 1.5 (exact).
        pts = [(r, 1.5 - 2.0 / r ** 2) for r in (12, 20, 30, 40)]
        p, f = at.convergence(pts, "flattening_ratio")
        self.assertAlmostEqual(p, 2.0, places=6)
        self.assertAlmostEqual(f, 1.5, places=9)

    def test_reasons(self):
        self.assertEqual(at.convergence([(12, 1.0), (20, 1.2), (30, 1.1)], "cor")[1], "non-monotone")
        p, why = at.convergence([(20, 1.0), (30, 2.0), (40, 3.0)], "max_eqps")  # growing changes
        self.assertIsNone(p)
        self.assertIn("adiabatic localisation", why)
        # With heat conduction the metric has a length scale: no such reason.
        p, why = at.convergence([(20, 1.0), (30, 2.0), (40, 3.0)], "max_eqps", adiabatic=False)
        self.assertEqual(why, "the changes shrink slower than order 0.05")
        self.assertTrue(at.conducts({"provenance": {"materials": [{"thermal_conductivity": 237.0}]}}))
        self.assertFalse(at.conducts({"provenance": {"materials": [{"thermal_conductivity": 0.0}]}}))
        self.assertFalse(at.conducts(None))
        self.assertEqual(at.convergence([(12, 1.0), (20, 1.1)], "cor")[1], "fewer than three resolutions")

    def test_crater_lost_to_erosion_is_not_a_value(self):
        rec = record("fem", 900, 20, 1.3, crater=0.05e-6, lost=9)  # the record says: 9 top points eroded
        self.assertIsNone(at.value(rec, "crater_depth_m"))
        self.assertEqual(at.value(rec, "flattening_ratio"), 1.3)  # the other metrics stand
        self.assertEqual(at.value(record("fem", 900, 20, 1.3), "crater_depth_m"), 5e-6)
        self.assertIsNone(at.value(record("sph", 900, 20, 1.3, tangled=2), "flattening_ratio"))

    def test_a_record_without_a_verdict_is_refused(self):
        rec = record("fem", 900, 20, 1.3)
        del rec["validity"]
        with self.assertRaisesRegex(ValueError, "no validity verdict"):
            at.value(rec, "crater_depth_m")


class WholeTable(unittest.TestCase):
    def test_difference_at_the_finest_resolutions(self):
        with tempfile.TemporaryDirectory() as d:
            for method, rs, flat in (("sph", (12, 20, 40), (1.2, 1.3, 1.4)), ("fem", (12, 20), (1.5, 1.5))):
                for r, f in zip(rs, flat):
                    run = os.path.join(d, method, f"{method}_v700_r{r}")
                    os.makedirs(run)
                    with open(os.path.join(run, "summary.json"), "w") as out:
                        json.dump(record(method, 700.0, r, f), out)
            subprocess.run(SCRIPT + ["--ladder", f"sph={d}/sph", "--ladder", f"fem={d}/fem",
                                     "--out", d, "--name", "t"], check=True, capture_output=True, cwd=ROOT)
            with open(os.path.join(d, "t.csv")) as f:
                rows = {r.split(",")[0]: r.split(",") for r in f.read().splitlines()[1:]}
            flat = rows["flattening_ratio"]
            # SPH r = 40 against FEM r = 20: 1.4 / 1.5 - 1.
            self.assertAlmostEqual(float(flat[6]), 1.4 / 1.5 - 1.0, places=12)
            self.assertEqual(flat[-2], "misses")  # 6.7 % > 5 %
            # SPH r = 12, 20, 40 converges (differences shrink); FEM has two resolutions.
            self.assertEqual(flat[-1], "FEM not converging (fewer than three resolutions)")

    def test_tangled_fem_run_gives_way_to_the_finest_one_that_is_not(self):
        # FEM r = 40 ends with a particle node 0.8 µm inside the substrate
        # (its record: tangled): its flattening 1.9 is no measurement, and
        # SPH r = 40 is compared with FEM r = 20.
        with tempfile.TemporaryDirectory() as d:
            for method, rs, flat in (("sph", (12, 20, 40), (1.2, 1.3, 1.4)),
                                     ("fem", (12, 20, 40), (1.5, 1.5, 1.9))):
                for r, f in zip(rs, flat):
                    run = os.path.join(d, method, f"{method}_v700_r{r}")
                    os.makedirs(run)
                    tangled = 1 if (method, r) == ("fem", 40) else 0
                    with open(os.path.join(run, "summary.json"), "w") as out:
                        json.dump(record(method, 700.0, r, f, tangled=tangled), out)
            subprocess.run(SCRIPT + ["--ladder", f"sph={d}/sph", "--ladder", f"fem={d}/fem",
                                     "--out", d, "--name", "t"], check=True, capture_output=True, cwd=ROOT)
            with open(os.path.join(d, "t.csv")) as f:
                rows = {r.split(",")[0]: r.split(",") for r in f.read().splitlines()[1:]}
            self.assertEqual(rows["flattening_ratio"][4], "20")  # the FEM resolution compared
            self.assertAlmostEqual(float(rows["flattening_ratio"][6]), 1.4 / 1.5 - 1.0, places=12)
            with open(os.path.join(d, "t.md")) as f:
                self.assertIn("| 700 | 1.5 | 1.5 | tangled‡ |", f.read())


    def test_an_ensemble_label_with_a_method_takes_only_its_runs(self):
        # One ensemble directory holds both methods' members (as
        # agreement_conduction's do); "sph v" must not let the FEM member in.
        with tempfile.TemporaryDirectory() as d:
            for method, cor in (("sph", 0.052), ("fem", 0.080)):
                run = os.path.join(d, "ens", f"{method}_v703.5_r20")
                os.makedirs(run)
                with open(os.path.join(run, "summary.json"), "w") as out:
                    json.dump(record(method, 703.5, 20, 1.3, cor=cor), out)
            ladders = {"sph": {(700.0, 20): (None, record("sph", 700.0, 20, 1.3, cor=0.048))},
                       "fem": {(700.0, 20): (None, record("fem", 700.0, 20, 1.5, cor=0.060))}}
            both = at.ensemble_spreads(ladders, [f"v={d}/ens"])
            sph_only = at.ensemble_spreads(ladders, [f"sph v={d}/ens"])
            self.assertIn(("fem", 700.0, 20, "cor"), both)
            self.assertNotIn(("fem", 700.0, 20, "cor"), sph_only)
            # half the range over the mean of 0.048 and 0.052
            self.assertAlmostEqual(sph_only[("sph", 700.0, 20, "cor")], 0.002 / 0.050, places=12)

    def test_variants_only_marks_a_tangled_fem_variant_and_gives_the_error_ratio(self):
        # Ladder FEM r = 40 at 700 m/s, flattening 1.5; variant A 1.65 (+10 %),
        # COR 0.05 and energy error 0.001: 0.001 / 0.05² = 0.40; variant B ends
        # with a node 0.8 µm deep (its record: tangled): no metric, "tangled‡".
        with tempfile.TemporaryDirectory() as d:
            for sub, f in (("fem", 1.5), ("a", 1.65), ("b", 1.7)):
                run = os.path.join(d, sub, "fem_v700_r40")
                os.makedirs(run)
                with open(os.path.join(run, "summary.json"), "w") as out:
                    json.dump(record("fem", 700.0, 40, f, tangled=1 if sub == "b" else 0), out)
            subprocess.run(SCRIPT + ["--variants-only", "--ladder", f"fem={d}/fem",
                                     "--variant", f"A={d}/a", "--variant", f"B={d}/b", "--out", d, "--name", "v"],
                           check=True, capture_output=True, cwd=ROOT)
            with open(os.path.join(d, "v.md")) as f:
                text = f.read()
            self.assertIn("| A | fem | 40 | 700 | 1.65 (+10 %) |", text)
            self.assertIn("| 0.40 |", text)
            self.assertIn("| B | fem | 40 | 700 | tangled‡: 1 point deep |", text)
            self.assertFalse(os.path.exists(os.path.join(d, "v.csv")))  # the ladders' table is another file

    def test_verdict_says_why(self):
        # Flattening f = f* + C/r² at r = 12, 20, 40 in both methods (SPH 1.4,
        # FEM 1.5 in the limit): both converge, their Richardson estimates
        # differ by 1.4/1.5 − 1 = −6.7 %. The FEM's energy error 0.01 against
        # COR² = 0.0025 is 4 × the rebound energy: its COR is not resolved.
        with tempfile.TemporaryDirectory() as d:
            for method, limit in (("sph", 1.4), ("fem", 1.5)):
                for r in (12, 20, 40):
                    rec = record(method, 700.0, r, limit - 20.0 / r ** 2, cor=0.05 if method == "fem" else 0.08,
                                 error=0.01 if method == "fem" else 0.001)
                    run = os.path.join(d, method, f"{method}_v700_r{r}")
                    os.makedirs(run)
                    with open(os.path.join(run, "summary.json"), "w") as out:
                        json.dump(rec, out)
            subprocess.run(SCRIPT + ["--ladder", f"sph={d}/sph", "--ladder", f"fem={d}/fem",
                                     "--out", d, "--name", "t"], check=True, capture_output=True, cwd=ROOT)
            with open(os.path.join(d, "t.csv")) as f:
                rows = {r.split(",")[0]: r.split(",") for r in f.read().splitlines()[1:]}
            self.assertEqual(rows["flattening_ratio"][-2], "misses")
            self.assertEqual(rows["flattening_ratio"][-1], "both converge: Richardson SPH/FEM − 1 = -6.7 %")
            self.assertEqual(rows["cor"][-2], "misses")  # 0.08 / 0.05 − 1 = +60 %
            self.assertIn("FEM energy error 4.0 × COR² E0", rows["cor"][-1])

if __name__ == "__main__":
    unittest.main()
