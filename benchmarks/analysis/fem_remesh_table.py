"""The FEM remesh study's table (studies/fem_remesh/run_study.sh): one row per
variant, velocity and resolution, from each run's record (summary.json) and
the last row of its series (series.csv: the eroded and remap sinks).

    /usr/bin/python3 -m benchmarks.analysis.fem_remesh_table runs/studies/fem_remesh > studies/fem_remesh/results.md
"""
import csv
import json
import os
import re
import sys


def last_series_row(run):
    path = os.path.join(run, "series.csv")
    if not os.path.exists(path):
        return {}
    with open(path) as f:
        rows = [r for r in csv.reader(f) if r and not r[0].startswith("#")]
    if len(rows) < 2:
        return {}
    return {k: float(v) for k, v in zip(rows[0], rows[-1])}


def fmt(x, scale=1.0, digits=3):
    return "–" if x is None else f"{x * scale:.{digits}f}"


def main(root):
    print("| variant | v [m/s] | r | status | steps | wall [s] | flattening | crater [µm] | contact [ns] "
          "| COR | energy error [% E0] | eroded [% E0] | remap [% E0] | remeshes (particle, substrate) "
          "| remeshing [% of wall] |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    for variant in ("erosion", "remesh"):
        runs = []
        for d in sorted(os.listdir(os.path.join(root, variant))) if os.path.isdir(os.path.join(root, variant)) else []:
            m = re.fullmatch(r"fem_v(\d+)_r(\d+)_coh-off", d)
            if m:
                runs.append((int(m.group(1)), int(m.group(2)), os.path.join(root, variant, d)))
        for v, r, run in sorted(runs):
            try:
                rec = json.load(open(os.path.join(run, "summary.json")))
            except (OSError, ValueError):
                continue
            ok = rec["status"] == "ok"
            s = last_series_row(run)
            e0 = (rec.get("validity") or {}).get("initial_energy") or 0.0
            share = lambda k: (100.0 * s[k] / e0) if (e0 and k in s) else None  # noqa: E731
            val = rec.get("validity") or {}
            flags = [k.replace("_", " ") for k in ("tangled", "crater_lost") if val.get(k)]
            status = ("ok" + (f" ({', '.join(flags)})" if flags else "")) if ok else rec["status"].replace("|", "/")
            try:
                rm = json.load(open(os.path.join(run, "remesh.json")))
                counts = f"{rm['remeshes']['particle']}, {rm['remeshes']['substrate']}"
                cost = fmt(100.0 * rm["wall_s"] / rec["wall_s"], 1.0, 1) if rec["wall_s"] > 0 else "–"
            except (OSError, ValueError, KeyError):
                counts, cost = "–", "–"
            print(f"| {variant} | {v} | {r} | {status} | {rec['n_steps']} | {rec['wall_s']:.1f} "
                  f"| {fmt(rec.get('flattening_ratio') if ok else None)} "
                  f"| {fmt(rec.get('crater_depth_m') if ok else None, 1e6)} "
                  f"| {fmt(rec.get('contact_time_s') if ok else None, 1e9, 1)} "
                  f"| {fmt(rec.get('cor') if ok else None, 1.0, 4)} "
                  f"| {fmt(rec['energy']['total_error_rel'] if ok else None, 100.0, 2)} "
                  f"| {fmt(share('eroded'), 1.0, 2)} | {fmt(share('remap'), 1.0, 2)} | {counts} | {cost} |")


if __name__ == "__main__":
    main(sys.argv[1])
