"""Whether an FEM run's mesh stayed a mesh: particle nodes inside the substrate,
and inside other particle elements (the agreement study: why the FEM holds a
particle without cohesion at the jet).

Penalty contact lets a node sit a few nanometres behind a face; a node deeper
than a fraction of an element inside the other body has gone through its
surface (the node-to-segment contact does not see a node more than half an
element behind a face), and a particle node inside another particle element
is a fold of the particle onto itself (there is no self-contact). Either way
the reference is no longer a solid body. This reads each frame an FEM run
wrote (frame_NNNN.h5, the live elements) and counts, per frame:
  deep:   particle nodes inside a live substrate element and farther than
          --depth × (D/r) from the substrate's boundary (the edges of one live
          substrate element, which include the faces erosion exposed);
  folded: particle nodes inside a live particle element they are not a
          vertex of.

Usage: python3 -m benchmarks.analysis.fem_interpenetration --runs DIR [DIR ...] [--depth 0.5] [--diameter 25] --out FILE.md [--title T]
Each DIR is a sweep directory (its FEM run directories are read) or a run directory.
"""
import argparse
import os
import re

import h5py
import numpy as np

from . import csbench_runs

DEPTH_FRACTION = 0.5  # of an element, D/r: the node-to-segment search's reach behind a face
SEED_DIAMETER_UM = 25.0  # the seed deck's particle (runs record no diameter)


def threshold_um(resolution, depth_fraction=DEPTH_FRACTION, diameter_um=SEED_DIAMETER_UM):
    """The depth below which a particle node is "deep" inside the substrate."""
    return depth_fraction * diameter_um / resolution


def frame_times(run):
    """Times of frame_NNNN.h5 from frames.xdmf (the frames' index), in order."""
    with open(os.path.join(run, "frames.xdmf"), encoding="utf-8") as f:
        return [float(t) for t in re.findall(r'Time Value="([^"]+)"', f.read())]


def inside(quad, pts):
    """Crossing-number test of points against one quadrilateral."""
    res = np.zeros(len(pts), bool)
    for i in range(4):
        a, b = quad[i], quad[(i + 1) % 4]
        if a[1] == b[1]:
            continue
        crosses = (a[1] > pts[:, 1]) != (b[1] > pts[:, 1])
        x_at = (b[0] - a[0]) * (pts[:, 1] - a[1]) / (b[1] - a[1]) + a[0]
        res ^= crosses & (pts[:, 0] < x_at)
    return res


def segment_distance(points, a, b):
    """Distance of each point to the nearest of the segments a[k] → b[k]."""
    ab = b - a
    len2 = np.maximum(np.einsum("ij,ij->i", ab, ab), 1e-300)
    out = np.empty(len(points))
    for k, p in enumerate(points):
        t = np.clip(np.einsum("ij,ij->i", p - a, ab) / len2, 0.0, 1.0)
        out[k] = np.min(np.linalg.norm(a + t[:, None] * ab - p, axis=1))
    return out


def boundary_edges(quads):
    """(element index, edge number k: corner k to k + 1) of the edges that
    belong to one quad only. quads: (n, 4, 2) corners, rounded so that the
    corners quads share match (read_frame)."""
    a = quads
    b = np.roll(quads, -1, axis=1)
    a_first = (a[..., 0] < b[..., 0]) | ((a[..., 0] == b[..., 0]) & (a[..., 1] <= b[..., 1]))
    keys = np.concatenate([np.where(a_first[..., None], a, b), np.where(a_first[..., None], b, a)],
                          axis=-1).reshape(-1, 4)
    _, inverse, counts = np.unique(keys, axis=0, return_inverse=True, return_counts=True)
    idx = np.nonzero(counts[inverse.ravel()] == 1)[0]
    return idx // 4, idx % 4


def boundary_distance(quads, pts):
    """Distance of each point to the edges that belong to one quad only."""
    quads = np.asarray(quads)
    el, k = boundary_edges(quads)
    return segment_distance(pts, quads[el, k], quads[el, (k + 1) % 4])


def read_frame(path):
    """(x [µm], cells, body, eroded) of one frame: x rounded so that the vertex
    DataOut repeats for each cell matches across cells; body and eroded per
    cell vertex (0/1)."""
    with h5py.File(path, "r") as f:
        return (np.round(f["nodes"][:] * 1e6, 6), f["cells"][:], f["body"][:, 0], f["eroded"][:, 0])


def measure_frame(path, threshold):
    x, cells, body, eroded = read_frame(path)
    live = [c for c in cells if eroded[c[0]] < 0.5]
    sub = [x[c] for c in live if body[c[0]] > 0.5]
    par = [x[c] for c in live if body[c[0]] < 0.5]
    pts = np.unique(np.concatenate(par), axis=0)
    in_sub = np.zeros(len(pts), bool)
    folded = np.zeros(len(pts), bool)
    for quads, hit, own_vertex_excluded in ((sub, in_sub, False), (par, folded, True)):
        for q in quads:
            lo, hi = q.min(0), q.max(0)
            near = np.where(np.all((pts > lo) & (pts < hi), axis=1))[0]
            if own_vertex_excluded:
                near = np.array([i for i in near if np.min(np.abs(q - pts[i]).sum(1)) > 1e-6], int)
            if len(near):
                hit[near] |= inside(q, pts[near])
    depth = boundary_distance(sub, pts[in_sub]) if in_sub.any() else np.zeros(0)
    deep = depth > threshold
    where = pts[in_sub][deep]
    return {"nodes": len(pts), "deep": int(deep.sum()), "max_depth": float(depth.max()) if len(depth) else 0.0,
            "folded": int(folded.sum()),
            "deepest_at": tuple(where[np.argmax(depth[deep])]) if deep.any() else None}


def frames(run):
    """[(t, path)] of the frames the run wrote, in order (t None without
    frames.xdmf)."""
    names = sorted(n for n in os.listdir(run) if re.fullmatch(r"frame_\d{4}\.h5", n))
    times = frame_times(run) if os.path.exists(os.path.join(run, "frames.xdmf")) else []
    return [(times[int(n[6:10])] if int(n[6:10]) < len(times) else None, os.path.join(run, n))
            for n in names]


def measure_run(run, rec, depth_fraction=DEPTH_FRACTION, diameter_um=SEED_DIAMETER_UM):
    """[(t, measure_frame)] over the run's frames."""
    threshold = threshold_um(rec["resolution"], depth_fraction, diameter_um)
    return [(t, measure_frame(p, threshold)) for t, p in frames(run)]


def deep_nodes_at_end(run, rec):
    """Particle nodes deep inside the substrate in the run's last frame (0
    without frames): the agreement table's "tangled" runs."""
    fr = frames(run) if os.path.isdir(run) else []
    return measure_frame(fr[-1][1], threshold_um(rec["resolution"]))["deep"] if fr else 0


def add_frame_script_arguments(ap):
    """The arguments of a script that reads FEM runs' frames into one table:
    --runs, --diameter, --out, --title (this one and fem_interface_sheets.py)."""
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--diameter", type=float, default=SEED_DIAMETER_UM, help="particle diameter D [µm] (the seed deck's)")
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    add_frame_script_arguments(ap)
    ap.add_argument("--depth", type=float, default=DEPTH_FRACTION, help="depth threshold in element sizes D/r")
    a = ap.parse_args()
    lines = [f"# FEM interpenetration{': ' + a.title if a.title else ''}", "",
             f"`scripts/fem_interpenetration.py --depth {a.depth}` over each FEM run's frames. "
             f"deep: particle nodes inside a live substrate element and more than {a.depth} × D/r "
             "from the substrate's boundary (the node-to-segment contact no longer sees them); "
             "folded: particle nodes inside another live particle element (no self-contact). "
             "A run with either is no longer two solid bodies in contact.", "",
             "| v [m/s] | r | COR | first deep node: t [ns], (x, y) [µm] | at the end: deep / particle nodes | deepest in the run [µm] | folded at the end | first fold t [ns] |",
             "|---|---|---|---|---|---|---|---|"]
    for run, rec in csbench_runs.find_runs(a.runs):
        if rec.get("method") != "fem":
            continue
        rows = measure_run(run, rec, a.depth, a.diameter)
        if not rows:
            continue
        first = next(((t, m) for t, m in rows if m["deep"]), None)
        fold = next((t for t, m in rows if m["folded"]), None)
        t_end, end = rows[-1]
        first_txt = (f"{first[0] * 1e9:.0f}, ({first[1]['deepest_at'][0]:.1f}, {first[1]['deepest_at'][1]:.1f})"
                     if first else "none")
        lines.append(f"| {rec['velocity_m_s']:.0f} | {rec['resolution']} | {rec['cor']:.4g} | {first_txt} | "
                     f"{end['deep']} / {end['nodes']} | {max(m['max_depth'] for _, m in rows):.2f} | "
                     f"{end['folded']} | {'none' if fold is None else f'{fold * 1e9:.0f}'} |")
    with open(a.out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
