#!/usr/bin/env python3
"""Mutation fuzzer for case decks: `csbench check` on mutated decks.

Each case takes one of the project's decks (benchmarks/cases/*.toml), applies
one to three seeded mutations (a value replaced by a hostile one, a line
deleted, duplicated or cut, a section renamed, bytes inserted, an override
added) and runs `csbench check` on it. A case fails when csbench

  * exits by a signal (a crash),
  * runs longer than --timeout seconds (a hang), or
  * rejects the deck with a message that does not name its location: every
    rejection must be one line "csbench: error: FILE:LINE:COL: KEY: ..." or,
    for a value that came from --set, "csbench: error: FILE (--set): KEY: ...".

Usage (the ctest runs a fixed number of cases; results/README.md names the
10-minute run):
  fuzz_decks.py --csbench build/release/benchmarks/csbench --seed 1 --cases 300
  fuzz_decks.py --csbench ... --seed 1 --seconds 600 --report results/fuzz.md
Every failing input is kept under --keep (default: a temporary folder) with
the command that reproduces it.
"""
import argparse
import pathlib
import random
import re
import shutil
import subprocess
import sys
import tempfile
import time

ROOT = pathlib.Path(__file__).resolve().parents[2]

HOSTILE_VALUES = [
    "0", "-1", "-0.0", "1e300", "-1e300", "4294967300", "9223372036854775807",
    "-9223372036854775808", "nan", "inf", "-inf", "1e-320", "true", "false",
    '""', '" "', '"abc"', '"1e7 m/s"', '"25 parsec"', '"-5 um"', '"1:1e300:1"',
    '"500:400:10"', '"500:1000:0"', '"500:1000:1e-6"', "[]", "[1, 2]", '["a"]',
    "{}", "{ a = 1 }", '"../../../x"', '"/tmp/abs"', '".hidden"', '"a b"',
    '"' + "x" * 300 + '"', "1979-05-27T07:32:00Z", '"axisymmetric"', '"rectangle"',
    '"nan m/s"', '"1e400 Pa"', "0x10", "1_000", "+5", "100000", "3", "4",
]

HOSTILE_OVERRIDES = [
    "simulation.resolution=100000", "simulation.resolution=4294967300",
    "impact.velocity=1e7", "impact.velocities=\"500:1000:1e-6\"", "case.name=\"../x\"",
    "case.geometry=axisymmetric", "sph.cfl=5", "fem.cfl=-1", "sph.h_over_dx=\"abc\"",
    "output.frames=4294967297", "simulation.end_time=\"1 s\"", "cohesion.traction=\"-1 MPa\"",
    "nosuch.key=1", "case=1", "impact.gap=\"1 m\"",
]

LOCATED = re.compile(r"^csbench: error: .+(:\d+:\d+| \(--set\)): \S")


def mutate(lines, rng):
    """One random mutation of a deck's lines (a list of str, changed in place)."""
    kind = rng.choice(["value", "value", "value", "delete", "duplicate", "cut", "section",
                       "bytes", "key"])
    value_lines = [i for i, l in enumerate(lines) if "=" in l and not l.lstrip().startswith("#")]
    if kind == "value" and value_lines:
        i = rng.choice(value_lines)
        key = lines[i].split("=", 1)[0]
        lines[i] = f"{key}= {rng.choice(HOSTILE_VALUES)}"
    elif kind == "delete" and lines:
        del lines[rng.randrange(len(lines))]
    elif kind == "duplicate" and lines:
        i = rng.randrange(len(lines))
        lines.insert(rng.randrange(len(lines) + 1), lines[i])
    elif kind == "cut" and lines:
        i = rng.randrange(len(lines))
        lines[i] = lines[i][: rng.randrange(len(lines[i]) + 1)]
    elif kind == "section":
        heads = [i for i, l in enumerate(lines) if l.startswith("[")]
        if heads:
            i = rng.choice(heads)
            lines[i] = rng.choice(["[cas]", "[sph.sub]", "[[impact]]", "[fem]", "[output]", "["])
    elif kind == "bytes" and lines:
        i = rng.randrange(len(lines))
        junk = "".join(chr(rng.choice([0x00, 0x22, 0x27, 0x3d, 0x5b, 0x5d, 0x7b, 0xe9, 0x1f600,
                                       0x0a, 0x09, 0x5c])) for _ in range(rng.randint(1, 4)))
        j = rng.randrange(len(lines[i]) + 1)
        lines[i] = lines[i][:j] + junk + lines[i][j:]
    elif kind == "key" and value_lines:
        i = rng.choice(value_lines)
        key, rest = lines[i].split("=", 1)
        lines[i] = rng.choice(["velocty", "resolutoin", "x", "sph", "1", '"quoted"']) + " =" + rest


def run_case(csbench, deck, overrides, timeout):
    cmd = [str(csbench), "check", str(deck)]
    for o in overrides:
        cmd += ["--set", o]
    try:
        p = subprocess.run(cmd, capture_output=True, timeout=timeout)
    except subprocess.TimeoutExpired:
        return cmd, "hang", f"no answer within {timeout} s"
    if p.returncode < 0:
        return cmd, "crash", f"killed by signal {-p.returncode}"
    if p.returncode == 0:
        return cmd, "ok", ""
    err = p.stderr.decode("utf-8", "replace").strip().splitlines()
    if len(err) != 1:
        return cmd, "unlocated", f"{len(err)} lines on stderr: {err[:3]}"
    if not LOCATED.match(err[0]):
        return cmd, "unlocated", err[0]
    return cmd, "rejected", err[0]


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csbench", required=True)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--cases", type=int, default=0, help="stop after this many cases")
    ap.add_argument("--seconds", type=float, default=0, help="stop after this long")
    ap.add_argument("--timeout", type=float, default=20.0, help="a hang: no answer in this long")
    ap.add_argument("--keep", help="folder for failing inputs (default: a temporary one)")
    ap.add_argument("--report", help="write a Markdown summary here")
    a = ap.parse_args()
    if not a.cases and not a.seconds:
        ap.error("give --cases or --seconds")
    rng = random.Random(a.seed)
    seeds = sorted((ROOT / "benchmarks" / "cases").glob("*.toml"))
    work = pathlib.Path(tempfile.mkdtemp(prefix="csbench-fuzz-"))
    keep = pathlib.Path(a.keep) if a.keep else work / "failures"
    counts = {"ok": 0, "rejected": 0, "crash": 0, "hang": 0, "unlocated": 0}
    failures = []
    start = time.monotonic()
    n = 0
    while (not a.cases or n < a.cases) and (not a.seconds or time.monotonic() - start < a.seconds):
        n += 1
        seed = rng.choice(seeds)
        lines = seed.read_text(encoding="utf-8").splitlines()
        for _ in range(rng.randint(1, 3)):
            mutate(lines, rng)
        overrides = [rng.choice(HOSTILE_OVERRIDES)] if rng.random() < 0.2 else []
        deck = work / f"case_{n:06d}.toml"
        deck.write_text("\n".join(lines) + "\n", encoding="utf-8", errors="surrogatepass")
        cmd, verdict, detail = run_case(a.csbench, deck, overrides, a.timeout)
        counts[verdict] += 1
        if verdict in ("crash", "hang", "unlocated"):
            keep.mkdir(parents=True, exist_ok=True)
            kept = keep / deck.name
            shutil.copy(deck, kept)
            failures.append((verdict, detail, " ".join(str(c) for c in cmd[:2] + [str(kept)] + cmd[3:])))
        deck.unlink()
    elapsed = time.monotonic() - start
    bad = counts["crash"] + counts["hang"] + counts["unlocated"]
    summary = (f"fuzz_decks: seed {a.seed}, {n} cases in {elapsed:.0f} s: {counts['ok']} accepted, "
               f"{counts['rejected']} rejected with a location, {counts['crash']} crashes, "
               f"{counts['hang']} hangs, {counts['unlocated']} unlocated")
    print(summary)
    for verdict, detail, cmd in failures[:20]:
        print(f"  {verdict}: {detail}\n    {cmd}")
    if a.report:
        with open(a.report, "w", encoding="utf-8") as f:
            f.write("# Deck fuzzing\n\n")
            f.write(f"`tests/fuzz/fuzz_decks.py --seed {a.seed} --seconds {a.seconds:g}` on "
                    f"`csbench check`, mutating the decks of `benchmarks/cases/`.\n\n")
            f.write("| cases | accepted | rejected, located | crashes | hangs | unlocated | seconds |\n")
            f.write("|---|---|---|---|---|---|---|\n")
            f.write(f"| {n} | {counts['ok']} | {counts['rejected']} | {counts['crash']} | "
                    f"{counts['hang']} | {counts['unlocated']} | {elapsed:.0f} |\n")
            for verdict, detail, cmd in failures:
                f.write(f"\n- {verdict}: {detail} (`{cmd}`)\n")
    if bad and not a.keep:
        print(f"  failing inputs kept in {keep}")
    else:
        shutil.rmtree(work, ignore_errors=True)
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
