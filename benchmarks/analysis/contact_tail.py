"""How much of a run's contact time is a tail of a few pairs (the agreement
study).

The record's contact time runs from the first to the last step with any
contact pair in compression (docs/design.md, "Monitor"): one pair that lingers
at the jet's lip after the particle has left sets it. This reads each run's
series (`contact_pairs`: SPH particle pairs or FEM node-segment pairs in
compression) and gives, beside the record's contact time, the time from first
contact to the last sample with at least FRACTION of the run's peak pair
count (the bulk of the interface) and how many pairs were left then. A
diagnostic, not a metric of the record.

Usage: python3 -m benchmarks.analysis.contact_tail --runs DIR [DIR ...] --out FILE.md [--fraction 0.1] [--title T]
Each DIR is a sweep directory (its run directories are read) or a run directory.
"""
import argparse
import os

from . import csbench_runs


def contact_tail(times, pairs, fraction):
    """{peak, any_s, bulk_s, left}: the peak pair count, the time from the
    first sample with a pair to the last with any, and to the last with at
    least fraction × peak, and the pairs in compression at the sample after
    that (0 where the bulk ends the contact)."""
    touching = [i for i, n in enumerate(pairs) if n > 0]
    if not touching:
        return None
    peak = max(pairs)
    first, last_any = touching[0], touching[-1]
    last_bulk = max(i for i, n in enumerate(pairs) if n >= fraction * peak)
    left = pairs[last_bulk + 1] if last_bulk + 1 < len(pairs) else 0
    return {"peak": peak, "any_s": times[last_any] - times[first],
            "bulk_s": times[last_bulk] - times[first], "left": left}


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--fraction", type=float, default=0.1)
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    pct = f"{100 * a.fraction:g} %"
    lines = [f"# Contact-time tails{': ' + a.title if a.title else ''}", "",
             f"`scripts/contact_tail.py` over each run's series. Record: the record's contact time (first to "
             f"last step with a pair in compression). Bulk: first contact to the last series sample with at "
             f"least {pct} of the run's peak pair count; left: the pairs still in compression at the next "
             "sample. Tail: record − bulk.", "",
             "| run | method | v [m/s] | r | peak pairs | record [ns] | bulk [ns] | tail [ns] | left |",
             "|---|---|---|---|---|---|---|---|---|"]
    for run, rec in csbench_runs.find_runs(a.runs):
        if rec.get("status") != "ok":
            continue
        series = csbench_runs.read_series(run)
        t = contact_tail(list(series["time"]), [int(n) for n in series["contact_pairs"]], a.fraction)
        if t is None:
            continue
        name = "/".join(os.path.normpath(run).split(os.sep)[-3:])  # set/sweep/run
        lines.append(f"| {name} | {rec['method']} | {rec['velocity_m_s']:.0f} | {rec['resolution']} | "
                     f"{t['peak']} | {1e9 * rec['contact_time_s']:.1f} | {1e9 * t['bulk_s']:.1f} | "
                     f"{1e9 * (rec['contact_time_s'] - t['bulk_s']):.1f} | {t['left']} |")
    with open(a.out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
