"""How thin the FEM's elements at the contact interface get (the agreement
study: why its fine runs tangle and its rebound follows the contact; results/README.md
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
sheets in one frame, per body. Then, per sheet, how thick a rezone that keeps
the mesh's elements could make it (evened_rows): if evening its stretch of
the interface row, and the row behind it, leaves it below the limit, only more
elements there would lift it.

Usage: python3 -m benchmarks.analysis.fem_interface_sheets --runs DIR [DIR ...] [--sheet 0.2] [--diameter 25] --out FILE.md [--title T]
Each DIR is a sweep directory (its FEM run directories are read) or a run directory.
"""
import argparse

import numpy as np

from . import csbench_runs
from .fem_interpenetration import (SEED_DIAMETER_UM, add_frame_script_arguments, boundary_edges,
                                   frames, read_frame, segment_distance)

SHEET_FRACTION = 0.2  # of D/r: twice the penalty's depth at 500 m/s (module docstring)
NEAR_FRACTION = 0.5   # of D/r: how near the other body an interface edge lies
WINDOW_FRACTION = 3.0  # of D/r: the stretch of interface row a rezone could even a sheet with


def area(quads):
    """Plane area of each quad (shoelace)."""
    x, y = quads[..., 0], quads[..., 1]
    return 0.5 * np.abs(np.sum(x * np.roll(y, -1, axis=1) - np.roll(x, -1, axis=1) * y, axis=1))


def thickness(quads):
    """Area over the longest edge of each quad (its height across that edge)."""
    edges = np.linalg.norm(np.roll(quads, -1, axis=1) - quads, axis=2)
    return area(quads) / edges.max(axis=1)


def evened_rows(quads, interface, interface_length, others, sheets, h, window=WINDOW_FRACTION):
    """How thick each sheet's part of the interface could be made by moving
    nodes without adding elements, in units of h: (one row, two rows, the
    sheet's own interface length) per sheet.

    One row: the interface elements of its body within window × h of the
    sheet (centroids), their area over their interface length, Σ A / Σ L: the
    thickness of that stretch of the surface row made uniform, as sliding its
    nodes along the surface and along the row's inner side would make it.
    Two rows: the same with the body's elements that share a corner with that
    stretch added to the area and 2 Σ L as the length: both rows made equally
    thick. A sheet whose two rows even out below the sheet limit cannot be
    mended by a rezone that keeps the mesh's elements: its stretch of
    interface holds too little material for its length."""
    cen = quads[interface].mean(axis=1)
    a_row = area(quads[interface])
    corners_of = {}
    for e in others:
        for c in quads[e]:
            corners_of.setdefault(tuple(c), []).append(e)
    out = []
    for j in sheets:
        near = np.linalg.norm(cen - cen[j], axis=1) < window * h
        length = interface_length[near].sum()
        ring = {e for i in interface[near] for c in quads[i] for e in corners_of.get(tuple(c), ())}
        a_ring = area(quads[sorted(ring)]).sum() if ring else 0.0
        out.append((a_row[near].sum() / length / h, (a_row[near].sum() + a_ring) / (2 * length) / h,
                    interface_length[j] / h))
    return out


def measure_frame(path, h, sheet=SHEET_FRACTION, evened=False):
    """{body: (thinnest interface element / h, number thinner than sheet × h,
    how many of those have all four corners on the body's boundary)}; with
    evened, a fourth entry: evened_rows of each sheet."""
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
        elements, which = np.unique(el[side == b][near], return_inverse=True)
        if not len(elements):
            out[name] = (float("nan"), 0, 0) + (([],) if evened else ())
            continue
        t = thickness(quads[elements]) / h
        is_sheet = t < sheet
        sheets = elements[is_sheet]
        # A sheet with a corner inside its body can be thickened by moving interior
        # nodes; one whose four corners are all on the boundary (a part one element
        # thick) only by moving boundary nodes.
        on_boundary = {tuple(c) for c in np.concatenate([ends_a[side == b], ends_b[side == b]])}
        pinned = sum(all(tuple(c) in on_boundary for c in quads[e]) for e in sheets)
        out[name] = (float(t.min()), int(len(sheets)), int(pinned))
        if evened:
            edge_length = np.linalg.norm(ends_b - ends_a, axis=1)[side == b][near]
            interface_length = np.bincount(which.ravel(), weights=edge_length, minlength=len(elements))
            others = np.setdiff1d(np.nonzero(owner == b)[0], elements)
            out[name] += (evened_rows(quads, elements, interface_length, others, np.nonzero(is_sheet)[0], h),)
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
        # per body: thinnest, first sheet's time, most sheets in a frame, over all
        # frames the sheets and those of them pinned (all corners on the boundary),
        # and each sheet's evened rows (one, two)
        per = {"particle": [1e9, None, 0, 0, 0, []], "substrate": [1e9, None, 0, 0, 0, []]}
        for t, path in frames(d):
            for name, (thin, n, pinned, evened) in measure_frame(path, h, a.sheet, evened=True).items():
                p = per[name]
                if thin == thin:  # not NaN
                    p[0] = min(p[0], thin)
                if n and p[1] is None:
                    p[1] = t
                p[2] = max(p[2], n)
                p[3] += n
                p[4] += pinned
                p[5] += evened
        cor = f"{rec.get('cor', 0.0):.4g}" if rec.get("status") == "ok" else "failed"
        rows.append((rec["velocity_m_s"], rec["resolution"], cor, per))
    rows.sort(key=lambda x: (x[1], x[0]))
    for v, r, cor, per in rows:
        cells = [f"{v:.0f}", f"{r}", cor]
        for name in ("particle", "substrate"):
            thin, first, most, total, pinned, _ = per[name]
            cells += [f"{thin:.3f}" if thin < 1e9 else "–",
                      f"{first * 1e9:.0f}" if first is not None else "none", f"{most}",
                      f"{pinned} / {total}" if total else "–"]
        lines.append("| " + " | ".join(cells) + " |")
    lines += ["", "## What a rezone that keeps the elements could make of them", "",
              f"Per sheet (summed over the frames), its stretch of the interface row: the interface elements "
              f"of its body within {WINDOW_FRACTION:g} D/r of it. One row: their area over their interface "
              "length, Σ A / Σ L, the thickness that stretch of the surface row would have made uniform (as "
              "sliding its nodes along the surface and along the row's inner side would make it). Two rows: "
              "the same with the elements sharing a corner with that stretch, (Σ A₁ + Σ A₂) / (2 Σ L), both "
              f"rows made equally thick. Lifted: the sheets whose evened thickness reaches {a.sheet:g} D/r. "
              "A sheet that two evened rows leave below the limit lies on a stretch of interface that holds "
              "too little material for its length: only more elements there would lift it. Medians, in D/r; "
              "interface edge: the sheet's own length along the interface (D/r before the impact).",
              "", "| v [m/s] | r | body | sheets | interface edge: median | one row: median | one row: lifted | "
              "two rows: median | two rows: lifted |", "|---|---|---|---|---|---|---|---|---|"]
    for v, r, _, per in rows:
        for name in ("particle", "substrate"):
            evened = np.array(per[name][5]).reshape(-1, 3)
            if not len(evened):
                continue
            one, two, edge = evened.T
            lines.append(f"| {v:.0f} | {r} | {name} | {len(evened)} | {np.median(edge):.2f} | {np.median(one):.3f} | "
                         f"{int((one >= a.sheet).sum())} | {np.median(two):.3f} | {int((two >= a.sheet).sum())} |")
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {a.out}")


if __name__ == "__main__":
    main()
