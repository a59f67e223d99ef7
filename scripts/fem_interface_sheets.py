#!/usr/bin/env python3
"""How thin the FEM's elements at the contact interface get (issue 17: why
its fine runs tangle and its rebound follows the contact; results/README.md
item 20).

A penalty spring holds a contact pressure p at a depth g = p h/(f_s K) behind
a face ([fem] contact_penalty f_s, K the master's bulk modulus, h the face's
initial length, about D/r): 0.1 h at the Hugoniot pressure of the seed
impact at 500 m/s (3.9 GPa, K = 79 GPa, f_s = 0.5). An element crushed
thinner than 2 g along the interface is a sheet the spring cannot see
through: a node past its middle is nearer to its far face and is pushed on
through (contact_search.cpp). This reads each frame of each FEM run
(frame_NNNN.h5, the live elements) and finds the interface elements: those
with a boundary edge (an edge of one live element) whose midpoint lies
within 0.5 D/r of the other body's boundary. Their thickness is the area over
the longest edge. Per run: the thinnest over the run (in units of D/r), when
an interface element first got thinner than --sheet × D/r, and the most such
sheets in one frame, per body.

Usage: fem_interface_sheets.py --runs DIR [DIR ...] [--sheet 0.2] [--diameter 25] --out FILE.md [--title T]
Each DIR is a sweep directory (its FEM run directories are read) or a run directory.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "benchmarks", "plots"))
import csbench_runs  # noqa: E402
from fem_interpenetration import (SEED_DIAMETER_UM, add_frame_script_arguments, boundary_edges,  # noqa: E402
                                  frames, read_frame, segment_distance)

SHEET_FRACTION = 0.2  # of D/r: twice the penalty's depth at 500 m/s (module docstring)
NEAR_FRACTION = 0.5   # of D/r: how near the other body an interface edge lies


def thickness(quads):
    """Area over the longest edge of each quad (its height across that edge)."""
    x, y = quads[..., 0], quads[..., 1]
    area = 0.5 * np.abs(np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))
    edges = np.linalg.norm(np.roll(quads, -1, axis=1) - quads, axis=2)
    return area / edges.max(axis=1)


def measure_frame(path, h, sheet=SHEET_FRACTION):
    """{body: (thinnest interface element / h, number thinner than sheet × h,
    how many of those have all four corners on the body's boundary)}."""
    x, cells, body, eroded = read_frame(path)
    live = cells[eroded[cells[:, 0]] < 0.5]
    quads = x[live]
    owner = body[live[:, 0]] > 0.5  # True: substrate
    el, k = boundary_edges(quads)
    ends_a, ends_b = quads[el, k], quads[el, (k + 1) % 4]
    mid = 0.5 * (ends_a + ends_b)
    side = owner[el]
    out = {}
    for b, name in ((False, "particle"), (True, "substrate")):
        mine = mid[side == b]
        if not len(mine) or not (side != b).any():
            out[name] = (float("nan"), 0, 0)
            continue
        near = segment_distance(mine, ends_a[side != b], ends_b[side != b]) < NEAR_FRACTION * h
        elements = np.unique(el[side == b][near])
        if not len(elements):
            out[name] = (float("nan"), 0, 0)
            continue
        t = thickness(quads[elements]) / h
        sheets = elements[t < sheet]
        # A sheet with a corner inside its body can be thickened by moving interior
        # nodes; one whose four corners are all on the boundary (a part one element
        # thick) only by moving boundary nodes.
        on_boundary = {tuple(c) for c in np.concatenate([ends_a[side == b], ends_b[side == b]])}
        pinned = sum(all(tuple(c) in on_boundary for c in quads[e]) for e in sheets)
        out[name] = (float(t.min()), int(len(sheets)), int(pinned))
    return out


def thinnest_interface(run, rec, diameter_um=SEED_DIAMETER_UM):
    """The thinnest interface element of either body over an FEM run's frames,
    in units of D/r (None without frames): the agreement table's note on a
    tangled run."""
    h = diameter_um / rec["resolution"]
    values = [thin for _, path in frames(run) for thin, _, _ in measure_frame(path, h).values()
              if thin == thin]
    return min(values) if values else None


def run_dirs(dirs):
    for d, rec in csbench_runs.find_runs(dirs):
        if rec.get("method") == "fem":
            yield d, rec


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    add_frame_script_arguments(ap)
    ap.add_argument("--sheet", type=float, default=SHEET_FRACTION, help="sheet limit, × D/r")
    a = ap.parse_args()
    lines = [f"# FEM interface sheets{': ' + a.title if a.title else ''}", "",
             f"`scripts/fem_interface_sheets.py --sheet {a.sheet:g}` over each FEM run's frames. Interface "
             f"elements: those with a boundary edge within {NEAR_FRACTION:g} D/r of the other body's "
             f"boundary; thickness: area over the longest edge, in units of D/r. A sheet is thinner than "
             f"{a.sheet:g} D/r, twice the depth at which a penalty spring holds the Hugoniot pressure of a "
             "500 m/s impact (0.1 D/r): a node pressed past its middle is nearer to its far face and is "
             "pushed on through (results/README.md item 20). The frames are those the run wrote (every "
             "5 ns in the ladders), so a sheet that formed and eroded between two is missed.", "",
             "Pinned: of the sheets summed over the frames, those whose four corners all lie on their body's "
             "boundary (a part one element thick): a rezone that moves only interior nodes cannot thicken "
             "them.", "",
             "| v [m/s] | r | COR | particle: thinnest | particle: first sheet t [ns] | particle: most sheets | "
             "particle: pinned | substrate: thinnest | substrate: first sheet t [ns] | substrate: most sheets | "
             "substrate: pinned |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    rows = []
    for d, rec in run_dirs(a.runs):
        h = a.diameter / rec["resolution"]
        # per body: thinnest, first sheet's time, most sheets in a frame, and over all
        # frames the sheets and those of them pinned (all corners on the boundary)
        per = {"particle": [1e9, None, 0, 0, 0], "substrate": [1e9, None, 0, 0, 0]}
        for t, path in frames(d):
            for name, (thin, n, pinned) in measure_frame(path, h, a.sheet).items():
                p = per[name]
                if thin == thin:  # not NaN
                    p[0] = min(p[0], thin)
                if n and p[1] is None:
                    p[1] = t
                p[2] = max(p[2], n)
                p[3] += n
                p[4] += pinned
        cor = f"{rec.get('cor', 0.0):.4g}" if rec.get("status") == "ok" else "failed"
        rows.append((rec["velocity_m_s"], rec["resolution"], cor, per))
    for v, r, cor, per in sorted(rows, key=lambda x: (x[1], x[0])):
        cells = [f"{v:.0f}", f"{r}", cor]
        for name in ("particle", "substrate"):
            thin, first, most, total, pinned = per[name]
            cells += [f"{thin:.3f}" if thin < 1e9 else "–",
                      f"{first * 1e9:.0f}" if first is not None else "none", f"{most}",
                      f"{pinned} / {total}" if total else "–"]
        lines.append("| " + " | ".join(cells) + " |")
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
