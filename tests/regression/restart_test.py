#!/usr/bin/python3
"""Kill and restart: a run killed with SIGKILL after a checkpoint
and continued from it ends bitwise as the same run left alone.

For one method, three runs of one deck:
  full     uninterrupted, without checkpoints;
  killed   with --checkpoint-every, SIGKILLed once its first checkpoint is on
           disk and it has stepped on past it (frames after the checkpoint
           are then on disk too, and must be dropped), then continued with
           `csbench run --restart DIR`;
  sweep    a one-point sweep with --checkpoint-every, SIGKILLed the same way
           and run again with the same command: it must resume the point.

Compared with the full run: summary.json field by field, except wall_s,
point_steps_per_s and provenance (JSON numbers carry 17 digits, so equal text
is equal bits); series.csv and the XDMF indices byte for byte; every dataset
and attribute of series.h5 and of the frame files (frames.h5, and FEM's
frame_NNNN.h5) bit for bit. HDF5 files are not compared as bytes: the
restarted run's frames.h5 has frames deleted and written again.

  restart_test.py --csbench BIN --deck DECK --method sph --velocity 700 --resolution 8 \
                  --cohesion on --set simulation.end_time="40 ns" --work DIR
"""
import argparse
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import time

import h5py
import numpy as np

NOT_COMPARED = {"wall_s", "point_steps_per_s", "provenance"}


def fail(msg):
    print("FAIL:", msg)
    sys.exit(1)


def run(cmd, **kw):
    p = subprocess.run(cmd, capture_output=True, text=True, **kw)
    if p.returncode != 0:
        fail(f"{' '.join(cmd)} exited {p.returncode}:\n{p.stdout}\n{p.stderr}")
    return p


def kill_after_checkpoint(cmd, staging, log, patience=3600):
    """Starts cmd (stderr into log), SIGKILLs it once staging/checkpoint.h5
    exists and the run has written another frame since; fails if it
    finished first."""
    ck = os.path.join(staging, "checkpoint.h5")
    err = open(log, "w")
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, text=True)
    t0 = time.time()
    frames_at_checkpoint = None
    while time.time() - t0 < patience:
        if proc.poll() is not None:
            fail(f"{' '.join(cmd)} ended (rc {proc.returncode}) before it could be killed after "
                 f"a checkpoint; give it a longer end time or a shorter interval\n{open(log).read()}")
        if os.path.exists(ck):
            n = count_frame_files(staging)
            if frames_at_checkpoint is None:
                frames_at_checkpoint = n
            elif n > frames_at_checkpoint:
                break
        time.sleep(0.01)
    proc.send_signal(signal.SIGKILL)
    proc.wait()
    err.close()
    if proc.returncode != -signal.SIGKILL:
        fail(f"the run was not killed (rc {proc.returncode})")
    if not os.path.exists(ck):
        fail(f"no {ck} after the kill")


def count_frame_files(d):
    try:
        with h5py.File(os.path.join(d, "frames.h5"), "r", locking=False) as f:
            return len(f.keys())
    except (OSError, KeyError):
        return 0


def same_hdf5(a, b):
    with h5py.File(a, "r", locking=False) as fa, h5py.File(b, "r", locking=False) as fb:
        names_a, names_b = [], []
        fa.visit(names_a.append)
        fb.visit(names_b.append)
        if sorted(names_a) != sorted(names_b):
            fail(f"{b}: objects {sorted(set(names_a) ^ set(names_b))[:5]} differ from {a}")
        for n in names_a + [""]:
            oa, ob = (fa[n], fb[n]) if n else (fa, fb)
            if dict(oa.attrs.items()).keys() != dict(ob.attrs.items()).keys():
                fail(f"{b}:/{n}: attributes differ")
            for k in oa.attrs:
                if np.asarray(oa.attrs[k]).tobytes() != np.asarray(ob.attrs[k]).tobytes():
                    fail(f"{b}:/{n} attribute {k}: {oa.attrs[k]} != {ob.attrs[k]}")
            if isinstance(oa, h5py.Dataset):
                x, y = oa[()], ob[()]
                if x.dtype != y.dtype or x.shape != y.shape or x.tobytes() != y.tobytes():
                    fail(f"{b}:/{n} differs from {a}")


def same_run(full, other):
    sa = json.load(open(os.path.join(full, "summary.json")))
    sb = json.load(open(os.path.join(other, "summary.json")))
    for k in sorted(set(sa) | set(sb)):
        if k in NOT_COMPARED:
            continue
        if json.dumps(sa.get(k)) != json.dumps(sb.get(k)):
            fail(f"{other}/summary.json: {k} = {sb.get(k)}, uninterrupted {sa.get(k)}")
    if sa["status"] != "ok":
        fail(f"{full}: the uninterrupted run did not end ok: {sa['status']}")
    files_a = sorted(os.listdir(full))
    files_b = sorted(os.listdir(other))
    if files_a != files_b:
        fail(f"{other}: files {files_b} differ from {files_a}")
    for f in files_a:
        pa, pb = os.path.join(full, f), os.path.join(other, f)
        if f.endswith(".h5"):
            same_hdf5(pa, pb)
        elif f != "summary.json":
            if open(pa, "rb").read() != open(pb, "rb").read():
                fail(f"{pb} differs from {pa} byte for byte")
    return sa


def report(a, s, full_wall, restart_wall, log):
    """One row: the run, the checkpoints' size and write time, where it was
    killed and resumed, and the walls."""
    ck = [re.search(r"\(([0-9.]+) MB in ([0-9.]+) s\)", line) for line in log.splitlines()
          if "checkpoint at" in line]
    ck = [(float(m.group(1)), float(m.group(2))) for m in ck if m]
    resumed = re.search(r"resuming from .* at ([0-9.]+) ns \(step (\d+)\)", log)
    if not ck or not resumed:
        fail("no checkpoint lines in the log to report")
    mb = max(c[0] for c in ck)
    write_s = sum(c[1] for c in ck) / len(ck)
    new = not os.path.exists(a.report)
    with open(a.report, "a", encoding="utf-8") as f:
        if new:
            f.write("| method | r | points | steps | uninterrupted wall [s] | checkpoint [MB] | "
                    "write [s] | checkpoints | resumed at [ns] | restart wall [s] | result |\n"
                    "|---|---|---|---|---|---|---|---|---|---|---|\n")
        f.write(f"| {a.method} | {a.resolution} | {s['n_points']} | {s['n_steps']} | {full_wall:.1f} | "
                f"{mb:.1f} | {write_s:.3f} | {len(ck)} | {float(resumed.group(1)):.1f} | "
                f"{restart_wall:.1f} | bitwise equal |\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--csbench", required=True)
    ap.add_argument("--deck", required=True)
    ap.add_argument("--method", required=True)
    ap.add_argument("--work", required=True)
    ap.add_argument("--velocity", required=True)
    ap.add_argument("--resolution", required=True)
    ap.add_argument("--cohesion", choices=["on", "off"], required=True)
    ap.add_argument("--set", action="append", default=[], help="deck override (repeatable)")
    ap.add_argument("--every", default="4 ns", help="checkpoint interval")
    ap.add_argument("--report", help="append a Markdown row of the costs to this file")
    ap.add_argument("--no-sweep", action="store_true", help="skip the sweep part")
    a = ap.parse_args()
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(a.work)
    sets = [x for kv in a.set for x in ("--set", kv)]
    base = [a.csbench, "run", a.deck, "--method", a.method, "--velocity", a.velocity,
            "--resolution", a.resolution, "--cohesion", a.cohesion, *sets]
    full = os.path.join(a.work, "full")
    killed = os.path.join(a.work, "killed")
    t0 = time.time()
    run(base + ["--out", full])
    full_wall = time.time() - t0

    log = os.path.join(a.work, "killed.log")
    kill_after_checkpoint(base + ["--checkpoint-every", a.every, "--out", killed], killed + ".partial", log)
    t0 = time.time()
    p = run([a.csbench, "run", "--restart", killed])
    restart_wall = time.time() - t0
    if "resuming from" not in p.stderr:
        fail(f"the restart did not resume from the checkpoint:\n{p.stderr}")
    s = same_run(full, killed)
    if os.path.exists(os.path.join(killed, "checkpoint.h5")):
        fail("the finished run kept its checkpoint")
    if a.report:
        report(a, s, full_wall, restart_wall, open(log).read() + p.stderr)
    if a.no_sweep:
        print(f"{a.method}: killed run continued bitwise ({s['n_steps']} steps, status {s['status']})")
        return

    # The same through a sweep: running the killed sweep again resumes its point.
    sweep = os.path.join(a.work, "sweep")
    sweep_cmd = [a.csbench, "sweep", a.deck, "--methods", a.method, "--velocities", a.velocity,
                 "--resolutions", a.resolution, "--cohesion", a.cohesion, *sets,
                 "--checkpoint-every", a.every, "--out", sweep]
    point = os.path.join(sweep, f"{a.method}_v{s['velocity_m_s']:g}_r{s['resolution']}_coh-{a.cohesion}")
    kill_after_checkpoint(sweep_cmd, point + ".partial", os.path.join(a.work, "sweep.log"))
    p = run(sweep_cmd)
    if "resuming from" not in p.stderr:
        fail(f"the sweep did not resume its killed point:\n{p.stderr}")
    same_run(full, point)
    print(f"{a.method}: killed run and killed sweep point both continued bitwise "
          f"({s['n_steps']} steps, status {s['status']})")


if __name__ == "__main__":
    main()
