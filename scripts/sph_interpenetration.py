#!/usr/bin/env python3
"""Whether an SPH run's particle stayed on top of the substrate: powder
particles that went through the substrate's surface (the agreement study: the
crater's gap; fem_interpenetration.py is the FEM's count).

SPH's contact is a pair spring between particle centres closer than d0 = dx
(sph/README.md): it keeps particles apart, not surfaces. Where the
substrate's surface stretches at the jet root, its surface particles move
apart and a powder particle can pass between them. The surface here is the
polyline through the tops (y + half_size) of the substrate's undeformed-top
points (those the crater depth reads, y0 + half_size = 0) in their initial
order; a powder particle whose centre lies under it is inside the substrate,
and "deep" when its centre is more than one spacing (2 × half_size) under it:
a particle resting on a stretched surface sits in the dip between two
surface particles, its centre at most half a spacing under their tops.

Per frame: deep particles, the depth of the deepest centre under the surface
[µm] and where it is.

Usage: sph_interpenetration.py --runs DIR [DIR ...] --out FILE.md [--title T]
Each DIR is a sweep directory (its SPH run directories are read) or a run directory.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "benchmarks", "plots"))
import csbench_runs  # noqa: E402
sys.path.insert(0, os.path.dirname(__file__))
from fem_interpenetration import segment_distance  # noqa: E402

UM = 1e-6
DEEP_SPACINGS = 1.0  # a centre this many spacings under the surface went through it


def under_surface(surface, points, floor):
    """Whether each point lies inside the polygon the surface polyline closes
    with a floor at y = floor under its ends (the substrate's side of it)."""
    from matplotlib.path import Path
    poly = np.vstack([surface, [surface[-1, 0], floor], [surface[0, 0], floor]])
    return Path(poly).contains_points(points)


def measure_frame(position, initial_position, half_size, body):
    """{deep, max_depth [µm], deepest_at (x, y) [µm]} of one frame (SI arrays)."""
    p, a = position[:, :2] / UM, half_size / UM
    top = csbench_runs.undeformed_top(initial_position, half_size, body)
    par = np.where(body == 0)[0]
    if len(top) < 2 or not len(par):
        return {"deep": 0, "max_depth": 0.0, "deepest_at": None}
    surface = p[top] + np.c_[np.zeros(len(top)), a[top]]
    floor = min(p[:, 1].min(), surface[:, 1].min()) - 1.0
    inside = under_surface(surface, p[par], floor)
    if not inside.any():
        return {"deep": 0, "max_depth": 0.0, "deepest_at": None}
    pts = p[par][inside]
    depth = segment_distance(pts, surface[:-1], surface[1:])
    k = int(np.argmax(depth))
    return {"deep": int((depth > DEEP_SPACINGS * 2.0 * a[par][inside]).sum()), "max_depth": float(depth[k]),
            "deepest_at": (float(pts[k, 0]), float(pts[k, 1]))}


def measure_run(run):
    """[(t [s], measure_frame)] over the run's frames."""
    import h5py
    out = []
    with h5py.File(os.path.join(run, "frames.h5"), "r") as f:
        for g in sorted(k for k in f if k.startswith("frame_")):
            grp = f[g]
            out.append((float(grp.attrs["time"]),
                        measure_frame(grp["position"][:], grp["initial_position"][:], grp["half_size"][:],
                                      grp["body"][:])))
    return out


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--runs", nargs="+", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    lines = [f"# SPH interpenetration{': ' + a.title if a.title else ''}", "",
             "`scripts/sph_interpenetration.py` over each SPH run's frames. Deep: powder particles "
             f"whose centre lies more than {DEEP_SPACINGS:g} spacing under the substrate's surface "
             "(the polyline through the tops of its undeformed-top points); the pair contact keeps "
             "centres apart, not surfaces, and a stretched surface lets them through.", "",
             "| run | v [m/s] | r | COR | most deep at once | at t [ns] | deepest under the surface [µm] "
             "| there (x, y) [µm], t [ns] | deep at the end |",
             "|---|---|---|---|---|---|---|---|---|"]
    for run, rec in csbench_runs.find_runs(a.runs):
        if rec.get("method") != "sph" or rec.get("status") != "ok":
            continue
        rows = measure_run(run)
        if not rows:
            continue
        t_most, most = max(rows, key=lambda r: r[1]["deep"])
        t_deep, deepest = max(rows, key=lambda r: r[1]["max_depth"])
        at = (f"({deepest['deepest_at'][0]:.1f}, {deepest['deepest_at'][1]:.1f}), {t_deep * 1e9:.0f}"
              if deepest["deepest_at"] else "–")
        lines.append(f"| {os.path.basename(os.path.dirname(run))}/{os.path.basename(run)} | "
                     f"{rec['velocity_m_s']:.0f} | {rec['resolution']} | {rec['cor']:.4g} | {most['deep']} | "
                     f"{t_most * 1e9:.0f} | {deepest['max_depth']:.2f} | {at} | {rows[-1][1]['deep']} |")
    with open(a.out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
