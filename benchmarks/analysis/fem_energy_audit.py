"""What the FEM reference's energy error is made of, across a set of seed impacts.

Runs benchmarks/audit/fem_energy_audit (one 1-thread impact each) and writes a
table of its split of the budget error (results/README.md item 18):
  R  the re-weighting of the Gauss points' masses,
  N  the contact's non-conservation (the contact forces' work plus the springs'
     energy), at the steps right after an erosion and elsewhere,
  Q  the rest (the scheme's own error),
all in % of E0, with and without [fem.experimental] vertex_contact and conservative_penalty,
and N split by what each penalty pair did (the contact audit, --pairs).

  python3 -m benchmarks.analysis.fem_energy_audit --audit build/release/benchmarks/fem_energy_audit \
      --out results/fem_energy_audit.md
"""
import argparse
import os
import re
import subprocess
import sys
import time
from concurrent.futures import ThreadPoolExecutor

# (geometry, velocity, resolution, extra flags, what the row shows)
CASES = [
    ("plane_strain", 300, 12, ["--no-erosion"], "no erosion: the pure Lagrangian budget"),
    ("plane_strain", 300, 12, ["--no-erosion", "--cfl", "0.15"], ""),
    ("axisymmetric", 500, 12, ["--no-erosion"], ""),
    ("axisymmetric", 500, 12, ["--no-erosion", "--cfl", "0.15"], ""),
    ("axisymmetric", 700, 12, [], "with erosion (the ladders' setting)"),
    ("axisymmetric", 900, 12, [], ""),
    ("axisymmetric", 500, 20, ["--conduction"], "with erosion and heat conduction (agreement_conduction)"),
    ("axisymmetric", 700, 20, ["--conduction"], ""),
    ("axisymmetric", 900, 20, ["--conduction"], ""),
    ("axisymmetric", 500, 40, ["--conduction"], "the ladders' finer rungs, default contact only"),
    ("axisymmetric", 700, 40, ["--conduction"], ""),
    ("axisymmetric", 500, 60, ["--conduction"], ""),
]
VARIANTS = [([], "default (vertex contact)"), (["--no-vertex-contact"], "no vertex contact"),
            (["--conservative-penalty"], "vertex contact + conservative penalty")]
FINE = 40  # from this resolution on, the default variant only (r = 60 costs 12 min)

# The contact audit's classes (cs/fem/contact_audit.hpp), as fem_energy_audit --pairs prints them.
PAIR_CLASSES = ["steady on a face", "steady at a vertex", "face to face", "face to vertex", "vertex to face",
                "vertex to vertex", "appeared loaded", "vanished loaded", "after an erosion"]
PAIR_LINE = re.compile(r"^  (?P<name>[a-z ]+?)\s+(?P<value>[-+\d.]+)  \(", re.M)

LINE = re.compile(r": (?P<status>.*?) at (?P<t>[\d.]+) ns; error (?P<err>[-+\d.]+) %, R (?P<R>[-+\d.]+) %, "
                  r"N (?P<N>[-+\d.]+) % \(at erosions (?P<Ne>[-+\d.]+) %, elsewhere (?P<No>[-+\d.]+) %\), "
                  r"Q (?P<Q>[-+\d.]+) %; eroded (?P<n_eroded>\d+) elements, (?P<eroded>[\d.e+-]+) % of E0; "
                  r"(?P<steps>\d+) steps")


def run(audit, case, variant):
    geometry, v, r, flags, _ = case
    cmd = [audit, "--geometry", geometry, "--velocity", str(v), "--resolution", str(r), "--pairs"] + flags + variant
    t0 = time.time()
    p = subprocess.run(cmd, capture_output=True, text=True)
    m = LINE.search(p.stdout)
    if not m:
        return None, p.stdout + p.stderr, time.time() - t0
    res = m.groupdict()
    res["pairs"] = {q.group("name"): float(q.group("value")) for q in PAIR_LINE.finditer(p.stdout)}
    return res, p.stdout.strip(), time.time() - t0


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--audit", required=True, help="the fem_energy_audit binary")
    ap.add_argument("--out", required=True, help="the markdown table to write")
    ap.add_argument("--jobs", type=int, default=2)
    a = ap.parse_args()
    jobs = [(c, v) for c in CASES for v in (VARIANTS[:1] if c[2] >= FINE else VARIANTS)]
    jobs.sort(key=lambda cv: -cv[0][2])  # the costly fine runs first, so the two workers finish together
    with ThreadPoolExecutor(a.jobs) as pool:
        results = list(pool.map(lambda cv: run(a.audit, cv[0], cv[1][0]), jobs))
    order = sorted(range(len(jobs)), key=lambda k: (CASES.index(jobs[k][0]), VARIANTS.index(jobs[k][1])))
    jobs, results = [jobs[k] for k in order], [results[k] for k in order]
    lines = [
        "# What the FEM's energy error is made of",
        "",
        "Made by `scripts/make_results.sh energy_audit` (`scripts/fem_energy_audit.py`, which runs",
        "`benchmarks/audit/fem_energy_audit` once per row: the seed deck, no cohesion, 1 thread, to 80 ns).",
        "The budget's error at the end, err = E(t) + eroded + absorbed − E0 − W_ext, split into",
        "R, the re-weighting of the Gauss points' masses (ρ̄ dV_q with the element's mean density;",
        "`ExplicitSolver::reweighted_internal_energy`); N, the contact's non-conservation, the contact",
        "forces' own work (trapezoid rule) plus the springs' energy, zero for forces that are the",
        "gradient of it, at the steps right after an erosion (the surfaces rebuilt) and elsewhere;",
        "and Q = err − R − N, the scheme's own error. All in % of E0. Courant number 0.6 unless",
        "the row says 0.15.",
        "",
        "| case | variant | status | err | R | N | N at erosions | N elsewhere | Q | eroded [% E0] | steps | wall [s] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    failed = 0
    pair_rows = []
    for (case, (flags, name)), (res, text, wall) in zip(jobs, results):
        geometry, v, r, extra, _ = case
        label = f"{'RZ' if geometry == 'axisymmetric' else 'plane strain'}, {v} m/s, r = {r}"
        if "--no-erosion" in extra:
            label += ", no erosion"
        if "--conduction" in extra:
            label += ", conduction"
        if "0.15" in extra:
            label += ", Courant 0.15"
        if res is not None and res["pairs"]:
            c = res["pairs"]
            steady = c.get(PAIR_CLASSES[0], 0.0) + c.get(PAIR_CLASSES[1], 0.0)
            switches = sum(c.get(k, 0.0) for k in PAIR_CLASSES[2:6])
            rest = float(res["N"]) - sum(c.get(k, 0.0) for k in PAIR_CLASSES)
            pair_rows.append(f"| {label} | {name} | {res['N']} | {steady:+.4f} | {switches:+.4f} | "
                             f"{c.get('appeared loaded', 0.0):+.4f} | {c.get('vanished loaded', 0.0):+.4f} | "
                             f"{c.get('after an erosion', 0.0):+.4f} | {rest:+.4f} |")
        if res is None:
            failed += 1
            lines.append(f"| {label} | {name} | no result: {text.strip().splitlines()[-1] if text.strip() else '?'} |"
                         + " |" * 9)
            continue
        status = "ok" if res["status"] == "ok" else "failed at " + res["t"] + " ns"
        lines.append(f"| {label} | {name} | {status} | {res['err']} | {res['R']} | {res['N']} | {res['Ne']} | "
                     f"{res['No']} | {res['Q']} | {float(res['eroded']):.3g} | {res['steps']} | {wall:.1f} |")
    lines += [
        "",
        "## N by what each penalty pair did",
        "",
        "`fem_energy_audit --pairs` (the solver's contact observer, benchmarks/audit/contact_audit.hpp) books",
        "each pass's slave node's pair per step: the trapezoid-rule work of its push, at its own face",
        "and ξ, plus the change of its spring's energy ½ ε g² A. Steady: the same face (or concave",
        "vertex) both steps, where N is the quadrature's O(Δt²) and, without the conservative",
        "penalty, the area term. Switches: to another face or vertex. Appeared and vanished: loaded",
        "in one step and not in the other. After an erosion: any pair over the step whose surfaces",
        "an erosion rebuilt. The rest is what acts beside the pairs' pushes: the conservative",
        "penalty's area forces. All in % of E0.",
        "",
        "| case | variant | N | steady | switches | appeared | vanished | after an erosion | rest |",
        "|---|---|---|---|---|---|---|---|---|",
    ] + pair_rows
    tmp = a.out + ".tmp"  # written whole, then moved over the old table
    with open(tmp, "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(tmp, a.out)
    print(f"fem_energy_audit: {len(jobs)} runs ({failed} without a result) -> {a.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
