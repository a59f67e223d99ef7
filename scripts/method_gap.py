#!/usr/bin/env python3
"""How much of the SPH-FEM difference was bookkeeping.

Compares two comparison.csv tables of the main job (csbench compare), one made
before the impact-outcome layer (each solver with its own end rule, metric
code and heat path) and one after it (cs/impact/, one definition of each),
and writes, per metric, the mean over the velocities of |SPH - FEM| / FEM in
each, without and with cohesion.

    scripts/method_gap.py OLD.csv NEW.csv > results/method_gap.md
"""
import csv
import sys

METRICS = ["COR", "flattening ratio", "crater depth [um]", "max T [K]", "max eqps",
           "contact time [ns]"]


def table(path):
    rows = {}
    with open(path, newline="") as f:
        for r in csv.DictReader(f):
            if r["status"] == "ok":
                rows[(r["method"], r["cohesion"], r["velocity [m/s]"])] = r
    return rows


def gaps(rows, cohesion, metric):
    """Per velocity |SPH - FEM| / |FEM| where both methods have an ok run."""
    out = {}
    for (method, coh, v), r in rows.items():
        if method != "sph" or coh != cohesion:
            continue
        fem = rows.get(("fem", coh, v))
        if fem is None:
            continue
        s, f = float(r[metric]), float(fem[metric])
        if f != 0.0:
            out[int(v)] = abs(s - f) / abs(f)
    return out


def main(old_path, new_path):
    old, new = table(old_path), table(new_path)
    print("# The SPH-FEM gap before and after one outcome layer\n")
    print(f"Made by `scripts/method_gap.py {old_path} {new_path}`. Per metric, the mean "
          "over the main job's velocities (500-1000 m/s, r = 12) of |SPH - FEM| / |FEM|, "
          "before (each solver measured its own way) and after (one definition in "
          "common/, cs/impact/). The change is the share of the gap that was "
          "bookkeeping (and heat path); what is left is the methods and the resolution.\n")
    for cohesion in ("off", "on"):
        print(f"\n## Cohesion {cohesion}\n")
        print("| metric | before | after | velocities (before / after) |")
        print("|---|---|---|---|")
        for m in METRICS:
            a, b = gaps(old, cohesion, m), gaps(new, cohesion, m)
            mean = lambda g: f"{100 * sum(g.values()) / len(g):.0f} %" if g else "n/a"
            print(f"| {m} | {mean(a)} | {mean(b)} | {len(a)} / {len(b)} |")


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
