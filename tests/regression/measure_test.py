#!/usr/bin/python3
"""`csbench measure` (benchmarks/csbench/cmd_measure.cpp): the outcome layer's
metrics at every frame of a run.

For one method, a short coarse impact with frames, then `csbench measure` of
its run directory:
  - one CSV row per frame, at the frames' times, in order;
  - the first frame is the undeformed state: flattening 1 to within one
    spacing over the diameter (an SPH lattice disc's staircase edge: 1/r),
    crater depth 0, penetration 0 (the particle starts a gap above the
    substrate);
  - the last row is the run's record: its frame is the end state, and both
    go through the one measure_impact, so every metric agrees to the CSV's
    12 digits (1e-11 relative);
  - a deck of the other geometry (axisymmetric for this plane-strain run)
    fails with one line naming case.geometry;
  - a directory without frames.h5 fails with one line naming it.

  measure_test.py --csbench BIN --deck DECK --method sph --work DIR [--set k=v ...]
"""
import argparse
import csv
import io
import json
import os
import shutil
import subprocess
import sys

import h5py

RESOLUTION = 8
METRICS = {  # CSV column → record key
    "flattening_ratio": "flattening_ratio",
    "foot_radius_m": "foot_radius_m",
    "final_length_m": "final_length_m",
    "crater_depth_m": "crater_depth_m",
    "penetration_depth_m": "penetration_depth_m",
    "max_temperature_K": "max_temperature_K",
    "max_eqps": "max_eqps",
}


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csbench", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--method", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--set", action="append", default=[])
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    run_dir = os.path.join(a.work, "run")
    sets = [x for s in a.set for x in ("--set", s)]
    p = subprocess.run([a.csbench, "run", a.deck, "--method", a.method, "--velocity", "700",
                        "--resolution", str(RESOLUTION), "--cohesion", "off", "--threads", "1", "--out", run_dir] + sets,
                       capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"run exited {p.returncode}: {p.stderr}")
    with open(os.path.join(run_dir, "summary.json")) as f:
        rec = json.load(f)
    with h5py.File(os.path.join(run_dir, "frames.h5"), "r") as f:
        times = [float(f[g].attrs["time"]) for g in sorted(g for g in f if g.startswith("frame_"))]

    p = subprocess.run([a.csbench, "measure", run_dir, a.deck] + sets, capture_output=True, text=True)
    if p.returncode != 0:
        fail(f"measure exited {p.returncode}: {p.stderr}")
    rows = list(csv.DictReader(io.StringIO(p.stdout)))
    if len(rows) != len(times) or len(rows) < 3:
        fail(f"{len(rows)} rows for {len(times)} frames")
    for row, t in zip(rows, times):
        if abs(float(row["time_s"]) - t) > 1e-8 * max(t, 1e-9):
            fail(f"row time {row['time_s']} against frame time {t}")
    first = rows[0]
    if abs(float(first["flattening_ratio"]) - 1.0) > 1.0 / RESOLUTION or float(first["crater_depth_m"]) != 0.0 \
            or float(first["penetration_depth_m"]) != 0.0:
        fail(f"first frame not the undeformed state: {first}")
    last = rows[-1]
    for col, key in METRICS.items():
        got, want = float(last[col]), float(rec[key])
        if abs(got - want) > 1e-11 * max(abs(want), 1e-300):
            fail(f"last frame {col} = {got!r}, record {key} = {want!r}")
    if float(last["crater_depth_m"]) <= 0.0:
        fail("no crater at the end of a 700 m/s impact")

    other = [x for x in sets]
    other += ["--set", "case.geometry=axisymmetric"]  # the run is plane strain (the seed deck)
    p = subprocess.run([a.csbench, "measure", run_dir, a.deck] + other, capture_output=True, text=True)
    if p.returncode == 0 or "case.geometry" not in p.stderr or len(p.stderr.strip().splitlines()) != 1:
        fail(f"another geometry than the run's: exit {p.returncode}, stderr {p.stderr!r}")

    missing = os.path.join(a.work, "no_such_run")
    p = subprocess.run([a.csbench, "measure", missing, a.deck], capture_output=True, text=True)
    if p.returncode == 0 or missing not in p.stderr or len(p.stderr.strip().splitlines()) != 1:
        fail(f"a run without frames: exit {p.returncode}, stderr {p.stderr!r}")
    print(f"ok: {a.method}, {len(rows)} frames, end crater {1e6 * float(last['crater_depth_m']):.3f} µm "
          f"= the record's")


if __name__ == "__main__":
    main()
