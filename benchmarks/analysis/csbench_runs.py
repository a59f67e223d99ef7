"""What the Python tools read of csbench's output, in one place.

Used by every module of benchmarks.analysis that reads runs (as
`from . import csbench_runs`).

Layout read here (written by `csbench run` / `csbench sweep`):

  RUN_DIR/summary.json   the result record (common/include/cs/io/result_record.hpp)
  RUN_DIR/series.csv     the time series (one column per quantity, "time" first)
  RUN_DIR/frames.h5      frames as groups frame_NNNNN (attribute "time";
                         datasets position, body, damage, temperature, bond ...)
  SWEEP_DIR/sweep.json   {"records": [...], "transitions": [...]}
  SWEEP_DIR/<run>/       one run directory per point of the sweep

  THRESHOLD_DIR/r<R>_v<V>/<sigma>MPa/   one `csbench sweep` per bisection point
  THRESHOLD_DIR/threshold.json          the brackets (benchmarks/analysis/traction_threshold.py)

What the tables derive from it (the bisections, the Richardson extrapolation)
is in derived.py.

Standard library and numpy; h5py only when a frame is read.
"""
import csv
import glob
import json
import math
import os
import re

import numpy as np

# The shared series columns: time [s], particle centre-of-mass velocity normal
# to the substrate [m/s], particle kinetic energy [J/m or J].
COL_TIME, COL_VY, COL_KE = "time", "particle_com_vy", "particle_kinetic"


# --- run discovery -----------------------------------------------------------

def _read_json(directory, name):
    with open(os.path.join(directory, name)) as f:
        return json.load(f)


def read_record(run_dir):
    """The result record of a run directory (its summary.json)."""
    return _read_json(run_dir, "summary.json")


def validity(rec):
    """The record's validity verdict, as the run decided it
    (cs/impact/run_validity.hpp): initial_energy (E0), rebound_energy (COR²
    E0), energy_error_over_rebound (None without a rebound), tangled and
    tangled_points, crater_lost and lost_top_points. None for a failed run
    that ended before its first step; an ok record without one was written by
    csbench 0.27 or older and raises (a sweep reruns it)."""
    v = rec.get("validity")
    if v is None and rec.get("status") == "ok":
        raise ValueError(f"the record of {rec.get('method')} v = {rec.get('velocity_m_s')} m/s, "
                         f"r = {rec.get('resolution')} has no validity verdict (csbench 0.27 or "
                         "older): run it again")
    return v


def error_over_rebound(rec):
    """The energy error over the rebound energy COR² E0: math.inf without a
    rebound, None without a verdict."""
    v = validity(rec)
    if v is None:
        return None
    x = v["energy_error_over_rebound"]
    return math.inf if x is None else x


# Directories csbench keeps beside a run directory DIR that are not runs:
# DIR.partial, DIR.failed, DIR.stale-<hash> (io::is_kept_aside in
# common/include/cs/io/result_record.hpp is the same rule).
KEPT_ASIDE = re.compile(r"(\.partial|\.failed)$|\.stale-")


def find_runs(paths, on_error=None):
    """[(run_dir, record)] of every path that is a run directory (has a
    summary.json) and, for the others, of their child run directories in name
    order. The records are the runs' own summary.json: nothing here re-derives
    the run-directory names a sweep chose. A record that cannot be read raises,
    or, with on_error, is reported as on_error(run_dir, exception) and skipped."""
    runs = []
    for p in paths:
        if os.path.isfile(os.path.join(p, "summary.json")):
            candidates = [p]
        else:
            candidates = sorted(os.path.join(p, d) for d in os.listdir(p)
                                if os.path.isfile(os.path.join(p, d, "summary.json"))
                                and not KEPT_ASIDE.search(d))
        for d in candidates:
            try:
                rec = read_record(d)
            except (OSError, ValueError) as e:
                if on_error is None:
                    raise
                on_error(d, e)
                continue
            runs.append((d, rec))
    return runs


def read_sweep(sweep_dir):
    """A sweep directory's sweep.json: {"records": [...], "transitions": [...]}."""
    return _read_json(sweep_dir, "sweep.json")


def sigma_name(sigma):
    """Directory name of a traction [MPa], stable under float formatting."""
    return f"{round(sigma, 4):g}MPa"


def point_dir(threshold_dir, resolution, velocity, sigma):
    """The sweep directory of one bisection point of a threshold directory."""
    return os.path.join(threshold_dir, f"r{resolution}_v{velocity:g}", sigma_name(sigma))


def threshold_runs(threshold_dir):
    """[(sigma [MPa], run_dir, record)] of the runs under a threshold
    directory's bisection points; unreadable records are skipped."""
    out = []
    for d in sorted(glob.glob(os.path.join(threshold_dir, "r*_v*", "*MPa"))):
        if os.path.isdir(d):
            sigma = float(os.path.basename(d)[:-3])
            out += [(sigma, run, rec) for run, rec in find_runs([d], on_error=lambda *_: None)]
    return out


def read_threshold(threshold_dir):
    """A threshold directory's threshold.json: {"method", "sets", "rows"}."""
    return _read_json(threshold_dir, "threshold.json")


# --- series and frames --------------------------------------------------------

def read_series(run_dir, required=True):
    """{column: numpy array} of a run's series.csv. Without one (no file, no
    rows or no time column) it raises, or returns None when not required."""
    path = os.path.join(run_dir, "series.csv")
    if not required and not os.path.isfile(path):
        return None
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if not rows or COL_TIME not in rows[0]:
        if not required:
            return None
        raise ValueError(f"{path}: no time series")
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]}


def read_frame(run_dir, fields, time=None, optional=(), required=True):
    """({field: array}, frame time [s]) of the frame in run_dir/frames.h5
    nearest `time`, or of the last frame when time is None. The `optional`
    fields are read where the frame has them. Without frames it raises, or
    returns None when not required."""
    path = os.path.join(run_dir, "frames.h5")
    if not os.path.isfile(path):
        if required:
            raise FileNotFoundError(path)
        return None
    import h5py
    with h5py.File(path, "r") as f:
        groups = sorted(g for g in f if g.startswith("frame_"))
        if not groups:
            if required:
                raise ValueError(f"{path}: no frames")
            return None
        if time is None:
            g = groups[-1]
        else:
            g = min(groups, key=lambda g: abs(float(f[g].attrs["time"]) - time))
        grp = f[g]
        data = {k: grp[k][...] for k in fields}
        data.update({k: grp[k][...] for k in optional if k in grp})
        return data, float(grp.attrs["time"])

