"""The threshold report of `sweep_figures threshold`: the threshold
cohesive traction of deposition sigma_c*(v) per resolution and method, from
the bisection directories of traction_threshold.py, with a
Richardson extrapolation per velocity, the windows it implies at fixed
tractions, and the bonds' work of separation against the rebound energy
(threshold.md, threshold.png).

Debian's python3-matplotlib and python3-numpy only.
"""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import csbench_runs as runs_io  # noqa: E402
from .derived import bracket_estimate, richardson, turn_around, write  # noqa: E402


def window_at(traction, velocities, estimates):
    """Velocities where the threshold estimate lies below `traction`, as
    maximal runs of the sampled velocities (the window a fixed-traction sweep
    sees at this sampling)."""
    runs, current = [], []
    for v, s in zip(velocities, estimates):
        if s is not None and s < traction:
            current.append(v)
        elif current:
            runs.append((current[0], current[-1]))
            current = []
    if current:
        runs.append((current[0], current[-1]))
    return runs


def threshold_estimate(row):
    """Midpoint of a row's bracket [MPa], None without a bracket."""
    if row is None or row["lo_MPa"] is None:
        return None
    return bracket_estimate(row["lo_MPa"], row["hi_MPa"])


def threshold_tables(t, tractions):
    """Markdown lines of one threshold directory: sigma_c* per velocity and
    resolution with the spread and a Richardson extrapolation, then the
    windows read off at `tractions`."""
    by_res = {}
    for row in t["rows"]:
        by_res.setdefault(row["resolution"], {})[row["velocity_m_s"]] = row
    resolutions = sorted(by_res)
    velocities = sorted({v for rows in by_res.values() for v in rows})
    head = "| v [m/s] | " + " | ".join(f"r = {r}" for r in resolutions) + \
        " | spread over r | observed order p | Richardson extrapolation [MPa] |"
    lines = [head, "|" + "---|" * (len(resolutions) + 4)]
    for v in velocities:
        cells, values = [], []
        for r in resolutions:
            row = by_res[r].get(v)
            e = threshold_estimate(row)
            if e is None:
                state = "n/a" if row is None else row["state"]
                lo, hi = (row or {}).get("range_MPa", [None, None])
                if state.startswith("always bonded") and lo is not None:
                    state = f"< {lo:g} (bonded at {lo:g})"
                elif state.startswith("never bonded") and hi is not None:
                    state = f"> {hi:g} (rebounds at {hi:g})"
                cells.append(state)
                continue
            values.append((r, e))
            flag = "" if row["monotone"] else " (not monotone)"
            if row["state"] != "bracketed":  # e.g. a failed midpoint left the bracket wide
                flag += " (" + row["state"].split(": ")[0] + ")"
            cells.append(f"{e:.1f} [{row['lo_MPa']:.4g}, {row['hi_MPa']:.4g}]{flag}")
        spread = "n/a"
        if len(values) >= 2:
            es = [e for _, e in values]
            spread = f"{min(es):.1f}-{max(es):.1f} (±{50 * (max(es) - min(es)) / np.mean(es):.0f} %)"
        order, limit = "n/a", "n/a"
        if len(values) >= 3:
            last = values[-3:]
            p, fx = richardson([1.0 / r for r, _ in last], [e for _, e in last])
            if p is not None and fx <= 0.0:  # a traction cannot be negative: not asymptotic
                p, fx = None, f"extrapolates to {fx:.1f} MPa"
            order, limit = (f"n/a ({fx})", "n/a") if p is None else (f"{p:.2f}", f"{fx:.1f}")
        lines.append(f"| {v:g} | " + " | ".join(cells) + f" | {spread} | {order} | {limit} |")
    lines += ["", "The deposition window a fixed-traction sweep would see at these velocities "
              "(σc*(v) < σc):", "",
              "| traction | " + " | ".join(f"r = {r}" for r in resolutions) + " |",
              "|---|" + "---|" * len(resolutions)]
    for traction in tractions:
        cells = []
        for r in resolutions:
            w = window_at(traction, velocities, [threshold_estimate(by_res[r].get(v)) for v in velocities])
            cells.append(", ".join(f"{lo:g}-{hi:g}" for lo, hi in w) or "none")
        lines.append(f"| {traction:g} MPa | " + " | ".join(cells) + " |")
    return by_res, lines


def threshold_energy_lines(t, no_cohesion_dirs, delta_c):
    """At the threshold: the bonded length at the end of loading in the bonded
    run at the bracket's top, the bonds' work of separation σc* δc L, and its
    ratio to the rebound energy of the same impact without cohesion."""
    rebound = {}
    for d in no_cohesion_dirs:
        for run, rec in runs_io.find_runs([d]):
            if rec["status"] == "ok" and not rec["cohesion"]:
                # ½ m v_reb² = COR² E0, the record's rebound energy
                rebound[(rec["method"], rec["resolution"], rec["velocity_m_s"])] = \
                    runs_io.validity(rec)["rebound_energy"]
    method = t.get("method", "sph")
    lines = ["", f"At the threshold, {method.upper()}: bonded length L at the end of loading (bonded run at the "
             "bracket's top), the bonds' work of separation W = σc* δc L (δc = "
             f"{delta_c * 1e6:g} µm) and its ratio to the rebound energy ½ m v_reb² of the same impact "
             "without cohesion (where that run exists):", "",
             "| v [m/s] | resolution | L [µm] | W [J/m] | rebound energy [J/m] | W / rebound energy |",
             "|---|---|---|---|---|---|"]
    for row in sorted(t["rows"], key=lambda r: (r["velocity_m_s"], r["resolution"])):
        e = threshold_estimate(row)
        if e is None:
            continue
        top = [x for x in row["runs"] if x["sigma_MPa"] == row["hi_MPa"]]
        ta = turn_around(top[0]["run"]) if top else None
        if ta is None:
            continue
        work = e * 1e6 * delta_c * ta[1]
        reb = rebound.get((method, row["resolution"], row["velocity_m_s"]))
        lines.append(f"| {row['velocity_m_s']:g} | {row['resolution']} | {ta[1] * 1e6:.1f} | {work:.3g} | "
                     + (f"{reb:.3g} | {work / reb:.2f} |" if reb else "n/a | n/a |"))
    if len(lines) == 6:  # no run of this method records a bonded length
        return ["", f"At the threshold, {method.upper()}: no bonded length in the time series."]
    return lines


def cmd_threshold(a):
    """sigma_c*(v) per resolution, one section per THRESHOLD_DIR (e.g. one per
    method): tables (threshold.md) and all curves in one plot (threshold.png)."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    sections, tolerances = [], set()
    for n, d in enumerate(a.dirs):
        t = runs_io.read_threshold(d)
        method = t.get("method", "sph")
        tolerances.update(row.get("tolerance_MPa", t.get("tolerance_MPa")) for row in t["rows"])
        by_res, lines = threshold_tables(t, a.tractions)
        lines += threshold_energy_lines(t, a.no_cohesion, a.delta_c)
        sections += [f"## {method.upper()} (`{d}`)", ""] + lines + [""]
        resolutions = sorted(by_res)
        for k, r in enumerate(resolutions):
            vs, mids, errs = [], [], []
            for v in sorted(by_res[r]):
                row = by_res[r][v]
                e = threshold_estimate(row)
                if e is None:
                    continue
                vs.append(v + (k - 0.5 * (len(resolutions) - 1)) * 6.0 + 3.0 * n)  # side by side
                mids.append(e)
                errs.append(0.5 * (row["hi_MPa"] - row["lo_MPa"]))
            ax.errorbar(vs, mids, yerr=errs, marker="os^v"[n % 4], ls="-" if n == 0 else "--",
                        capsize=3, label=f"{method.upper()} D/dx = {r}")
    for traction in a.tractions:
        ax.axhline(traction, color="0.6", lw=0.8, ls=":")
    ax.set_xlabel("impact velocity [m/s]")
    ax.set_ylabel("threshold traction σc* [MPa]")
    ax.set_title("Deposition where σc > σc*(v) (bars: bisection brackets)", fontsize=9)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "threshold.png"), dpi=150)
    plt.close(fig)
    tol = "/".join(f"{x:g}" for x in sorted(tolerances))
    write(os.path.join(a.out, "threshold.md"),
          "Threshold cohesive traction of deposition σc*(v) [MPa], by bisection in the traction "
          f"(`scripts/traction_threshold.py`, brackets ≤ {tol} MPa; the estimate is the bracket's "
          "midpoint): the particle rebounds at the bracket's low end and stays bonded at its high "
          "end. 'not monotone': a rebound was also seen above the bracket. The spread is half the "
          "range over the resolutions, relative to their mean; the Richardson extrapolation uses "
          "the three finest resolutions.\n\n" + "\n".join(sections))
