#!/usr/bin/env python3
"""A material defined in a deck runs in both methods, and its record alone
reruns it: benchmarks/cases/user_material_steel.toml ([materials.my_steel])
is run by each method at a coarse resolution; the record's provenance must
carry the deck's values; then the SPH run is repeated from a deck whose
[materials.my_steel] is written from that provenance, and the two records
must agree in every metric, bit for bit."""
import argparse
import json
import os
import re
import subprocess
import sys


def run(csbench, deck, method, out, resolution):
    subprocess.run([csbench, "run", deck, "--method", method, "--resolution", str(resolution),
                    "--out", out, "--force"], check=True, stdout=subprocess.DEVNULL)
    with open(os.path.join(out, "summary.json")) as f:
        return json.load(f)


def toml_value(v):
    return json.dumps(v) if isinstance(v, str) else repr(float(v))


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--csbench", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--resolution", type=int, default=8)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    failures = []
    records = {}
    for method in ("sph", "fem"):
        rec = run(a.csbench, a.deck, method, os.path.join(a.work, method), a.resolution)
        records[method] = rec
        if rec["status"] != "ok":
            failures.append(f"{method}: {rec['status']}")
        mats = {m["name"]: m for m in rec["provenance"]["materials"]}
        steel = mats.get("my_steel")
        expected = {"density": 7890.0, "shear_modulus": 81.8e9, "jc_A": 350e6, "jc_n": 0.36,
                    "damage_d1": -0.8, "eos_c0": 4569.0, "specific_heat": 452.0}
        if steel is None:
            failures.append(f"{method}: no my_steel in the provenance ({sorted(mats)})")
        else:
            for k, v in expected.items():
                if steel[k] != v:
                    failures.append(f"{method}: provenance {k} = {steel[k]}, deck {v}")
        if "aluminium-seed" not in mats:
            failures.append(f"{method}: the substrate's material is not in the provenance")
    # The same case from the record: the deck with its material table replaced
    # by the one the provenance holds.
    with open(a.deck) as f:
        text = f.read()
    steel = next(m for m in records["sph"]["provenance"]["materials"] if m["name"] == "my_steel")
    table = "[materials.my_steel]\n" + "".join(
        f"{k} = {toml_value(v)}\n" for k, v in steel.items() if k != "name")
    text = re.sub(r"\[materials\.my_steel\]\n(?:[^\[\n][^\n]*\n|\n)*", table + "\n", text)
    rerun_deck = os.path.join(a.work, "from_record.toml")
    with open(rerun_deck, "w") as f:
        f.write(text)
    again = run(a.csbench, rerun_deck, "sph", os.path.join(a.work, "sph_from_record"),
                a.resolution)
    for k in ("status", "cor", "bonded", "flattening_ratio", "crater_depth_m",
              "penetration_depth_m", "max_temperature_K", "max_eqps", "contact_time_s", "n_steps"):
        if again[k] != records["sph"][k]:
            failures.append(f"rerun from the record: {k} = {again[k]}, first run {records['sph'][k]}")
    if again["energy"] != records["sph"]["energy"]:
        failures.append("rerun from the record: the energy ledger differs")
    for m in ("sph", "fem"):
        print(f"{m}: {records[m]['status']}, COR {records[m]['cor']:.4f}, "
              f"{len(records[m]['provenance']['materials'])} materials in the provenance")
    print(f"sph from the record: COR {again['cor']:.4f}")
    for f in failures:
        print("FAIL:", f)
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main())
