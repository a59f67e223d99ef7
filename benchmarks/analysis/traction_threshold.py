"""Threshold cohesive traction of deposition, sigma_c*(v), by bisection.

At a fixed traction the deposition window is the set of velocities where
sigma_c*(v) < sigma_c. When sigma_c*(v) is nearly flat in v, the window's
edges move by hundreds of m/s for a few per cent change of the bond strength,
so the window is an ill-conditioned measure of convergence; sigma_c*(v)
itself is the well-conditioned one. This driver bisects, for each resolution
and velocity, the traction between "rebounds" and "bonded" with
`csbench sweep --set cohesion.traction=...`, one run per directory
(OUT/r<R>_v<V>/<sigma>MPa), so that it restarts where it stopped (csbench
skips complete runs) and several runs go at once (--jobs, 1 thread each).

Outcomes already on disk from velocity sweeps at a known traction can seed
the brackets: --seed "20=runs/refine_20MPa_r{r}" reads every run of that
directory (the resolution is read from each record).

Usage:
  python3 -m benchmarks.analysis.traction_threshold --csbench B --deck D --resolutions 12,16,20
      --velocities 500,600,700 [--method sph|fem] [--range 10:40] [--tolerance 1.25]
      [--seed "20=runs/refine_20MPa_r{r}" ...] [--jobs 2] --out runs/threshold
The report (table, figure) is
`python3 -m benchmarks.analysis.sweep_figures threshold OUT`. Invocations
that share OUT may run one after another (threshold.json keeps the rows of
the others), not at the same time on the same (resolution, velocity): both
would bisect into the same run directory.
"""
import argparse
import concurrent.futures
import glob
import json
import os
import subprocess
import sys

# Run discovery (csbench_runs) and the bisection (derived).
from .csbench_runs import find_runs, point_dir, read_threshold, sigma_name, threshold_runs
from .derived import bracket, threshold


def outcomes_of(entries):
    """{sigma: bonded} of read_outcomes() entries {sigma: (bonded, run_dir)}."""
    return {s: b for s, (b, _) in entries.items()}


def read_outcomes(out_dir, seeds, method="sph", failures=None):
    """{(resolution, velocity): {sigma: (bonded, run_dir)}} of `method` from the
    driver's own runs and the seeds; failed runs go to `failures` (same keys,
    sigma -> status) when given."""
    table = {}

    def add(r, sigma, source):
        if not r.get("cohesion") or r.get("method") != method:
            return
        key = (int(r["resolution"]), float(r["velocity_m_s"]))
        if r.get("status") != "ok":
            if failures is not None:
                failures.setdefault(key, {})[sigma] = r.get("status", "failed")
            return
        table.setdefault(key, {})[sigma] = (bool(r["bonded"]), source)
    for sigma, run, r in threshold_runs(out_dir):
        add(r, sigma, run)
    for sigma, pattern in seeds:
        dirs = [d for d in sorted(glob.glob(pattern.replace("{r}", "*"))) if os.path.isdir(d)]
        for run, r in find_runs(dirs, on_error=lambda *_: None):
            add(r, sigma, run)
    return table


def run_point(args, resolution, velocity, sigma):
    out = point_dir(args.out, resolution, velocity, sigma)
    cmd = [args.csbench, "sweep", args.deck, "--methods", args.method, "--cohesion", "on",
           "--resolutions", str(resolution), "--velocities", f"{velocity:g}",
           "--set", f"cohesion.traction={round(sigma, 4):g} MPa", "--threads", "1", "--out", out]
    cmd += [a for s in args.set for a in ("--set", s)]
    log = os.path.join(args.out, "logs", f"r{resolution}_v{velocity:g}_{sigma_name(sigma)}.log")
    with open(log, "w") as f:
        rc = subprocess.call(cmd, stdout=f, stderr=subprocess.STDOUT)
    return resolution, velocity, sigma, rc


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csbench", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--method", default="sph", choices=["sph", "fem"])
    ap.add_argument("--resolutions", required=True, help="comma list")
    ap.add_argument("--velocities", required=True, help="comma list [m/s]")
    ap.add_argument("--range", default="10:40", help="lowest:highest traction tried [MPa]")
    ap.add_argument("--tolerance", type=float, default=1.25, help="bracket width to stop at [MPa]")
    ap.add_argument("--start", type=float, default=None,
                    help="first traction tried [MPa] (default: the range's low end)")
    ap.add_argument("--seed", action="append", default=[], help="SIGMA_MPA=DIR ({r}: any resolution)")
    ap.add_argument("--set", action="append", default=[], help="extra deck override for every run")
    ap.add_argument("--jobs", type=int, default=max(1, os.cpu_count() or 1))
    ap.add_argument("--out", required=True)
    ap.add_argument("--no-run", action="store_true",
                    help="run nothing: write threshold.json from the runs on disk")
    args = ap.parse_args(argv)
    lo_limit, hi_limit = (float(x) for x in args.range.split(":"))
    resolutions = [int(x) for x in args.resolutions.split(",")]
    velocities = [float(x) for x in args.velocities.split(",")]
    seeds = []
    for s in args.seed:
        sigma, _, pattern = s.partition("=")
        seeds.append((float(sigma), pattern))
    os.makedirs(os.path.join(args.out, "logs"), exist_ok=True)

    tried = set()
    for round_no in range(1, 1 if args.no_run else 30):
        table = read_outcomes(args.out, seeds, args.method)
        todo = []
        for r in resolutions:
            for v in velocities:
                outcomes = outcomes_of(table.get((r, v), {}))
                t = threshold(outcomes)
                if t and t[1] - t[0] <= args.tolerance:
                    continue
                nxt, state = bracket(outcomes, lo_limit, hi_limit, args.start)
                if nxt is None:
                    continue
                if (r, v, round(nxt, 4)) in tried:  # ran and failed: leave this bracket
                    continue
                tried.add((r, v, round(nxt, 4)))
                todo.append((r, v, nxt))
        if not todo:
            break
        print(f"round {round_no}: {len(todo)} runs", flush=True)
        with concurrent.futures.ThreadPoolExecutor(max_workers=args.jobs) as pool:
            futures = [pool.submit(run_point, args, r, v, s) for r, v, s in todo]
            for fut in concurrent.futures.as_completed(futures):
                r, v, s, rc = fut.result()
                print(f"  r={r} v={v:g} sigma={s:.4g} MPa: exit {rc}", flush=True)

    failures = {}
    table = read_outcomes(args.out, seeds, args.method, failures)
    rows = []
    for r in resolutions:
        for v in velocities:
            entries = table.get((r, v), {})
            outcomes = outcomes_of(entries)
            t = threshold(outcomes)
            state = "bracketed" if t else bracket(outcomes, lo_limit, hi_limit, args.start)[1]
            if t and t[1] - t[0] > args.tolerance:
                state = "wider than the tolerance"
            failed = failures.get((r, v), {})
            if failed and state != "bracketed":
                s, why = sorted(failed.items())[-1]
                state += f"; run at {s:g} MPa {why}"
            rows.append({"resolution": r, "velocity_m_s": v, "tolerance_MPa": args.tolerance,
                         "range_MPa": [lo_limit, hi_limit],
                         "lo_MPa": t[0] if t else None, "hi_MPa": t[1] if t else None,
                         "monotone": t[2] if t else None, "state": state,
                         "runs": [{"sigma_MPa": s, "bonded": b, "run": src}
                                  for s, (b, src) in sorted(entries.items())]})
    # threshold.json covers every (resolution, velocity) this directory was
    # asked for: rows of earlier invocations for other points are kept.
    path = os.path.join(args.out, "threshold.json")
    done = {(row["resolution"], row["velocity_m_s"]) for row in rows}
    if os.path.exists(path):
        rows += [row for row in read_threshold(args.out)["rows"]
                 if (row["resolution"], row["velocity_m_s"]) not in done]
    rows.sort(key=lambda row: (row["resolution"], row["velocity_m_s"]))
    with open(path + ".tmp", "w") as f:
        json.dump({"method": args.method, "sets": args.set, "rows": rows}, f, indent=2)
    os.replace(path + ".tmp", path)
    print(f"wrote {path}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
