#!/usr/bin/python3
"""Mutation fuzzer for what csbench reads back: checkpoints and result records.

Baseline: a small SPH run of the seed deck with checkpoints, SIGKILLed once
its first checkpoint is on disk, leaves BASE.partial/checkpoint.h5; a copy of
it continued with `csbench run --restart` gives the reference summary.json.

Each trial then takes one of two forms.

  checkpoint  a copy of the pristine BASE.partial whose checkpoint.h5 is
              mutated (1, 8 or 64 flipped bits anywhere in the file, or one
              dataset edited with h5py: an element set to an extreme, int32
              retyped to int64 or back, the array cut or grown, the dataset
              deleted; its attributes, the "sha256" checksum included, stay
              as they were), continued with `csbench run --restart COPY`.
  record      a copy of a two-point sweep (650 and 700 m/s, made once) whose
              700 m/s summary.json is mutated (flipped bits, a field set to a
              hostile value, a key deleted), read by `csbench compare` and by
              the same `csbench sweep` run again into it.

Outcomes: `refused` (non-zero exit, last stderr line "csbench: error: ..."),
`identical` (exit 0, the record equal to the reference but for wall_s,
point_steps_per_s and provenance), `ok` (a record command that exits 0), and
the failures: DIFFERENT (exit 0 with another result), CRASH (a signal, an
exit >= 128 or a sanitizer report), HANG (past the timeout), LOST (a refused
restart that took the checkpoint with it), MUTE (non-zero exit without the
error line), FSERROR (a sweep that stops on a filesystem error) and ESCAPE (a
sweep that wrote outside its directory). One tally line per outcome; the exit
status is 1 when there is any failure. Every failing input is kept under
WORK/failures with its description.

  fuzz_records.py --csbench build/release/benchmarks/csbench --seconds 180
  fuzz_records.py --csbench build/asan/benchmarks/csbench --seconds 600 --seed 2
(--seconds bounds the trials, not the baseline; --trials N stops after N.)
Under ASan give it the sanitizer options of scripts/sanitize.sh, which runs it
(allocator_may_return_null=1 among them: HDF5 mallocs sizes read from a
damaged file and handles the NULL).
"""
import argparse
import collections
import json
import os
import pathlib
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import warnings

import h5py
import numpy as np

ROOT = pathlib.Path(__file__).resolve().parents[2]
DECK = str(ROOT / "benchmarks/cases/al_on_al_seed.toml")
SETS = ["--set", "simulation.resolution=12", "--set", "substrate.width=75 um",
        "--set", "substrate.depth=50 um", "--set", "output.frames=2",
        "--set", "simulation.settle_time=0"]
POINT = "sph_v700_r12_coh-off"          # the sweep's name for its 700 m/s run
NOT_COMPARED = {"wall_s", "point_steps_per_s", "provenance"}
FAILURES = ("DIFFERENT", "CRASH", "HANG", "LOST", "MUTE", "FSERROR", "ESCAPE")
SANITIZER = re.compile(r"ERROR: \w+Sanitizer|runtime error:")
EXTREMES = [0, -1, -7, 1e9, 2**31 - 1, float("nan"), 1e300]
ENV = dict(os.environ, OMP_NUM_THREADS="1")


def csbench(a, *args, timeout):
    """Runs csbench; returns (exit status or None after a timeout, stderr)."""
    try:
        p = subprocess.run([a.csbench, *args], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                           timeout=timeout, env=ENV)
    except subprocess.TimeoutExpired:
        return None, ""
    return p.returncode, p.stderr.decode(errors="replace")


def outcome(rc, err):
    """Classifies an exit; "ran" where csbench exited 0."""
    if rc is None:
        return "HANG"
    if rc < 0 or rc >= 128 or SANITIZER.search(err):
        return "CRASH"
    if rc == 0:
        return "ran"
    lines = err.strip().splitlines()
    return "refused" if lines and lines[-1].startswith("csbench: error:") else "MUTE"


def record(run_dir):
    s = json.load(open(os.path.join(run_dir, "summary.json"), encoding="utf-8"))
    return {k: v for k, v in s.items() if k not in NOT_COMPARED}


def make_baseline(a):
    """BASE.partial as a kill leaves it (kept as pristine), and the reference
    run continued from a copy of it."""
    base = os.path.join(a.work, "base")
    ck = base + ".partial/checkpoint.h5"
    cmd = [a.csbench, "run", DECK, "--method", "sph", "--velocity", "700", "--threads", "1",
           "--checkpoint-every", "10 ns", "--out", base, *SETS]
    proc = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=ENV)
    while proc.poll() is None and not os.path.exists(ck):
        time.sleep(0.005)
    proc.send_signal(signal.SIGKILL)
    err = proc.communicate()[1].decode(errors="replace")
    if proc.returncode != -signal.SIGKILL or not os.path.exists(ck):
        sys.exit(f"the baseline run was not killed after a checkpoint (rc {proc.returncode}):\n{err}")
    pristine = os.path.join(a.work, "pristine.partial")
    shutil.copytree(base + ".partial", pristine)
    ref = os.path.join(a.work, "ref")
    shutil.copytree(pristine, ref + ".partial")
    t0 = time.time()
    rc, err = csbench(a, "run", "--restart", ref, "--threads", "1", timeout=3600)
    if rc != 0 or "resuming from" not in err:
        sys.exit(f"the reference restart failed (rc {rc}):\n{err}")
    return pristine, ref, time.time() - t0


def flip_bits(rng, path):
    data = bytearray(open(path, "rb").read())
    n = rng.choice([1, 8, 64])
    bits = sorted(rng.randrange(len(data) * 8) for _ in range(n))
    for b in bits:
        data[b // 8] ^= 1 << (b % 8)
    open(path, "wb").write(data)
    return f"{n} bit(s) flipped at bit offsets {bits[:8]}{' ...' if n > 8 else ''}"


def edit_dataset(rng, path):
    """One dataset edited, its attributes (checksum included) left as they were."""
    with h5py.File(path, "r+") as f:
        names = []
        f.visititems(lambda n, o: names.append(n) if isinstance(o, h5py.Dataset) else None)
        name = rng.choice(sorted(names))
        ds = f[name]
        data = ds[()]
        ops = ["element"] * 3 + ["cut", "grow", "delete"]
        if data.dtype in (np.int32, np.int64):
            ops.append("retype")
        op = rng.choice(ops)
        if op == "element" and data.size:
            i, v = rng.randrange(data.size), rng.choice(EXTREMES)
            with warnings.catch_warnings(), np.errstate(all="ignore"):
                warnings.simplefilter("ignore")
                data.flat[i] = np.array(v).astype(data.dtype)
            ds[...] = data
            return f"{name}: element {i} set to {v!r}"
        attrs = [(k, ds.attrs[k], ds.attrs.get_id(k).dtype) for k in ds.attrs]
        del f[name]
        if op == "delete":
            return f"{name}: deleted"
        if op == "retype":
            data = data.astype(np.int64 if data.dtype == np.int32 else np.int32)
            what = f"retyped to {data.dtype}"
        elif op == "grow" or not data.size:
            data = np.concatenate([data.ravel(), np.zeros(1, data.dtype)])
            what = f"grown to {data.size} elements"
        else:
            data = data.ravel()[: rng.randrange(data.size)]
            what = f"cut to {data.size} elements"
        new = f.create_dataset(name, data=data)
        for k, v, dtype in attrs:
            new.attrs.create(k, v, dtype=dtype)
        return f"{name}: {what}"


def checkpoint_trial(a, rng, pristine, ref):
    copy = os.path.join(a.work, "trial")
    for d in (copy, copy + ".partial"):
        shutil.rmtree(d, ignore_errors=True)
    shutil.copytree(pristine, copy + ".partial")
    ck = copy + ".partial/checkpoint.h5"
    what = (flip_bits if rng.random() < 0.5 else edit_dataset)(rng, ck)
    shutil.copy(ck, os.path.join(a.work, "input.h5"))
    rc, err = csbench(a, "run", "--restart", copy, "--threads", "1", timeout=a.timeout)
    got = outcome(rc, err)
    if got == "refused" and not os.path.exists(ck):
        got = "LOST"
    if got == "ran":
        got = "identical" if record(copy) == ref else "DIFFERENT"
    return [("checkpoint", got, err)], what, os.path.join(a.work, "input.h5")


def mutate_record(rng, text):
    if rng.random() < 0.3:
        data = bytearray(text.encode())
        n = rng.choice([1, 8])
        for _ in range(n):
            b = rng.randrange(len(data) * 8)
            data[b // 8] ^= 1 << (b % 8)
        return f"{n} bit(s) flipped", bytes(data)
    rec = json.loads(text)
    key, value = rng.choice([
        ("resolution", 8.9), ("resolution", 1e10), ("resolution", -3), ("n_steps", 2**64),
        ("deck_sha256", "x/y"), ("deck_sha256", "../../escaped"), ("deck_sha256", "A" * 64),
        ("status", "ok|x\ny"), ("method", "zzz"), ("case", "../x"), ("case", "a|b"),
        ("velocity_m_s", float("nan")), ("delete", None)])
    if key == "delete":
        key = rng.choice(sorted(rec))
        del rec[key]
        return f"key {key} deleted", json.dumps(rec, indent=2).encode()
    (rec["provenance"] if key == "deck_sha256" else rec)[key] = value
    return f"{key} = {value!r}", json.dumps(rec, indent=2).encode()


def make_sweep(a):
    """A sweep directory of two points, 650 and 700 m/s, to hold mutated records."""
    sweep = os.path.join(a.work, "sweep")
    rc, err = csbench(a, *sweep_args(sweep), timeout=3600)
    if rc != 0:
        sys.exit(f"the baseline sweep failed (rc {rc}):\n{err}")
    return sweep


def sweep_args(out):
    return ["sweep", DECK, "--methods", "sph", "--velocities", "650,700", "--threads", "1",
            "--out", out, *SETS]


def record_trial(a, rng, template):
    """compare, then the same sweep again, over a copy of the sweep whose
    700 m/s record is mutated (beside the valid 650 m/s one); one (command,
    outcome, stderr) for each."""
    top = os.path.join(a.work, "rec")
    shutil.rmtree(top, ignore_errors=True)
    sweep = os.path.join(top, "sweep")
    shutil.copytree(template, sweep)
    bad = os.path.join(sweep, POINT, "summary.json")
    what, data = mutate_record(rng, open(bad, encoding="utf-8").read())
    open(bad, "wb").write(data)
    shutil.copy(bad, os.path.join(a.work, "input.json"))
    rc, err = csbench(a, "compare", sweep, "--out", os.path.join(top, "cmp"), "--no-plots",
                      timeout=a.timeout)
    results = [("compare", outcome(rc, err), err)]
    rc, err = csbench(a, *sweep_args(sweep), timeout=a.timeout)
    got = outcome(rc, err)
    if "filesystem error" in err:
        got = "FSERROR"
    elif set(os.listdir(top)) - {"sweep", ".sweep.lock", "cmp"}:  # the lock is the sweep's own
        got = "ESCAPE"
    results.append(("sweep", got, err))
    results = [(form, "ok" if got == "ran" else got, err) for form, got, err in results]
    return results, what, os.path.join(a.work, "input.json")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--csbench", default=str(ROOT / "build/release/benchmarks/csbench"))
    ap.add_argument("--work", help="scratch folder, emptied first (default: a temporary one, removed if all pass)")
    ap.add_argument("--seconds", type=float, default=180, help="time for the trials")
    ap.add_argument("--trials", type=int, help="stop after this many trials")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--timeout", type=float, default=60,
                    help="per command [s]; at least 5x the reference restart")
    ap.add_argument("--record-share", type=float, default=0.15, help="share of record trials")
    ap.add_argument("--verbose", action="store_true", help="a line for every trial")
    a = ap.parse_args()
    a.csbench = os.path.abspath(a.csbench)
    temporary = a.work is None
    a.work = os.path.abspath(a.work or tempfile.mkdtemp(prefix="fuzz_records."))
    shutil.rmtree(a.work, ignore_errors=True)
    os.makedirs(os.path.join(a.work, "failures"))

    pristine, ref_dir, ref_wall = make_baseline(a)
    ref = record(ref_dir)
    template = make_sweep(a)
    a.timeout = max(a.timeout, 5 * ref_wall)
    rng = random.Random(a.seed)
    tally = collections.Counter()
    failures = []
    t0 = time.time()
    n = 0
    while time.time() - t0 < a.seconds and (a.trials is None or n < a.trials):
        n += 1
        if rng.random() < a.record_share:
            results, what, kept = record_trial(a, rng, template)
        else:
            results, what, kept = checkpoint_trial(a, rng, pristine, ref)
        for form, got, err in results:
            tally[form, got] += 1
            last = (err.strip().splitlines() or [""])[-1]
            if a.verbose:
                print(f"trial {n} {form} {got}: {what}\n    {last}", flush=True)
            if got in FAILURES:
                keep = os.path.join(a.work, "failures", f"trial{n}{os.path.splitext(kept)[1]}")
                shutil.copy(kept, keep)
                tail = "\n    ".join(err.strip().splitlines()[-6:])
                failures.append(f"trial {n} {form} {got}: {what}\n  input: {keep}\n"
                                f"  stderr:\n    {tail}")
                open(keep + ".txt", "w").write(failures[-1] + "\n")

    for f in failures:
        print(f)
    for (form, got), count in sorted(tally.items()):
        print(f"{form:10} {got:10} {count}")
    print(f"{n} trials in {time.time() - t0:.0f} s (seed {a.seed}, timeout {a.timeout:.0f} s, "
          f"{a.csbench}; reference restart {ref_wall:.1f} s)")
    if failures:
        print(f"FAIL: {len(failures)} failing trial(s), inputs under {a.work}/failures")
        sys.exit(1)
    if temporary:
        shutil.rmtree(a.work)


if __name__ == "__main__":
    main()
