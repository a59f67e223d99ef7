"""Derived numbers the tables share, and the atomic write of a table.

  richardson()      observed order and extrapolated value of three spacings
                    (generalised Richardson extrapolation)
  convergence()     a ladder's order and Richardson estimate of its three
                    finest resolutions, or the reason there is none
  bisect()          the root of a function (the observed order above)
  threshold(), bracket(), bracket_estimate()
                    the bisection of the cohesive traction between "rebounds"
                    and "bonded" (the threshold traction of deposition)
  turn_around()     a bonded run's intact bonds and bonded length at the end
                    of loading
  write()           a table written whole or not at all

Standard library and numpy.
"""
import os

import numpy as np

from . import csbench_runs
from .csbench_runs import COL_VY


# --- bisection ------------------------------------------------------------------

def bisect(g, lo, hi, iterations=200):
    """A root of g in [lo, hi] by bisection (the midpoint of the last
    interval), or None when g(lo) and g(hi) have the same sign."""
    if g(lo) * g(hi) > 0:
        return None
    for _ in range(iterations):
        mid = 0.5 * (lo + hi)
        if g(lo) * g(mid) <= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def bracket_estimate(lo, hi):
    """The estimate of a bracketed threshold: its midpoint (the next point
    the bisection would run)."""
    return 0.5 * (lo + hi)


def threshold(outcomes):
    """(lo, hi, monotone) of the bracket in `outcomes`, or None without one.

    outcomes: {sigma [MPa]: bonded (bool)} of the runs that succeeded. The
    bracket is the lowest rebound -> bonded change in traction: hi is the
    smallest bonded traction, lo the largest rebounding one below it."""
    bonded = [s for s, b in outcomes.items() if b]
    rebound = [s for s, b in outcomes.items() if not b]
    if not bonded:
        return None
    hi = min(bonded)
    below = [s for s in rebound if s < hi]
    if not below:
        return None
    return max(below), hi, len(below) == len(rebound)


def bracket(outcomes, lo_limit, hi_limit, start=None):
    """Next traction to run for one (resolution, velocity): (sigma, "bisect")
    inside the bracket, (sigma, "extend") towards a missing side, or
    (None, "always bonded" | "never bonded") at the range's limits. The first
    run is at `start` (default: the range's low end); extensions step by 1.5."""
    t = threshold(outcomes)
    if t:
        return bracket_estimate(t[0], t[1]), "bisect"
    if not outcomes:
        return (lo_limit if start is None else start), "extend"
    bonded = [s for s, b in outcomes.items() if b]
    if not bonded:
        top = max(outcomes)
        return (None, "never bonded") if top >= hi_limit else (min(hi_limit, top * 1.5), "extend")
    hi = min(bonded)
    return (None, "always bonded") if hi <= lo_limit else (max(lo_limit, hi / 1.5), "extend")


# --- convergence of a ladder -------------------------------------------------

# Adiabatic Johnson-Cook flow has no length scale: the shear band narrows with
# h, so its peak strain and temperature need not converge (a metric that cannot
# converge).
LOCALISING = {"max_eqps", "max_temperature_K"}


def richardson(h, f):
    """Observed order p and extrapolated f* from f_i = f* + C h_i^p at three
    spacings (any ratios; Roache 1998, generalised Richardson extrapolation).
    Returns (None, "non-monotone") when the three values are not monotone in h
    and (None, "not converging") when the differences do not shrink fast
    enough for any order p in [0.05, 8]."""
    (h1, f1), (h2, f2), (h3, f3) = sorted(zip(h, f), reverse=True)  # coarsest first
    if (f1 - f2) * (f2 - f3) <= 0:
        return None, "non-monotone"
    ratio = (f1 - f2) / (f2 - f3)

    def g(p):
        return (h1 ** p - h2 ** p) / (h2 ** p - h3 ** p) - ratio

    p = bisect(g, 0.05, 8.0)
    if p is None:
        return None, "not converging"
    C = (f2 - f3) / (h2 ** p - h3 ** p)
    return p, f3 - C * h3 ** p


def convergence(points, key, adiabatic=True):
    """(order, estimate or reason) of the three finest (resolution, value).
    A localising metric of an adiabatic ladder that does not converge is
    said to have no length scale; with heat conduction it has one."""
    pts = [(r, v) for r, v in sorted(points) if v is not None]
    if len(pts) < 3:
        return None, "fewer than three resolutions"
    top = pts[-3:]
    p, f = richardson([1.0 / r for r, _ in top], [v for _, v in top])
    if p is None:
        reason = {"not converging": "the changes shrink slower than order 0.05"}.get(f, f)
        if key in LOCALISING and adiabatic:
            reason += "; adiabatic localisation (no length scale)"
        return None, reason
    return p, f


# --- a run's series ------------------------------------------------------------

def turn_around(run_dir):
    """Series row where the particle's centre of mass stops moving down (the
    end of loading): (intact bonds, bonded length [m]); None without bonds."""
    s = csbench_runs.read_series(run_dir)
    if "bonded_length" not in s:
        return None
    k = int(np.argmax(s[COL_VY] >= 0.0)) if np.any(s[COL_VY] >= 0.0) else -1
    return int(s["intact_bonds"][k]), float(s["bonded_length"][k])


# --- output ----------------------------------------------------------------------

def write(path, text):
    """text into path by way of path.tmp: a reader sees the old table or the new one."""
    tmp = path + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, path)
