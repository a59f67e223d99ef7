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

`check` and `run` refuse through one code path, so each deck `check` refuses
is also given to `run` (with the method its key names, --method fem for a
[fem] key, else sph), which must refuse it with the same line.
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


def refusal(argv, tmp):
    """(exit status, first stderr line) of argv, or (None, why) when it hangs."""
    try:
        p = subprocess.run(argv, capture_output=True, text=True, timeout=60, cwd=tmp)
    except subprocess.TimeoutExpired:
        return None, "no answer in 60 s"
    err = p.stderr.strip().splitlines()
    return p.returncode, err[0] if err else ""


def mirror_of(command, extra, expect):
    """The `run` that must refuse what `check` refused, or None."""
    if command != "check" or any(e.startswith("--methods") for e in extra):
        return None
    parts = expect.split(": ")  # csbench, error, {deck}:LINE:COL, KEY, message
    key = parts[3] if len(parts) > 4 else ""
    return ["run", "--method", "fem" if key.startswith("fem.") else "sph"] + extra


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--csbench", required=True)
    a = ap.parse_args()
    a.csbench = str(pathlib.Path(a.csbench).resolve())  # the commands run in a scratch folder
    decks = sorted(CORPUS.glob("*.toml"))
    failures = []
    for deck in decks:
        h = header(deck)
        if "command" not in h or "expect" not in h:
            failures.append(f"{deck.name}: no '# command:' or '# expect:' line")
            continue
        command, *extra = shlex.split(h["command"])
        runs = [[command] + extra]
        if (mirror := mirror_of(command, extra, h["expect"])) is not None:
            runs.append(mirror)
        for cmd in runs:
            argv = [a.csbench, cmd[0], str(deck)] + cmd[1:]
            with tempfile.TemporaryDirectory() as tmp:
                if cmd[0] in ("run", "sweep"):
                    argv += ["--out", str(pathlib.Path(tmp) / "out")]
                rc, first = refusal(argv, tmp)
            label = f"{deck.name} ({cmd[0]})"
            if rc is None:
                failures.append(f"{label}: {first}")
            elif rc <= 0:
                failures.append(f"{label}: exit status {rc} (expected a refusal)")
            elif not pattern(h["expect"], deck).match(first):
                failures.append(f"{label}:\n    expected {h['expect']}\n    got      "
                                f"{first.replace(str(deck), '{deck}')}")
    print(f"check_bad_decks: {len(decks) - len(failures)} of {len(decks)} decks refused as stated")
    for f in failures:
        print("  " + f)
    return 1 if failures or len(decks) < 50 else 0


if __name__ == "__main__":
    sys.exit(main())
