"""How much of the SPH-FEM difference was bookkeeping and boundary.

Compares comparison.csv tables of the main job (csbench compare) made at
successive stages, and writes, per metric, the mean over the velocities of
|SPH - FEM| / FEM at each stage, without and with cohesion. The stages of
results/method_gap.md:
  - before the impact-outcome layer (each solver with its own end rule,
    metric code and heat path);
  - after it (cs/impact/, one definition of each), FEM substrate reflecting;
  - after one absorbing layer for both methods (cs/impact/absorbing_layer.hpp;
    before it, only SPH absorbed at the substrate's base and sides).

    python3 -m benchmarks.analysis.method_gap LABEL=A.csv LABEL=B.csv [...] > results/method_gap.md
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


def main(stages):
    tables = [(label, path, table(path)) for label, path in stages]
    print("# The SPH-FEM gap, stage by stage\n")
    print("Made by `scripts/method_gap.py " + " ".join(f'"{l}={p}"' for l, p, _ in tables) + "`. "
          "Per metric, the mean over the main job's velocities (500-1000 m/s, plane strain, r = 12) "
          "of |SPH - FEM| / |FEM| at each stage. Stages: "
          + "; ".join(f"**{l}** (`{p}`)" for l, p, _ in tables) + ". "
          "What a stage removes was bookkeeping, heat path or boundary; what is left is the methods "
          "and the resolution (results/agreement.md).\n")
    for cohesion in ("off", "on"):
        print(f"\n## Cohesion {cohesion}\n")
        print("| metric | " + " | ".join(l for l, _, _ in tables) + " | velocities |")
        print("|---|" + "---|" * len(tables) + "---|")
        for m in METRICS:
            g = [gaps(t, cohesion, m) for _, _, t in tables]
            mean = lambda x: f"{100 * sum(x.values()) / len(x):.0f} %" if x else "n/a"
            print(f"| {m} | " + " | ".join(mean(x) for x in g) + " | "
                  + " / ".join(str(len(x)) for x in g) + " |")


if __name__ == "__main__":
    args = sys.argv[1:]
    if len(args) < 2 or any("=" not in a for a in args):
        sys.exit(__doc__)
    main([tuple(a.split("=", 1)) for a in args])
