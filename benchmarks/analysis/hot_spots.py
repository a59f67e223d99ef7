"""Where the hottest material points are at the end of each run (the
agreement study: why max T differs between the methods).

The record's max T is the maximum over all material points of both bodies
(the outcome layer, cs/impact/impact_metrics.hpp): one point decides it. This
reads the last point frame of each run (frames.h5, the points the outcome
layer measured: SPH particles, FEM live nodes, whose temperature is the
maximum over their live Gauss points) and writes, per body, the hottest
point's temperature, where it is and where it started, its εp, and how many
points are above a threshold, so that a reader sees whether a maximum is a
body's bulk or a few points at the jet.

Usage: python3 -m benchmarks.analysis.hot_spots --runs DIR [DIR ...] [--above 600] --out FILE.md [--title T]
Each DIR is a sweep directory (its run directories are read) or a run directory.
"""
import argparse
import json
import os

import h5py
import numpy as np

BODIES = ("particle", "substrate")


def run_dirs(paths):
    for p in paths:
        if os.path.exists(os.path.join(p, "summary.json")):
            yield p
            continue
        for name in sorted(os.listdir(p)):
            d = os.path.join(p, name)
            if os.path.exists(os.path.join(d, "summary.json")) and os.path.exists(
                    os.path.join(d, "frames.h5")):
                yield d


def hot_spots(run, above):
    with open(os.path.join(run, "summary.json"), encoding="utf-8") as f:
        rec = json.load(f)
    with h5py.File(os.path.join(run, "frames.h5"), "r") as h5:
        frame = h5[sorted(h5.keys())[-1]]
        T = frame["temperature"][:]
        body = frame["body"][:]
        x = frame["position"][:]
        x0 = frame["initial_position"][:]
        eqps = frame["eqps"][:]
    rows = []
    for b, name in enumerate(BODIES):
        idx = np.where(body == b)[0]
        if idx.size == 0:
            continue
        i = idx[np.argmax(T[idx])]
        rows.append({
            "body": name, "points": int(idx.size), "T": float(T[i]),
            "at": (x[i, 0] * 1e6, x[i, 1] * 1e6), "from": (x0[i, 0] * 1e6, x0[i, 1] * 1e6),
            "eqps": float(eqps[i]), "above": int((T[idx] > above).sum()),
        })
    return rec, rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--above", type=float, default=600.0, help="threshold temperature [K]")
    ap.add_argument("--title", default="the hottest points")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    records = []
    for d in run_dirs(a.runs):
        rec, rows = hot_spots(d, a.above)
        if rec.get("status") != "ok":
            continue
        k = max(m.get("thermal_conductivity", 0.0) for m in rec["provenance"]["materials"])
        records.append((rec["velocity_m_s"], rec["method"], k > 0.0, rec["resolution"], rows))
    records.sort(key=lambda r: r[:4])
    lines = [f"# Hot spots: {a.title}", "",
             f"`scripts/hot_spots.py --runs {' '.join(a.runs)} --above {a.above:g}`. "
             "The last point frame of each run: per body the hottest material point (SPH "
             "particle; FEM node, the maximum over its live Gauss points), where it is now "
             "and where it started (x = r, y = z, µm; the substrate's top was y = 0), its εp, "
             f"and the number of the body's points above {a.above:g} K.", "",
             "| v [m/s] | method | conduction | r | body | points | max T [K] | at (x, y) | "
             f"from (x, y) | εp there | points > {a.above:g} K |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for v, method, conducting, r, rows in records:
        for row in rows:
            lines.append(
                f"| {v:g} | {method} | {'on' if conducting else 'off'} | {r} | {row['body']} | {row['points']} | {row['T']:.0f} | "
                f"({row['at'][0]:.1f}, {row['at'][1]:.1f}) | ({row['from'][0]:.1f}, "
                f"{row['from'][1]:.1f}) | {row['eqps']:.2f} | {row['above']} |")
    with open(a.out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")
    print(f"hot_spots: {len(records)} runs -> {a.out}")


if __name__ == "__main__":
    main()
