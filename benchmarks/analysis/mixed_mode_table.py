"""The deposition threshold with a mixed-mode cohesive law (the threshold study):
sigma_c*(v) per method and resolution from the bisection directories of
`scripts/make_results.sh mixed_mode`, its change between the two finest
resolutions and between the methods, the spread of a small perturbation
ensemble (gap +-1 %, velocity +-0.5 %) at one resolution and velocity, the
no-cohesion COR with the ratio of each run's energy error to its rebound
energy COR^2 E0, the deposition window each sigma_c*(v) gives at a few
tractions, and the cost of every ladder. Writes results/mixed_mode.{md,png}.

Usage: python3 -m benchmarks.analysis.mixed_mode_table --ladder sph=runs/mixed_mode_rz --ladder fem=DIR
         [--ensemble sph:gap-1%=DIR ...] [--no-cohesion LABEL=DIR ...]
         [--no-cohesion-variant LABEL=DIR ...] --out results
"""
import argparse
import math
import os

from . import csbench_runs
from .derived import bracket_estimate, richardson


def estimate(row):
    """(estimate, text) of a threshold.json row [MPa]."""
    if row["lo_MPa"] is None:
        lo, hi = row["range_MPa"]
        if row["state"].startswith("always bonded"):
            return None, f"< {lo:g} (bonded at {lo:g})"
        if row["state"].startswith("never bonded"):
            return None, f"> {hi:g} (rebounds at {hi:g})"
        return None, row["state"]
    lo, hi = row["lo_MPa"], row["hi_MPa"]
    est = bracket_estimate(lo, hi)
    note = "" if row["monotone"] else " (not monotone)"
    return est, f"{est:.0f} [{lo:.1f}, {hi:.1f}]{note}"


def rows_of(directory):
    """{(resolution, velocity): row} of a threshold directory."""
    t = csbench_runs.read_threshold(directory)
    return {(r["resolution"], r["velocity_m_s"]): r for r in t["rows"]}


def cost(directory):
    """(runs, wall seconds, failed runs) of every run under a threshold directory."""
    runs = csbench_runs.threshold_runs(directory)
    failed = sum(1 for _, _, rec in runs if rec.get("status") != "ok")
    return len(runs), sum(rec.get("wall_s", 0.0) for _, _, rec in runs), failed


def pct(a, b):
    return "" if a is None or b is None else f"{100.0 * (a / b - 1.0):+.0f} %"


def spread(values):
    """Half the range relative to the mean [%], None for fewer than two."""
    v = [x for x in values if x is not None]
    if len(v) < 2:
        return None
    return 50.0 * (max(v) - min(v)) / (sum(v) / len(v))


GC_PER_SIGMA_DELTA = {"dugdale": 1.0, "bilinear": 0.5, "exponential": 2.718281828459045}


def law_of(directory):
    """The cohesive law a threshold directory's runs used (the deck's: dugdale)."""
    sets = csbench_runs.read_threshold(directory)["sets"]
    return next((x.split("=", 1)[1] for x in sets if x.startswith("cohesion.law=")), "dugdale")


def end_of_loading(series):
    """Index of the first sample at which the particle stops moving down."""
    vy = series["particle_com_vy"]
    for i in range(1, len(vy)):
        if vy[i] >= 0.0:
            return i
    return len(vy) - 1


def energy_ratio_lines(ladders, no_cohesion, sets, delta_c):
    """At the threshold: the bonds' work of separation Gc A (A the bonded area
    when the particle stops moving down, in the bonded run at the bracket's
    top) against the rebound energy COR² E0 of the same impact without
    cohesion."""
    rebound = {}
    for item in no_cohesion:
        label, d = item.split("=", 1) if "=" in item else ("deck", item)
        if label != "deck":
            continue
        for run, rec in csbench_runs.find_runs([d]):
            if not rec.get("cohesion") and rec.get("status") == "ok":
                rebound[(rec["method"], rec["resolution"], rec["velocity_m_s"])] = \
                    csbench_runs.validity(rec)["rebound_energy"]
    out = ["", "## At the threshold: work of separation against the rebound energy", "",
           f"Gc = k σc* δc (k = 1 dugdale, 1/2 bilinear, e exponential; δc = {delta_c * 1e6:g} µm) "
           "at the bracket's top; A the bonded area when the particle stops moving down (series "
           "`bonded_area`, the bonded run at the top; per unit depth in plane strain); rebound "
           "energy COR² E0 without cohesion.", "",
           "| ladder | r | v [m/s] | A [µm² in RZ; µm of length per unit depth in plane strain] | "
           "Gc A [J; J/m in plane strain] | COR² E0 [J; J/m] | Gc A / COR² E0 |",
           "|---|---|---|---|---|---|---|"]
    for label, (d, rows) in ladders.items():
        method = label.split()[0]
        law = law_of(d)
        # Plane strain: the area per unit depth (1 m) is the bonded length.
        rz = "case.geometry=axisymmetric" in csbench_runs.read_threshold(d)["sets"]
        area_scale = 1e12 if rz else 1e6
        for (r, v), row in sorted(rows.items()):
            if row["hi_MPa"] is None:
                continue
            top = [x for x in row["runs"] if x["sigma_MPa"] == row["hi_MPa"]]
            runs = csbench_runs.find_runs([top[0]["run"]]) if top else []
            if not runs:
                continue
            series = csbench_runs.read_series(runs[0][0])
            area = series["bonded_area"][end_of_loading(series)] if "bonded_area" in series else None
            if area is None:
                continue
            work = GC_PER_SIGMA_DELTA[law] * row["hi_MPa"] * 1e6 * delta_c * area
            reb = rebound.get((method, r, v))
            ratio = f"{work / reb:.2f}" if reb else ("held without cohesion" if reb == 0.0 else "")
            out.append(f"| {label} | {r} | {v:g} | {area * area_scale:.0f} | {work:.3g} | "
                       f"{'' if reb is None else f'{reb:.3g}'} | {ratio} |")
    return out


def threshold_table(ladders):
    """Markdown lines: σc* per velocity, method and resolution, each ladder
    step's change and the methods' difference at their finest common r."""
    lines = []
    res = {m: sorted({k[0] for k in rows}) for m, (_, rows) in ladders.items()}
    velocities = sorted({k[1] for _, rows in ladders.values() for k in rows})
    head = ["v [m/s]"] + [f"{m} r = {r}" for m in ladders for r in res[m]]
    # Each step of each method's ladder, and the methods at the finest common resolution.
    steps = [(m, lo, hi) for m in ladders for lo, hi in zip(res[m], res[m][1:])]
    head += [f"{m} r = {hi} vs {lo}" for m, lo, hi in steps]
    three = [m for m in ladders if len(res[m]) >= 3]
    head += [f"{m} order p, Richardson [MPa]" for m in three]
    common = sorted(set.intersection(*(set(r) for r in res.values()))) if res else []
    # Two ladders of different methods: their difference (two laws of one method are not compared).
    compare = len(ladders) == 2 and common and len({m.split()[0] for m in ladders}) == 2
    if compare:
        m0, m1 = list(ladders)
        head.append(f"{m0} vs {m1} at r = {common[-1]}")
    lines += ["| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    for v in velocities:
        cells, est = [f"{v:g}"], {}
        for m, (_, rows) in ladders.items():
            for r in res[m]:
                row = rows.get((r, v))
                e, text = estimate(row) if row else (None, "")
                est[(m, r)] = e
                cells.append(text)
        cells += [pct(est[(m, hi)], est[(m, lo)]) for m, lo, hi in steps]
        for m in three:
            pts = [(1.0 / r, est[(m, r)]) for r in res[m][-3:] if est[(m, r)] is not None]
            if len(pts) < 3:
                cells.append("")
                continue
            order, value = richardson(*zip(*pts))
            cells.append(value if order is None else f"{order:.1f}, {value:.0f}")
        if compare:
            cells.append(pct(est[(m0, common[-1])], est[(m1, common[-1])]))
        lines.append("| " + " | ".join(cells) + " |")

    return lines


def window_value(row):
    """σc* of a row for reading a window: the bracket's estimate, or the range's
    end the bisection stopped at (bonded at its low end: σc* is below it; rebounds
    at its high end: above it)."""
    e, _ = estimate(row)
    if e is None and row["lo_MPa"] is None:
        lo, hi = row["range_MPa"]
        if row["state"].startswith("always bonded"):
            return lo
        if row["state"].startswith("never bonded"):
            return hi
    return e


def window_text(curve, sigma):
    """The velocities of a σc*(v) curve [(v, estimate)] where it lies below
    sigma (the particle stays), as intervals with their edges interpolated
    linearly between grid velocities; "<" / ">" mark an interval open at the
    grid's end, "" none (rebounds at every v)."""
    pts = [(v, e) for v, e in sorted(curve) if e is not None]
    if not pts:
        return "n/a"
    pieces, start = [], None
    for i, (v, e) in enumerate(pts):
        below = e <= sigma * (1.0 + 1e-4)  # the bracket's midpoint, rounded, on σc holds
        if below and start is None:
            if i == 0:
                start = f"< {v:g}"
            else:
                v0, e0 = pts[i - 1]
                start = f"{v0 + (sigma - e0) * (v - v0) / (e - e0):.0f}"
        if not below and start is not None:
            v0, e0 = pts[i - 1]
            pieces.append(f"{start} to {v0 + (sigma - e0) * (v - v0) / (e - e0):.0f}")
            start = None
    if start is not None:
        pieces.append(f"{start} to > {pts[-1][0]:g}")
    return ", ".join(pieces) if pieces else "none"


def default_tractions(ladders):
    """Half, once and twice the median σc* of all the ladders' brackets [MPa],
    each rounded to a 1-1.5-2-2.5-3-4-5-6-8 step of its decade."""
    values = sorted(e for _, rows in ladders.values() for row in rows.values()
                    if (e := estimate(row)[0]) is not None)
    if not values:
        return []
    median = values[len(values) // 2]

    def nice(x):
        decade = 10.0 ** math.floor(math.log10(x))
        return decade * min((1, 1.5, 2, 2.5, 3, 4, 5, 6, 8, 10), key=lambda m: abs(m * decade - x))

    return [nice(0.5 * median), nice(median), nice(2.0 * median)]


def window_lines(ladders, tractions):
    """Markdown lines: the deposition window [m/s] each ladder's σc*(v) gives at
    the tractions asked for (the critical and maximum velocity at a given
    σc)."""
    head = ["ladder"] + [f"σc = {t:g} MPa" for t in tractions]
    lines = ["", "## The deposition window at a given traction", "",
             "Where σc*(v) < σc the particle stays: the window [m/s] of each ladder at half, once and "
             "twice the ladders' median σc* (rounded), "
             "its edges (the critical and maximum velocity) interpolated linearly in v between the grid's "
             "velocities; \"< 500\" and \"> 1000\": open at the grid's end. A point bonded at the bisection's "
             "lowest traction counts as σc* = that traction; a σc* equal to σc counts as "
             "holding.", "",
             "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
    rungs = 0
    for m, (_, rows) in ladders.items():
        for r in sorted({k[0] for k in rows}):
            curve = [(v, window_value(row)) for (rr, v), row in rows.items() if rr == r]
            if len(curve) < 4:
                continue  # the finest rungs (three velocities) are too coarse in v for a window
            lines.append(f"| {m} r = {r} | " + " | ".join(window_text(curve, t) for t in tractions) + " |")
            rungs += 1
    return lines if rungs else []  # no rung has the velocities a window needs


def plot(ladders, contrast, path):
    """σc*(v) of every ladder (the bracket as an error bar), the seed's law dashed."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(7, 4.5))
    markers = {"sph": "o", "fem": "s"}
    for group, style in ((ladders, "-"), (contrast, "--")):
        for m, (_, rows) in group.items():
            for r in sorted({k[0] for k in rows}):
                pts = sorted((v, row) for (rr, v), row in rows.items() if rr == r and row["lo_MPa"] is not None)
                if not pts:
                    continue
                v = [p[0] for p in pts]
                est = [estimate(p[1])[0] for p in pts]
                err = [[e - p[1]["lo_MPa"] for e, p in zip(est, pts)], [p[1]["hi_MPa"] - e for e, p in zip(est, pts)]]
                label = f"{m} r = {r}" + (" (seed law)" if style == "--" else "")
                line = ax.errorbar(v, est, yerr=err, linestyle=style, marker=markers.get(m.split()[0], "^"),
                                   capsize=2, label=label)
                # Bonded at the bisection's lowest traction: σc* is below it (a downward triangle).
                below = [(vv, row["range_MPa"][0]) for (rr, vv), row in rows.items()
                         if rr == r and row["lo_MPa"] is None and row["state"].startswith("always bonded")]
                if below:
                    ax.plot(*zip(*sorted(below)), "v", color=line[0].get_color(), markersize=8)
    ax.set_xlabel("impact velocity [m/s]")
    ax.set_ylabel("threshold traction σc* [MPa]")
    ax.set_yscale("log")
    ax.set_title("σc*(v), bracket as error bar; ▼ bonded at the lowest traction tried", fontsize=9)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=7, ncol=2)
    fig.tight_layout()
    fig.savefig(path, dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ladder", action="append", default=[], metavar="LABEL=DIR",
                    help="a threshold ladder; LABEL starts with its method (sph, fem)")
    ap.add_argument("--ensemble", action="append", default=[], metavar="METHOD:LABEL=DIR")
    ap.add_argument("--contrast", action="append", default=[], metavar="METHOD=DIR",
                    help="ladders of the seed's law, for contrast")
    ap.add_argument("--no-cohesion", nargs="*", default=[], metavar="LABEL=DIR",
                    help="sweeps without cohesion; LABEL names the ensemble member (default: deck)")
    ap.add_argument("--no-cohesion-variant", action="append", default=[], metavar="LABEL=DIR",
                    help="sweeps without cohesion under other numerics: listed, not in the spread")
    ap.add_argument("--ensemble-velocity", type=float, default=700.0,
                    help="the ladder velocity the ensemble perturbs [m/s]")
    ap.add_argument("--delta-c", type=float, default=0.2e-6, help="the deck's critical opening [m]")
    ap.add_argument("--out", default="results")
    ap.add_argument("--name", default="mixed_mode", help="the table's file name, without .md")
    ap.add_argument("--window-tractions", default="",
                    help="tractions [MPa] at which to read the deposition window off each σc*(v) "
                         "(default: half, once and twice the ladders' median σc*, rounded)")
    a = ap.parse_args()

    ladders = {}
    for item in a.ladder:
        method, d = item.split("=", 1)
        ladders[method] = (d, rows_of(d))
    lines = ["# Deposition threshold with a mixed-mode cohesive law", ""]
    sets = sorted({s for d, _ in ladders.values() for s in csbench_runs.read_threshold(d)["sets"]})
    lines += ["Threshold cohesive traction σc*(v) [MPa] by bisection in the traction "
              "(`scripts/traction_threshold.py`; estimate = the bracket's midpoint; the particle "
              "rebounds at the bracket's low end and stays at its high end). Deck: the seed case "
              "(plane strain unless `case.geometry` says otherwise) with "
              + ", ".join(f"`{s}`" for s in sets) + ".", ""]

    lines += threshold_table(ladders)
    tractions = ([float(t) for t in a.window_tractions.split(",")] if a.window_tractions
                 else default_tractions(ladders))
    lines += window_lines(ladders, tractions)
    contrast = {}
    if a.contrast:
        for item in a.contrast:
            method, d = item.split("=", 1)
            contrast[method] = (d, rows_of(d))
        csets = sorted({x for d, _ in contrast.values() for x in csbench_runs.read_threshold(d)["sets"]})
        lines += ["", "## The seed's law beside it", "",
                  "The same bisection with the seed deck's own law (Dugdale–Barenblatt, no shear, "
                  "SPH bond length dx): " + ", ".join(f"`{x}`" for x in csets) + ".", ""]
        lines += threshold_table(contrast)

    if a.ensemble:
        lines += ["", "## Noise floor: perturbation ensemble", "",
                  "σc* of the same impact with the gap ±1 % and the velocity ±0.5 %; the spread is "
                  "half the range over the ensemble (the unperturbed ladder point included) "
                  "relative to its mean. A difference below twice it is not a difference.", "",
                  "| method | r | v [m/s] | member | σc* [MPa] |", "|---|---|---|---|---|"]
        by_method = {}
        for item in a.ensemble:
            key, d = item.split("=", 1)
            method, label = key.split(":", 1)
            for (r, v), row in sorted(rows_of(d).items()):
                e, text = estimate(row)
                by_method.setdefault((method, r), []).append(e)
                lines.append(f"| {method} | {r} | {v:g} | {label} | {text} |")
        for (method, r), values in sorted(by_method.items()):
            row = ladders[method][1].get((r, a.ensemble_velocity)) if method in ladders else None
            members = values + ([estimate(row)[0]] if row else [])
            open_ = sum(1 for x in members if x is None)
            s = spread(members)
            if open_:
                text = f"n/a: {open_} of {len(members)} members not bracketed (outside the range)"
            elif len(set(members)) == 1:
                text = "below the bracket: every member in the same bracket"
            else:
                text = f"±{s:.1f} %"
            lines.append(f"| {method} | {r} | | **spread** | {text} |")

    if a.no_cohesion or a.no_cohesion_variant:
        lines += ["", "## Without cohesion: COR, and the energy error against the rebound energy", "",
                  "The bond balances the rebound energy COR² E0; a run whose energy error is not well "
                  "below it cannot resolve the threshold.", "",
                  "| method | r | v [m/s] | member | COR | energy error [% of E0] | COR² E0 [% of E0] | error / COR² E0 |",
                  "|---|---|---|---|---|---|---|---|"]
        recs = []
        variants = set()  # labels of other numerics: listed, not in the COR spread
        for item, variant in [(x, False) for x in a.no_cohesion] + [(x, True) for x in a.no_cohesion_variant]:
            label, d = item.split("=", 1) if "=" in item else ("deck", item)
            if variant:
                variants.add(label)
            for _, rec in csbench_runs.find_runs([d]):
                if not rec.get("cohesion") and rec.get("status") == "ok":
                    recs.append((rec["method"], rec["resolution"], rec["velocity_m_s"], label, rec))
        for method, r, v, label, rec in sorted(recs, key=lambda t: t[:4]):
            cor, err = rec["cor"], rec["energy"]["total_error_rel"]
            verdict = csbench_runs.validity(rec)
            rebound, e0 = verdict["rebound_energy"], verdict["initial_energy"]
            ratio = csbench_runs.error_over_rebound(rec)
            lines.append(f"| {method} | {r} | {v:g} | {label} | {cor:.4f} | {100 * err:.2f} | "
                         f"{100 * rebound / e0:.2f} | {ratio:.2f} |")
        cors = {}  # the members near the ensemble velocity (±0.5 % of it)
        for method, r, v, label, rec in recs:
            if label not in variants and abs(v / a.ensemble_velocity - 1.0) < 0.006:
                cors.setdefault((method, r), []).append(rec["cor"])
        for (method, r), values in sorted(cors.items()):
            s_cor = spread(values)
            if len(values) > 2 and s_cor is not None:
                lines.append(f"| {method} | {r} | | **COR spread** | ±{s_cor:.1f} % | | | |")

    lines += energy_ratio_lines(ladders, a.no_cohesion, sets, a.delta_c)
    lines += ["", "## Cost", "", "Wall times are those of 1-thread runs that shared the 2-core "
              "machine with one or two others (and, for part of the time, a build): for orientation.", "",
              "| ladder | runs | failed | wall [min, sum of 1-thread runs] |", "|---|---|---|---|"]
    for label, d in [(m, d) for m, (d, _) in ladders.items()] + \
                    [(item.split("=", 1)[0], item.split("=", 1)[1]) for item in a.ensemble] + \
                    [("seed law " + item.split("=", 1)[0], item.split("=", 1)[1]) for item in a.contrast]:
        n, wall, failed = cost(d)
        lines.append(f"| {label} (`{d}`) | {n} | {failed} | {wall / 60:.1f} |")
    os.makedirs(a.out, exist_ok=True)
    path = os.path.join(a.out, a.name + ".md")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    plot(ladders, contrast, os.path.join(a.out, a.name + ".png"))
    print(f"wrote {path} and {a.name}.png")


if __name__ == "__main__":
    main()
