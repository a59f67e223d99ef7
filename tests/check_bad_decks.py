#!/usr/bin/env python3
"""Runs the bad-deck corpus (tests/data/bad_decks/*.toml) through csbench.

Each deck states, in its first comment lines, what it gets wrong, the
command that must refuse it and the exact error line it must produce:

  # Bad deck: <what is wrong>.
  # command: check|run|sweep [extra arguments]
  # expect: csbench: error: {deck}:LINE:COL: KEY: message

`{deck}` stands for the deck's path; `{...}` for a number that depends on the
machine (its memory). csbench must exit non-zero, not by a signal, and the
first line of its stderr must match. run and sweep get a fresh --out folder.
"""
import argparse
import pathlib
import re
import shlex
import subprocess
import sys
import tempfile

HERE = pathlib.Path(__file__).resolve().parent
CORPUS = HERE / "data" / "bad_decks"


def header(deck):
    fields = {}
    for line in deck.read_text(encoding="utf-8").splitlines():
        if not line.startswith("#"):
            break
        key, _, value = line[1:].strip().partition(": ")
        fields[key] = value
    return fields


def pattern(expect, deck):
    parts = [re.escape(p) for p in expect.replace("{deck}", str(deck)).split("{...}")]
    return re.compile("^" + "[^ ]+".join(parts) + "$")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csbench", required=True)
    a = ap.parse_args()
    decks = sorted(CORPUS.glob("*.toml"))
    failures = []
    for deck in decks:
        h = header(deck)
        if "command" not in h or "expect" not in h:
            failures.append(f"{deck.name}: no '# command:' or '# expect:' line")
            continue
        command, *extra = shlex.split(h["command"])
        argv = [a.csbench, command, str(deck)] + extra
        with tempfile.TemporaryDirectory() as tmp:
            if command in ("run", "sweep"):
                argv += ["--out", str(pathlib.Path(tmp) / "out")]
            try:
                p = subprocess.run(argv, capture_output=True, text=True, timeout=60)
            except subprocess.TimeoutExpired:
                failures.append(f"{deck.name}: no answer in 60 s")
                continue
        err = p.stderr.strip().splitlines()
        first = err[0] if err else ""
        if p.returncode <= 0:
            failures.append(f"{deck.name}: exit status {p.returncode} (expected a refusal)")
        elif not pattern(h["expect"], deck).match(first):
            failures.append(f"{deck.name}:\n    expected {h['expect']}\n    got      "
                            f"{first.replace(str(deck), '{deck}')}")
    print(f"check_bad_decks: {len(decks) - len(failures)} of {len(decks)} decks refused as stated")
    for f in failures:
        print("  " + f)
    return 1 if failures or len(decks) < 50 else 0


if __name__ == "__main__":
    sys.exit(main())
