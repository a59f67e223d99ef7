"""Cross-method agreement at converged resolution: SPH against FEM
on the seed case without cohesion, from the resolution ladders of
`scripts/make_results.sh agreement`.

For every metric of the result record and every velocity it writes
  - the value per method and resolution, the observed order and the
    Richardson estimate where the three finest are monotone and converging,
    and "not converging" with the reason where they are not;
  - the SPH-FEM difference at the finest resolution of each, and the
    difference at each resolution both methods ran (its trend);
  - the noise floor: the spread of a perturbation ensemble (gap +-1 %,
    velocity +-0.5 %) at one resolution, and the agreement target;
  - what drives a difference: per run, the energy eroded (FEM), the viscous
    work (SPH artificial viscosity, FEM bulk viscosity), the energy absorbed
    by the substrate's layer, the energy error against the rebound energy
    COR^2 E0; and one-at-a-time variants (a numerical parameter changed);
  - the cost of every ladder.
Writes OUT/NAME.md, OUT/NAME.csv and OUT/NAME.png.

Usage: python3 -m benchmarks.analysis.agreement_table --ladder sph=DIR [--ladder fem=DIR ...]
         [--ensemble LABEL=DIR ...] [--variant LABEL=DIR ...] --out results [--name agreement]
A ladder directory is a sweep directory (or several, repeated); ensemble and
variant directories are sweeps of the same case with one change each. An
ensemble label that begins with a method ("sph v±0.5%") takes only that
method's runs from its directory.
"""
import argparse
import csv
import math
import os
import sys

from . import csbench_runs, fem_interface_sheets
from .derived import convergence

# (record key, label, unit scale, unit, target relative difference or None)
METRICS = [
    ("flattening_ratio", "flattening", 1.0, "", 0.05),
    ("crater_depth_m", "crater depth", 1e6, "µm", 0.05),
    ("penetration_depth_m", "penetration", 1e6, "µm", None),
    ("contact_time_s", "contact time", 1e9, "ns", 0.15),
    ("cor", "COR", 1.0, "", 0.20),
    ("max_eqps", "max εp", 1.0, "", None),
    ("max_temperature_K", "max T", 1.0, "K", None),
]


def load_ladders(items):
    """{method: {(velocity, resolution): (run_dir, record)}} of the ok runs;
    a tangled FEM record carries "_thinnest", its thinnest interface element."""
    out = {}
    for item in items:
        method, d = item.split("=", 1)
        for run_dir, rec in csbench_runs.find_runs([d], on_error=lambda *_: None):
            if rec.get("method") == method and not rec.get("cohesion"):
                if tangled_points(rec) and method == "fem":  # why: how thin its interface elements got
                    rec["_thinnest"] = fem_interface_sheets.thinnest_interface(run_dir, rec)
                out.setdefault(method, {})[(rec["velocity_m_s"], rec["resolution"])] = (run_dir, rec)
    return out


def tangled_points(rec):
    """The particle points deep inside the substrate at the run's end (its
    record's validity verdict; 0 for a failed run without one)."""
    v = csbench_runs.validity(rec)
    return v["tangled_points"] if v else 0


def rebound_share(rec):
    """The rebound energy COR² E0 over E0 (the record's)."""
    v = csbench_runs.validity(rec)
    return v["rebound_energy"] / v["initial_energy"]


def final_energies(run_dir, rec):
    """{column: value} of the series' last row and the record's E0."""
    s = csbench_runs.read_series(run_dir, required=False)
    if s is None:
        return None
    last = {k: float(v[-1]) for k, v in s.items()}
    last["E0"] = csbench_runs.validity(rec)["initial_energy"]
    return last


def rel(a, b):
    return None if a is None or b is None or b == 0 else a / b - 1.0


def fmt_pct(x, digits=0):
    return "" if x is None else f"{100.0 * x:+.{digits}f} %"


def pct_cell(x, prefix, digits):
    return "" if x is None else f"{prefix}{100.0 * x:.{digits}f} %"


def crater_lost(rec):
    """Whether the crater was read on what erosion left of the surface under
    the particle (the record's validity verdict): no measurement."""
    return csbench_runs.validity(rec)["crater_lost"]


def why_missing(rec):
    if rec is None:
        return ""
    if rec.get("status") != "ok":
        return "failed"
    if tangled_points(rec):
        return "tangled‡"
    return "lost†"


def value(rec, key):
    """The metric, or None where the run gives no measurement of it: failed;
    tangled (at its end the FEM mesh had particle nodes inside the substrate,
    so the bodies were no longer two solids in contact and no metric of the
    run is one of the impact); the crater lost."""
    if rec is None or rec.get("status") != "ok" or tangled_points(rec):
        return None
    if key == "crater_depth_m" and crater_lost(rec):
        return None
    return rec.get(key)


def conducts(rec):
    """Whether the run conducted heat (a material with k > 0 in its provenance)."""
    mats = (rec or {}).get("provenance", {}).get("materials", [])
    return any(m.get("thermal_conductivity", 0.0) > 0.0 for m in mats)


def last_change(points):
    """The relative change between the two finest resolutions with values."""
    pts = [(r, v) for r, v in sorted(points) if v is not None]
    if len(pts) < 2 or pts[-2][1] == 0:
        return ""
    return f" (last step {100.0 * (pts[-1][1] / pts[-2][1] - 1.0):+.1f} %)"


def spread(values):
    """Half the range over the mean (relative), None for fewer than two."""
    v = [x for x in values if x is not None]
    if len(v) < 2:
        return None
    mean = sum(v) / len(v)
    return 0.5 * (max(v) - min(v)) / abs(mean) if mean else None


def nominal(v, velocities):
    """The ladder velocity a perturbed member belongs to (within 1 %)."""
    best = min(velocities, key=lambda x: abs(x - v))
    return best if abs(best / v - 1.0) < 0.01 else None


def label_method(label):
    """The method an ensemble or variant label begins with ("sph v±0.5%"), or None."""
    words = label.split()
    return words[0] if words and words[0] in ("sph", "fem") else None


def ensemble_spreads(ladders, items):
    """{(method, velocity, resolution, key): relative spread} over the members
    of `items` (LABEL=DIR) and the unperturbed ladder run."""
    members = {}
    for item in items:
        label, d = item.split("=", 1)
        only = label_method(label)  # "sph v±0.5%": SPH's runs only
        for _, rec in csbench_runs.find_runs([d], on_error=lambda *_: None):
            m = rec.get("method")
            if only and m != only:
                continue
            vels = sorted({v for v, _ in ladders.get(m, {})})
            v0 = nominal(rec["velocity_m_s"], vels) if vels else None
            if v0 is not None and rec.get("status") == "ok":
                members.setdefault((m, v0, rec["resolution"]), []).append(rec)
    out = {}
    for (m, v0, r), recs in members.items():
        base = ladders[m].get((v0, r))
        all_recs = recs + ([base[1]] if base else [])
        for key, *_ in METRICS:
            out[(m, v0, r, key)] = spread([value(x, key) for x in all_recs])
        out[(m, v0, r, "members")] = len(all_recs)
    return out


def ladder_tables(ladders, velocities):
    lines = []
    for key, label, scale, unit, _ in METRICS:
        head = ["v [m/s]"]
        for m in sorted(ladders):
            rs = sorted({r for _, r in ladders[m]})
            head += [f"{m} r={r}" for r in rs] + [f"{m}: order p, Richardson"]
        lines += ["", f"### {label}" + (f" [{unit}]" if unit else ""), "",
                  "| " + " | ".join(head) + " |", "|" + "---|" * len(head)]
        for v in velocities:
            row = [f"{v:g}"]
            for m in sorted(ladders):
                rs = sorted({r for _, r in ladders[m]})
                pts, adiabatic = [], True
                for r in rs:
                    rec = ladders[m].get((v, r), (None, None))[1]
                    x = value(rec, key)
                    pts.append((r, x))
                    adiabatic = adiabatic and not conducts(rec)
                    row.append(f"{scale * x:.4g}" if x is not None else why_missing(rec))
                p, f = convergence(pts, key, adiabatic)
                row.append((f"{p:.2f}, {scale * f:.4g}" if p is not None else f"not converging: {f}")
                           + last_change(pts))
            lines.append("| " + " | ".join(row) + " |")
    return lines


def ladder_convergence(ladder, v, key):
    """(order, estimate or reason) of one method's ladder at velocity v."""
    rs = sorted({r for vv, r in ladder if vv == v})
    recs = [ladder[(v, r)][1] for r in rs]
    pts = [(r, value(rec, key)) for r, rec in zip(rs, recs)]
    return convergence(pts, key, adiabatic=not any(conducts(rec) for rec in recs))


def why_apart(ladders, v, key, fin):
    """What the measurements say of a difference, for the verdict: whether
    each method's ladder converges on the metric (the three finest, as in the
    ladder tables), a finer run left out as tangled, and, for the COR and the
    contact time, a run whose energy error exceeds the rebound energy COR² E0
    it would have to resolve."""
    notes = []
    estimate = {}  # the Richardson estimate of each ladder that converges
    for m in ("sph", "fem"):
        r_used = fin[m][0]
        if r_used is None:
            continue
        p, f = ladder_convergence(ladders[m], v, key)
        if p is None:
            notes.append(f"{m.upper()} not converging ({f})")
        else:
            estimate[m] = f
        finer = [r for (vv, r) in ladders[m] if vv == v and r > r_used]
        if finer and all(tangled_points(ladders[m][(v, r)][1]) for r in finer):
            thin = [t for r in finer if (t := ladders[m][(v, r)][1].get("_thinnest")) is not None]
            sheets = f", interface elements crushed to {min(thin):.2f} D/r" if thin else ""
            notes.append(f"{m.upper()} r = {', '.join(map(str, sorted(finer)))} tangled‡{sheets}")
        if key in ("cor", "contact_time_s"):
            x = energy_error_ratio(ladders[m][(v, r_used)][1])
            if x is not None and 1.0 < x < math.inf:  # no rebound: nothing to resolve
                notes.append(f"{m.upper()} energy error {x:.1f} × COR² E0")
    if len(estimate) == 2:
        notes.append("both converge: Richardson SPH/FEM − 1 = "
                     f"{fmt_pct(rel(estimate['sph'], estimate['fem']), 1)}")
    return "; ".join(notes)


def agreement_rows(ladders, velocities, spreads, spread_r):
    """One row per (metric, velocity): finest values, difference, trend, target."""
    rows = []
    common = sorted(set.intersection(*[{r for _, r in ladders[m]} for m in ("sph", "fem")]))
    for key, label, scale, unit, target in METRICS:
        for v in velocities:
            fin = {}
            for m in ("sph", "fem"):
                rs = [r for (vv, r) in ladders[m] if vv == v and value(ladders[m][(vv, r)][1], key) is not None]
                fin[m] = (max(rs), value(ladders[m][(v, max(rs))][1], key)) if rs else (None, None)
            d = rel(fin["sph"][1], fin["fem"][1])
            trend = {r: rel(value(ladders["sph"].get((v, r), (0, None))[1], key),
                            value(ladders["fem"].get((v, r), (0, None))[1], key)) for r in common}
            s = [spreads.get((m, v, spread_r, key)) for m in ("sph", "fem")]
            s = max([x for x in s if x is not None], default=None)
            tol = None if target is None else (max(target, 2.0 * s) if key == "cor" and s else target)
            verdict = "" if tol is None or d is None else ("meets" if abs(d) <= tol else "misses")
            why = why_apart(ladders, v, key, fin) if verdict else ""
            rows.append(dict(metric=label, key=key, velocity=v, scale=scale, unit=unit,
                             sph_r=fin["sph"][0], sph=fin["sph"][1], fem_r=fin["fem"][0], fem=fin["fem"][1],
                             diff=d, trend=trend, spread=s, target=tol, verdict=verdict, why=why))
    return rows, common


def driver_lines(ladders, velocities):
    lines = ["", "## What the energy says (finest run of each method)", "",
             "Shares of the impact energy E0 at the end of each run (series.csv): the viscous work "
             "(SPH artificial viscosity and stress, FEM bulk viscosity), the energy the FEM's eroded "
             "elements carried out and the particle mass they took, the energy the substrate's "
             "absorbing layer took; and the energy error against the rebound energy COR² E0 (a run "
             "whose error is not well below it cannot resolve its COR).", "",
             "| v [m/s] | method | r | viscous [% E0] | plastic [% E0] | eroded [% E0] | eroded particle mass [%] "
             "| absorbed [% E0] | energy error [% E0] | COR² E0 [% E0] | error / COR² E0 |",
             "|---|---|---|---|---|---|---|---|---|---|---|"]
    for v in velocities:
        for m in sorted(ladders):
            rs = [r for (vv, r) in ladders[m] if vv == v]
            if not rs:
                continue
            run_dir, rec = ladders[m][(v, max(rs))]
            e = final_energies(run_dir, rec)
            if e is None or rec.get("status") != "ok":
                continue
            E0 = e["E0"]
            err = rec["energy"]["total_error_rel"]
            ratio = error_ratio(rec)
            ke0 = 0.5 * v * v
            mass = E0 / ke0 if ke0 > 0 else float("nan")  # the particle's: E0 = ½ m v²
            ep = e.get("eroded_particle_mass", 0.0)
            mark = f" (tangled‡: {tangled_points(rec)} points)" if tangled_points(rec) else ""
            lines.append(f"| {v:g} | {m} | {max(rs)}{mark} | {100 * e['viscous'] / E0:.1f} | {100 * e['plastic'] / E0:.1f} | "
                         f"{100 * e['eroded'] / E0:.1f} | {100 * ep / mass:.2f} | {100 * e['absorbed'] / E0:.1f} | "
                         f"{100 * err:.2f} | {100 * rebound_share(rec):.3f} | {ratio} |")
    return lines


def energy_error_ratio(rec):
    """The energy error against the rebound energy COR² E0 (the record's):
    None without a verdict, inf without a rebound."""
    return csbench_runs.error_over_rebound(rec)


def error_ratio(rec):
    """energy_error_ratio as a cell."""
    x = energy_error_ratio(rec)
    return "" if x is None else ("∞ (no rebound)" if math.isinf(x) else f"{x:.2f}")


def variant_lines(ladders, items):
    """Each variant run against the ladder run of its method, velocity and
    resolution. An FEM variant is checked for tangling like a ladder run."""
    if not items:
        return []
    keys = [k for k, *_ in METRICS]
    lines = ["", "## Sensitivity: one numerical parameter changed", "",
             "Each row: the variant's value and its change against the ladder run of the same method, "
             "velocity and resolution (no change where that run gives no value: tangled‡, lost† or "
             "failed); the variant's energy error against its rebound energy COR² E0.", "",
             "| variant | method | r | v [m/s] | " + " | ".join(l for _, l, *_ in METRICS) +
             " | error / COR² E0 |",
             "|---|---|---|---|" + "---|" * (len(keys) + 1)]
    for item in items:
        label, d = item.split("=", 1)
        for run_dir, rec in sorted(csbench_runs.find_runs([d], on_error=lambda *_: None),
                                   key=lambda t: (t[1].get("method"), t[1].get("resolution"),
                                                  t[1].get("velocity_m_s"))):
            m, v, r = rec.get("method"), rec.get("velocity_m_s"), rec.get("resolution")
            base = ladders.get(m, {}).get((v, r))
            cells = []
            for key, _, scale, _, _ in METRICS:
                x, b = value(rec, key), value(base[1], key) if base else None
                change = rel(x, b)
                cells.append("" if x is None else f"{scale * x:.3g}" +
                             ("" if change is None else f" ({fmt_pct(change)})"))
            if rec.get("status") != "ok":
                cells = [f"failed: {rec.get('status')}"] + [""] * (len(keys) - 1)
            elif tangled_points(rec):
                n_deep = tangled_points(rec)
                cells = [f"tangled‡: {n_deep} point{'' if n_deep == 1 else 's'} deep"] + [""] * (len(keys) - 1)
            lines.append(f"| {label} | {m} | {r} | {v:g} | " + " | ".join(cells) +
                         f" | {error_ratio(rec) if rec.get('status') == 'ok' else ''} |")
    return lines


def cost_lines(ladders, extra):
    lines = ["", "## Cost", "", "1-thread runs; two ran at a time on the 2-core machine (one per core), "
             "sometimes beside a build: wall times are for orientation.", "",
             "| runs | method | r | count | steps (mean) | wall [s] (mean) | wall [min] (sum) |",
             "|---|---|---|---|---|---|---|"]
    for m in sorted(ladders):
        for r in sorted({r for _, r in ladders[m]}):
            recs = [rec for (v, rr), (_, rec) in ladders[m].items() if rr == r]
            walls = [x.get("wall_s", 0.0) for x in recs]
            steps = [x.get("n_steps", 0) for x in recs]
            lines.append(f"| ladder | {m} | {r} | {len(recs)} | {sum(steps) / len(steps):.0f} | "
                         f"{sum(walls) / len(walls):.0f} | {sum(walls) / 60:.1f} |")
    for item in extra:
        label, d = item.split("=", 1)
        only = label_method(label)
        found = [rec for _, rec in csbench_runs.find_runs([d], on_error=lambda *_: None)
                 if only is None or rec.get("method") == only]
        # A directory may hold runs of both methods and several resolutions: a row each.
        for m, r in sorted({(x.get("method"), x.get("resolution")) for x in found}):
            recs = [x for x in found if x.get("method") == m and x.get("resolution") == r]
            walls = [x.get("wall_s", 0.0) for x in recs]
            lines.append(f"| {label} | {m} | {r} | {len(recs)} | "
                         f"{sum(x.get('n_steps', 0) for x in recs) / len(recs):.0f} | "
                         f"{sum(walls) / len(walls):.0f} | {sum(walls) / 60:.1f} |")
    return lines


def plot(ladders, velocities, path, title):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    shown = [m for m in METRICS if m[0] != "penetration_depth_m"]
    fig, axes = plt.subplots(2, 3, figsize=(13, 7.2))
    styles = {"sph": ("o", "-"), "fem": ("s", "--")}
    for ax, (key, label, scale, unit, _) in zip(axes.flat, shown):
        for m in sorted(ladders):
            rs = sorted({r for _, r in ladders[m]})
            cmap = plt.get_cmap("Blues" if m == "sph" else "Oranges")
            for n, r in enumerate(rs):
                pts = [(v, value(ladders[m].get((v, r), (0, None))[1], key)) for v in velocities]
                pts = [(v, scale * x) for v, x in pts if x is not None]
                if pts:
                    marker, ls = styles.get(m, ("^", ":"))
                    ax.plot(*zip(*pts), marker=marker, ls=ls, ms=4,
                            color=cmap(0.4 + 0.6 * (n + 1) / len(rs)), label=f"{m} r={r}")
        ax.set_title(label + (f" [{unit}]" if unit else ""))
        ax.set_xlabel("impact velocity [m/s]")
        ax.grid(alpha=0.3)
    axes.flat[0].legend(fontsize=7, ncol=2)
    fig.suptitle(f"SPH (blue, solid) and FEM (orange, dashed) by resolution: {title}")
    fig.tight_layout()
    fig.savefig(path, dpi=130)


def write_variants_only(a, ladders, ladder_root):
    """OUT/NAME.md: what each numerical parameter does to the metrics, beside
    the ladders it changes (whose own table is another file)."""
    lines = [f"# Numerical parameters: {a.title}", "",
             f"`scripts/make_results.sh {a.step or a.name}`: one numerical parameter changed at a time, against "
             f"the ladders of `{ladder_root}/` (their agreement table is its own file). Both methods "
             "measure every metric with the one outcome layer (docs/design.md)."]
    lines += variant_lines(ladders, a.variant)
    lines += [line for line in cost_lines({}, a.variant)]
    os.makedirs(a.out, exist_ok=True)
    md = os.path.join(a.out, a.name + ".md")
    with open(md, "w") as f:
        f.write("\n".join(lines) + "\n")
    print(f"wrote {md}")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ladder", action="append", default=[], metavar="METHOD=DIR")
    ap.add_argument("--ensemble", action="append", default=[], metavar="LABEL=DIR")
    ap.add_argument("--variant", action="append", default=[], metavar="LABEL=DIR")
    ap.add_argument("--spread-resolution", type=int, default=20,
                    help="the resolution of the ensemble whose spread sets the noise floor")
    ap.add_argument("--title", default="the seed case in RZ (axisymmetric), no cohesion")
    ap.add_argument("--out", default="results")
    ap.add_argument("--name", default="agreement")
    ap.add_argument("--step", help="the make_results.sh step that writes it (default: NAME)")
    ap.add_argument("--variants-only", action="store_true",
                    help="write only OUT/NAME.md: the variants against the ladders, and their cost")
    a = ap.parse_args()

    ladders = load_ladders(a.ladder)
    if not a.variants_only and not {"sph", "fem"} <= set(ladders):
        sys.exit("agreement_table.py: needs an sph and an fem ladder with ok runs")
    ladder_root = os.path.dirname(os.path.normpath(a.ladder[0].split("=", 1)[1]))
    if a.variants_only:
        write_variants_only(a, ladders, ladder_root)
        return
    velocities = sorted({v for m in ladders.values() for v, _ in m})
    spreads = ensemble_spreads(ladders, a.ensemble)
    rows, common = agreement_rows(ladders, velocities, spreads, a.spread_resolution)

    spread_text = (f"Spread: the perturbation ensemble at r = {a.spread_resolution} (gap ±1 %, velocity "
                   "±0.5 %; half the range over the mean, the larger of the two methods)." if a.ensemble
                   else "Spread: none measured here (no perturbation ensemble), so the COR target is 20 %.")
    lines = [f"# SPH against FEM: {a.title}", "",
             f"`scripts/make_results.sh {a.step or a.name}` (ladders in `{ladder_root}/`, restartable). Both "
             "methods measure every metric with the one outcome layer (docs/design.md) and use the "
             "same substrate boundary: fixed base and a 2 D absorbing layer along base and sides "
             "(`[substrate] absorbing_width`, cs/impact/absorbing_layer.hpp). Both are frictionless.", "",
             "## Agreement at the finest resolution of each method", "",
             "Difference = SPH / FEM − 1 at the finest resolution of each; trend = the same difference "
             f"at each resolution both ran ({', '.join(f'r = {r}' for r in common)}). {spread_text} "
             "Target: flattening and "
             "crater depth 5 %, contact time 15 %, COR max(20 %, 2 × spread). After the verdict, what "
             "the measurements say of the difference: a ladder that does not converge on the metric "
             "(its three finest resolutions), finer runs left out as tangled, a COR or contact time "
             "whose run's energy error exceeds the rebound energy COR² E0, and where both ladders "
             "converge the difference of their Richardson estimates (then the difference is one of "
             "the methods, not of resolution).", "",
             "| metric | v [m/s] | SPH (r) | FEM (r) | difference | trend | spread | target | |",
             "|---|---|---|---|---|---|---|---|---|"]
    for row in rows:
        sc, u = row["scale"], row["unit"]
        cell = lambda x, r: "" if x is None else f"{sc * x:.4g}{(' ' + u) if u else ''} ({r})"
        trend = " → ".join(fmt_pct(row["trend"][r]) or "–" for r in common)
        lines.append(f"| {row['metric']} | {row['velocity']:g} | {cell(row['sph'], row['sph_r'])} | "
                     f"{cell(row['fem'], row['fem_r'])} | {fmt_pct(row['diff'], 1)} | {trend} | "
                     f"{pct_cell(row['spread'], '±', 1)} | {pct_cell(row['target'], '', 0)} | "
                     f"{row['verdict']}{(': ' + row['why']) if row['why'] else ''} |")
    lines += ["", "## Each method's ladder", "",
              "Observed order p and Richardson estimate from the three finest resolutions "
              "(generalised Richardson extrapolation, Roache 1998), where they are monotone and the "
              "differences shrink; otherwise the reason. failed: the run failed (its record says "
              "why); lost†: the record's crater_lost, the FEM eroded points of the substrate's "
              "undeformed top under the particle, and the crater was read on what was left; "
              "tangled‡: the record's tangled, at its end particle material lay more than half a "
              "spacing (0.5 D/r) under the substrate's surface, where neither method's contact "
              "holds it (cs/impact/run_validity.hpp): the bodies are no longer two solids in contact, so "
              "none of the run's metrics is one of the impact, and the finest run that is not tangled "
              "stands for the method. The verdict gives a tangled run's thinnest interface element "
              "(scripts/fem_interface_sheets.py): a penalty spring holding the impact's pressure sits "
              "about 0.1 D/r deep, and a node pressed past the middle of a thinner sheet is pushed on "
              "through it (results/README.md item 20)."]
    lines += ladder_tables(ladders, velocities)
    lines += driver_lines(ladders, velocities)
    lines += variant_lines(ladders, a.variant)
    lines += cost_lines(ladders, a.ensemble + a.variant)

    os.makedirs(a.out, exist_ok=True)
    md = os.path.join(a.out, a.name + ".md")
    with open(md, "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(a.out, a.name + ".csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["metric", "velocity_m_s", "sph_resolution", "sph", "fem_resolution", "fem",
                    "difference_rel"] + [f"difference_rel_r{r}" for r in common] +
                   ["ensemble_spread_rel", "target_rel", "verdict", "why"])
        for row in rows:
            w.writerow([row["key"], row["velocity"], row["sph_r"], row["sph"], row["fem_r"], row["fem"],
                        row["diff"]] + [row["trend"][r] for r in common] +
                       [row["spread"], row["target"], row["verdict"], row["why"]])
    plot(ladders, velocities, os.path.join(a.out, a.name + ".png"), a.title)
    print(f"wrote {md}, {a.name}.csv, {a.name}.png")


if __name__ == "__main__":
    main()
