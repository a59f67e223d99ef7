"""Where the two methods' craters part: the crater depth in time, the crater
floor's profile, and what the FEM's erosion took out of the substrate
(the physics behind the methods' disagreement: FEM erosion, mass and energy removed; why the FEM's crater
is deeper at converged resolution).

An eroded element leaves the model (cs/fem/erosion.hpp): at the jet root the
substrate's surface elements fold and go, and the particle then presses on
the faces they exposed. SPH removes nothing. This reads each run's frames, in four sections:

  the crater in time: the crater depth at every point frame as the outcome
  layer measures it (`csbench measure`, which puts each frame through the
  record's own measure_impact), its peak and when, the elastic spring-back
  from the peak to the end, and the particle points that went through the
  substrate's surface during the run (the record's validity rule at
  each frame, `csbench measure`);
  the peak along the ladders (the sets labelled SPH and FEM): order and
  Richardson estimate of the three finest, as agreement_table.py reckons them;
  the crater floor: the undeformed top surface's points (those the crater
  depth reads, y0 + half_size = 0) in the last frame, as depth below y = 0
  at the current radii x = 0, 2, 4, 6 µm, and, where the profile has no
  eroded gap, the crater's volume 2π ∫ x max(0, −y) dx;
  what the FEM's erosion removed (element frames frame_NNNN.h5, one vertex
  per cell corner, the cells' eroded flag): per body the eroded elements,
  their volume in the initial mesh (of revolution about x = 0, Pappus), how
  deep below the original surface the eroded substrate reaches, over which
  initial radii, and when the first substrate element went.

Usage: python3 -m benchmarks.analysis.crater_study --csbench BIN --deck DECK [--set K=V ...]
                       --run LABEL=DIR [--run ...] --out FILE.md [--title T]
DECK and the --set overrides are those the runs were made with (the
particle's diameter and the geometry, which the frames do not carry).
Each DIR is a sweep directory (its run directories are read) or a run
directory; LABEL names the set in the tables (e.g. "FEM", "FEM erosion 0.02").
RZ runs only: the volumes are of revolution.
"""
import argparse
import csv
import io
import subprocess

import numpy as np

from . import csbench_runs
from . import fem_interpenetration  # its list of element frames
from .derived import convergence  # order and Richardson estimate of a ladder, as the agreement table's

UM = 1e-6
PROFILE_RADII_UM = (0.0, 2.0, 4.0, 6.0)


def polygon_revolution(poly):
    """Area and volume of revolution about x = 0 (2π ∫ x dA) of a simple
    polygon (vertices in order, either orientation)."""
    x, y = poly[:, 0], poly[:, 1]
    x1, y1 = np.roll(x, -1), np.roll(y, -1)
    cross = x * y1 - x1 * y
    area = 0.5 * cross.sum()
    first_moment = (cross * (x + x1)).sum() / 6.0  # ∫ x dA, signed as the area
    return abs(area), abs(2.0 * np.pi * first_moment)


def read_cells(path):
    """(quads [n, 4, 2] in m, in cyclic order; body [n]; eroded [n]) of one
    element frame."""
    import h5py
    with h5py.File(path, "r") as f:
        nodes, cells = f["nodes"][:], f["cells"][:]
        body, eroded = f["body"][:, 0], f["eroded"][:, 0]
    return nodes[cells], body[cells[:, 0]], eroded[cells[:, 0]] > 0.5


def eroded_elements(run):
    """Per body (0 particle, 1 substrate) what erosion removed by the run's
    last frame, measured in the initial mesh; None without element frames."""
    fr = fem_interpenetration.frames(run)
    if not fr:
        return None
    q0, body, _ = read_cells(fr[0][1])
    _, _, eroded = read_cells(fr[-1][1])
    out = {}
    for b in (0, 1):
        sel = np.where(eroded & (body == b))[0]
        vol = sum(polygon_revolution(q0[e])[1] for e in sel)
        out[b] = {"elements": len(sel), "volume_um3": vol / UM ** 3}
        if b == 1 and len(sel):
            out[b]["deepest_um"] = -q0[sel][:, :, 1].min() / UM
            out[b]["x0_um"] = (q0[sel][:, :, 0].min() / UM, q0[sel][:, :, 0].max() / UM)
    first = None
    for t, path in fr[1:]:
        _, _, er = read_cells(path)
        if (er & (body == 1)).any():
            first = t
            break
    out[1]["first_s"] = first
    return out


def measure_frames(csbench, deck, sets, run):
    """[{column: value}] of `csbench measure` over the run's frames: the
    outcome layer's metrics (cs/impact/impact_metrics.hpp, the one definition)
    at each frame's time."""
    cmd = [csbench, "measure", run, deck] + [x for s in sets for x in ("--set", s)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"crater_study.py: {' '.join(cmd)}: {p.stderr.strip()}")
    return [{k: float(v) for k, v in row.items()} for row in csv.DictReader(io.StringIO(p.stdout))]


def top_surface(csbench, deck, sets, run):
    """(x0, x, y, x0_initial) [µm]: the undeformed top surface's points in
    the last point frame, in initial order (x0 ascending), y their tops
    (y + half_size, as the outcome layer's crater depth reads them), and the
    initial radii of all of them in the first frame (the FEM's eroded ones
    are missing from the last): `csbench measure --surface`, the record's own
    points."""
    cmd = [csbench, "measure", "--surface", run, deck] + [x for s in sets for x in ("--set", s)]
    p = subprocess.run(cmd, capture_output=True, text=True)
    if p.returncode != 0:
        raise SystemExit(f"crater_study.py: {' '.join(cmd)}: {p.stderr.strip()}")
    rows = np.array([[float(v) for v in row.values()] for row in csv.DictReader(io.StringIO(p.stdout))])
    if not len(rows):
        return np.empty(0), np.empty(0), np.empty(0), np.empty(0)
    first, last = rows[rows[:, 0] == rows[0, 0]], rows[rows[:, 0] == rows[-1, 0]]
    return last[:, 1] / UM, last[:, 2] / UM, last[:, 3] / UM, first[:, 1] / UM


def gaps(x0, x0_initial=None):
    """Indices i where points of the initial surface between x0[i] and
    x0[i+1] are missing (eroded); none without the initial radii."""
    if x0_initial is None or len(x0) < 2:
        return set()
    missing = np.setdiff1d(x0_initial, x0)
    at = np.searchsorted(x0, missing) - 1  # the surviving point before each missing one
    return set(int(i) for i in at if 0 <= i < len(x0) - 1)


def depth_at(x0, x, y, radius, x0_initial=None):
    """Depth below y = 0 of the surface at the current radius (linear between
    neighbouring points); None where that segment spans eroded points."""
    g = gaps(x0, x0_initial)
    for i in range(len(x) - 1):
        lo, hi = min(x[i], x[i + 1]), max(x[i], x[i + 1])
        if lo <= radius <= hi:
            if i in g:
                return None
            t = 0.0 if hi == lo else (radius - x[i]) / (x[i + 1] - x[i])
            return -(y[i] + t * (y[i + 1] - y[i]))
    if len(x) and radius <= x[0]:  # at the axis: the first point's depth
        return -y[0]
    return None


def crater_volume(x0, x, y, x0_initial=None):
    """2π ∫ x max(0, −y) dx over the profile, in µm³; None where a segment
    below y = 0 spans eroded points."""
    g = gaps(x0, x0_initial)
    vol = 0.0
    for i in range(len(x) - 1):
        d0, d1 = max(0.0, -y[i]), max(0.0, -y[i + 1])
        if d0 == 0.0 and d1 == 0.0:
            continue
        if i in g:
            return None
        vol += np.pi * (x[i + 1] - x[i]) * (x[i] * d0 + x[i + 1] * d1)  # trapezoid of 2π x d
    return abs(vol)


def fmt(v, spec=".2f"):
    return "–" if v is None else format(v, spec)


def crater_peak(rows):
    """(index, depth [µm]) of the deepest crater over a run's measured frames."""
    d = np.array([r["crater_depth_m"] for r in rows]) / UM
    k = int(np.argmax(d))
    return k, d[k]


def run_label(label, rec, tangled):
    return f"{label}{' (tangled‡)' if tangled else ''}"


def history_lines(runs, measured, tangled, through):
    lines = ["## The crater in time", "",
             "The crater depth by the outcome layer's rule at each point frame: its peak over the "
             "frames, when, and the spring-back from the peak to the run's end (the substrate's "
             "elastic recovery once the particle has turned back). Through the surface: the most "
             "particle points (SPH particles, FEM nodes) at once that were deep inside the substrate "
             "during the run (more than half a spacing under the substrate's surface, `csbench "
             "measure`, cs/impact/run_validity.hpp), and the deepest particle material under it: "
             "where they are, the crater's points are no longer the boundary between the bodies.", "",
             "| set | method | v [m/s] | r | at 5 ns [µm] | at 10 ns [µm] | peak [µm] | peak at [ns] "
             "| at the end [µm] | end [ns] | spring-back [µm] | through the surface: most / deepest [µm] |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for label, run, rec in runs:
        rows = measured[run]
        if not rows:
            continue
        t = np.array([r["time_s"] for r in rows])
        d = np.array([r["crater_depth_m"] for r in rows]) / UM
        k, _ = crater_peak(rows)
        at = [fmt(d[np.argmin(np.abs(t - s))] if np.min(np.abs(t - s)) < 0.5e-9 else None, ".3f")
              for s in (5e-9, 10e-9)]
        lines.append(f"| {run_label(label, rec, tangled.get(run))} | {rec['method']} | {rec['velocity_m_s']:.0f} | "
                     f"{rec['resolution']} | {at[0]} | {at[1]} | {d[k]:.3f} | {t[k] * 1e9:.0f} | {d[-1]:.3f} | "
                     f"{t[-1] * 1e9:.0f} | {d[k] - d[-1]:.3f} | {through[run]} |")
    return lines


def through_cell(rows):
    """"most / deepest [µm]" over a run's frames (`csbench measure`: the
    particle points more than half a spacing inside the substrate, and the
    deepest particle material under its surface, cs/impact/run_validity.hpp)."""
    if not rows:
        return "–"
    return f"{max(int(r['tangled_points']) for r in rows)} / {max(r['interpenetration_m'] for r in rows) / UM:.2f}"


def peak_ladder_lines(runs, measured, tangled, ladders=("SPH", "FEM")):
    """The peak crater depth along the two ladders (the sets labelled SPH and
    FEM), tangled FEM runs left out as in the agreement table: per velocity
    the peaks, the order and Richardson estimate of the three finest, and
    SPH/FEM − 1 between the estimates (between the finest peaks where a
    ladder does not converge)."""
    peaks = {}  # (label, v) → [(r, peak)]
    for label, run, rec in runs:
        if label in ladders and measured[run] and not tangled.get(run):
            _, peak = crater_peak(measured[run])
            peaks.setdefault((label, rec["velocity_m_s"]), []).append((rec["resolution"], peak))
    velocities = sorted({v for (_, v) in peaks})
    if not velocities:
        return []
    lines = ["", "## The peak along the ladders", "",
             "The crater's peak depth per resolution (tangled‡ FEM runs left out), the observed order "
             "and Richardson estimate of the three finest (agreement_table.py's rule), and SPH/FEM − 1 "
             "between the estimates, or between the finest peaks where a ladder does not converge.", "",
             "| v [m/s] | SPH: r, peak [µm] | SPH: order, estimate | FEM: r, peak [µm] | FEM: order, estimate "
             "| SPH/FEM − 1 |", "|---|---|---|---|---|---|"]
    for v in velocities:
        cells, best = [], {}
        for label in ladders:
            pts = sorted(peaks.get((label, v), []))
            p, f = convergence(pts, "crater_depth_m")
            cells.append(", ".join(f"{r}: {d:.3f}" for r, d in pts) or "–")
            cells.append(f"{p:.2f}, {f:.3f}" if p is not None else f"not converging: {f}")
            best[label] = (f if p is not None else None, pts[-1][1] if pts else None)
        both = all(best[label][0] is not None for label in ladders)
        s_val, f_val = (best[label][0 if both else 1] for label in ladders)
        diff = "–" if s_val is None or f_val is None else (
            f"{100 * (s_val / f_val - 1):+.1f} % ({'estimates' if both else 'finest peaks'})")
        lines.append(f"| {v:.0f} | " + " | ".join(cells) + f" | {diff} |")
    return lines


def profile_lines(runs, profiles, tangled):
    lines = ["", "## The crater floor", "",
             "Depth below the original surface of the undeformed top surface's points (the outcome "
             "layer's crater points) at the current radius x, in the last frame; – where the FEM's "
             "points there were eroded. Crater volume: 2π ∫ x max(0, −y) dx over those points "
             "(– where the profile crosses eroded points).", "",
             "| set | method | v [m/s] | r | " + " | ".join(f"x = {x:g} µm" for x in PROFILE_RADII_UM)
             + " | crater volume [µm³] |",
             "|---|---|---|---|" + "---|" * len(PROFILE_RADII_UM) + "---|"]
    for label, run, rec in runs:
        x0, x, y, x0_initial = profiles[run]
        depths = " | ".join(fmt(depth_at(x0, x, y, r, x0_initial), ".3f") for r in PROFILE_RADII_UM)
        lines.append(f"| {run_label(label, rec, tangled.get(run))} | {rec['method']} | {rec['velocity_m_s']:.0f} | "
                     f"{rec['resolution']} | {depths} | {fmt(crater_volume(x0, x, y, x0_initial), '.0f')} |")
    return lines


def erosion_lines(runs, profiles, tangled):
    sph_volume = {}  # velocity → (r, crater volume) of the finest SPH run
    for _, run, rec in runs:
        vol = crater_volume(*profiles[run]) if rec["method"] == "sph" else None
        v = rec["velocity_m_s"]
        if vol is not None and rec["resolution"] >= sph_volume.get(v, (0, None))[0]:
            sph_volume[v] = (rec["resolution"], vol)
    lines = ["", "## What the FEM's erosion removed", "",
             "Eroded elements at the run's end, their volume of revolution in the initial mesh; "
             "\"down to\": the deepest initial point of an eroded substrate element below the original "
             "surface, \"over x0\" its initial radii; the last column sets the eroded substrate volume "
             "against the crater volume of the finest SPH run at the same velocity (the FEM's own "
             "cannot be read where erosion took the surface points under the particle).", "",
             "| set | v [m/s] | r | crater depth [µm] | substrate elements | substrate volume [µm³] "
             "| down to [µm] | over x0 [µm] | first at [ns] | particle elements | particle volume [µm³] "
             "| substrate eroded / SPH crater volume |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for label, run, rec in runs:
        e = eroded_elements(run) if rec["method"] == "fem" else None
        if e is None:
            continue
        s, p, v = e[1], e[0], rec["velocity_m_s"]
        ref = sph_volume.get(v)
        share = f"{100 * s['volume_um3'] / ref[1]:.0f} % (SPH r = {ref[0]})" if ref else "–"
        x0 = f"{s['x0_um'][0]:.1f}–{s['x0_um'][1]:.1f}" if "x0_um" in s else "–"
        first = "–" if s["first_s"] is None else f"{s['first_s'] * 1e9:.0f}"
        lines.append(f"| {run_label(label, rec, tangled.get(run))} | {v:.0f} | {rec['resolution']} | "
                     f"{1e6 * rec['crater_depth_m']:.3f} | {s['elements']} | {s['volume_um3']:.0f} | "
                     f"{fmt(s.get('deepest_um'))} | {x0} | {first} | {p['elements']} | {p['volume_um3']:.0f} | {share} |")
    return lines


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--csbench", required=True, help="the csbench binary (its `measure` command)")
    ap.add_argument("--deck", required=True, help="the case deck the runs were made with")
    ap.add_argument("--set", action="append", default=[], metavar="K=V", help="the runs' deck overrides")
    ap.add_argument("--run", action="append", required=True, metavar="LABEL=DIR")
    ap.add_argument("--out", required=True)
    ap.add_argument("--title", default="")
    a = ap.parse_args()
    runs = []
    for spec in a.run:
        label, _, path = spec.partition("=")
        for run, rec in csbench_runs.find_runs([path]):
            if rec.get("status") == "ok":
                runs.append((label, run, rec))
    runs.sort(key=lambda t: (t[2]["velocity_m_s"], t[2]["method"] != "sph", t[0], t[2]["resolution"]))
    # A run whose particle went through the substrate's surface by its end is
    # no impact of two solids: its record says tangled (the agreement table's tangled‡).
    tangled = {run: csbench_runs.validity(rec)["tangled"] for _, run, rec in runs}
    measured = {run: measure_frames(a.csbench, a.deck, a.set, run) for _, run, _ in runs}
    through = {run: through_cell(rows) for run, rows in measured.items()}
    profiles = {run: top_surface(a.csbench, a.deck, a.set, run) for _, run, _ in runs}
    for run, (x0, x, y, _) in profiles.items():
        # The profile's points are the crater's: its deepest is the measured crater depth.
        got, want = max(0.0, -y.min()) if len(y) else 0.0, measured[run][-1]["crater_depth_m"] / UM
        if abs(got - want) > 1e-9 * max(want, 1.0):
            raise SystemExit(f"crater_study.py: {run}: profile's deepest point {got} µm, crater depth {want} µm")
    lines = [f"# The crater, SPH against FEM{': ' + a.title if a.title else ''}", "",
             "`scripts/crater_study.py` over each run's frames. The FEM erodes an element when it "
             "folds or its stable step collapses (cs/fem/erosion.hpp); SPH removes nothing. Volumes "
             "are of revolution (RZ). tangled‡: the record's tangled, particle material more than half "
             "a spacing inside the substrate at the end (cs/impact/run_validity.hpp); its numbers "
             "are no impact's.", ""]
    lines += history_lines(runs, measured, tangled, through)
    lines += peak_ladder_lines(runs, measured, tangled)
    lines += profile_lines(runs, profiles, tangled)
    lines += erosion_lines(runs, profiles, tangled)
    with open(a.out, "w", encoding="utf-8") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
