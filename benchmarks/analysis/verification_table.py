"""The verification table, from what the tests measured.

Each verification test records its result through
tests/verification/verification_record.hpp (one JSON line per check in
<build>/tests/verification/<name>.json). This script gathers them into one
markdown table; the READMEs quote it instead of copying numbers by hand.

    python3 -m benchmarks.analysis.verification_table [build/release/tests/verification] > results/verification.md

Run the tests first (scripts/test.sh, or ctest -L verification). Records are
appended; the latest record of each check is the one shown.
"""
import json
import pathlib
import sys


def main(argv):
    d = pathlib.Path(argv[0] if argv else "build/release/tests/verification")
    rows = {}
    for f in sorted(d.glob("*.json")):
        for line in f.read_text().splitlines():
            if line.strip():
                r = json.loads(line)
                rows[(r["name"], r["quantity"])] = r  # the latest record of a check
    if not rows:
        sys.exit(f"verification_table: no records in {d}: run ctest -L verification first")
    print("# Verification: measured against analytic and published values\n")
    print(f"Made by `scripts/verification_table.py` from the records the verification tests "
          f"write (`ctest -L verification`). Relative checks: error = value / reference − 1; "
          f"bounds: the quantity's exact value is 0. Tolerances are what the tests assert.\n")
    print("| check | quantity | measured | reference | error | tolerance | reference from | pass |")
    print("|---|---|---|---|---|---|---|---|")
    for (name, q), r in sorted(rows.items()):
        q = q.replace("|", "\\|")
        if r["kind"] == "bound":
            err, ref, tol = f"{r['value']:.3g}", "0", f"≤ {r['tolerance']:.3g}"
        else:
            err, ref, tol = f"{100 * r['error']:+.3f} %", f"{r['reference']:.6g}", f"± {100 * r['tolerance']:.3g} %"
        print(f"| {name} | {q} | {r['value']:.6g} | {ref} | {err} | {tol} | {r['source']} | "
              f"{'yes' if r['passed'] else 'NO'} |")


if __name__ == "__main__":
    main(sys.argv[1:])
