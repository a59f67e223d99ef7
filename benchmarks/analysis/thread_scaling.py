"""Thread scaling of both solvers (does a second thread pay?): the seed case at 780 m/s, the
first 20 ns (contact and the jet), no frames, at resolutions 12, 20 and 40, on
1 and 2 OpenMP threads, run one after the other in this one script. Prints a
Markdown table of point-steps per second (the record's, stepping time only)
and the 2-thread speed-up.

This host's speed drifts from minute to minute and its two vCPUs sit either
about 100 or about 450 ns apart (bench_core_to_core_latency), so one pair of
runs can say 1.2x or 2.5x. Each row therefore runs --repeats pairs, 1 then 2
threads in turn, and reports the median rate of each thread count, the median
of the pairs' speed-ups and their range.

  python3 -m benchmarks.analysis.thread_scaling --csbench build/release/benchmarks/csbench [--repeats 3]
      [--out results/thread_scaling.md]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile

DECK = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "cases", "al_on_al_seed.toml")


def rate(csbench, method, res, threads, work):
    out = os.path.join(work, f"{method}_r{res}_t{threads}")
    p = subprocess.run([csbench, "run", DECK, "--method", method, "--velocity", "780",
                        "--resolution", str(res), "--threads", str(threads),
                        "--set", "simulation.end_time=20 ns", "--set", "output.frames=0",
                        "--out", out, "--json"], capture_output=True, text=True,
                       env=dict(os.environ, OMP_WAIT_POLICY="passive", OMP_NUM_THREADS=str(threads)))
    if not p.stdout.strip():
        raise SystemExit(f"{method} r={res} t={threads}: no record\n{p.stderr[-2000:]}")
    r = json.loads(p.stdout)  # 20 ns ends "unresolved": the rate is what counts
    return r["n_points"], r["n_steps"], r["point_steps_per_s"]


def latency(csbench):
    """The vCPUs' cache-line round trip [ns], where the benchmark is built beside csbench."""
    exe = os.path.join(os.path.dirname(csbench), "bench_core_to_core_latency")
    if not os.path.exists(exe):
        return None
    p = subprocess.run([exe], capture_output=True, text=True)
    words = p.stdout.split()
    return words[-2] if len(words) >= 2 and words[-1] == "ns" else None


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csbench", required=True)
    ap.add_argument("--resolutions", default="12,20,40")
    ap.add_argument("--repeats", type=int, default=3)
    ap.add_argument("--out")
    a = ap.parse_args()
    rows = ["| method | r | points | steps | 1 thread [point-steps/s] | 2 threads | speed-up "
            "(median of pairs) | range | vCPU round trip [ns] |",
            "|---|---|---|---|---|---|---|---|---|"]
    with tempfile.TemporaryDirectory() as work:
        for method in ("sph", "fem"):
            for res in map(int, a.resolutions.split(",")):
                ones, twos, lat = [], [], []
                for _ in range(a.repeats):
                    lat.append(latency(a.csbench) or "?")
                    n, steps, one = rate(a.csbench, method, res, 1, work)
                    _, _, two = rate(a.csbench, method, res, 2, work)
                    ones.append(one)
                    twos.append(two)
                ups = [t / o for o, t in zip(ones, twos)]
                rows.append(f"| {method} | {res} | {n} | {steps} | {statistics.median(ones):.3g} | "
                            f"{statistics.median(twos):.3g} | {statistics.median(ups):.2f}× | "
                            f"{min(ups):.2f}–{max(ups):.2f}× | {', '.join(lat)} |")
                print(rows[-1], flush=True)
    text = ("# Thread scaling\n\n`scripts/thread_scaling.py`: the seed case at 780 m/s, the first "
            f"20 ns, no frames; each row runs {a.repeats} pairs, 1 then 2 threads, one run at a "
            "time on the 2-core machine. Point-steps per second of the stepping loop (the record's "
            "`point_steps_per_s`: particles or elements × steps / stepping time): the median of "
            "each thread count, the median and range of the pairs' speed-ups, and the cache-line "
            "round trip between the two vCPUs before each pair (`bench_core_to_core_latency`).\n\n" +
            "\n".join(rows) + "\n")
    if a.out:
        with open(a.out + ".tmp", "w", encoding="utf-8") as f:
            f.write(text)
        os.replace(a.out + ".tmp", a.out)


if __name__ == "__main__":
    main()
