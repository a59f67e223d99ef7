"""Figures and tables of velocity sweeps in the style of the seed paper.

/usr/bin/python3 -m benchmarks.analysis.sweep_figures WHAT ..., from the repository root:

  cor SWEEP_DIR... --out DIR
      COR against impact velocity with and without cohesion (seed Fig. 3):
      cor_vs_velocity.{md,csv,png}
  histories RUN_DIR --out DIR
      particle velocity and kinetic energy against time (seed Fig. 2)
  snapshots RUN_DIR... --out DIR [--name NAME]
      deformation with damage D >= 1 marked, and temperature (seed Fig. 4)
  convergence SWEEP_DIR... --out DIR
      critical and maximum velocities per resolution with a Richardson
      extrapolation and the observed order: convergence.md, and the
      deposition window against the particle spacing: convergence.png
  sensitivity LABEL=SWEEP_DIR... --out DIR
      deposition window against the cohesive traction: sensitivity.md
  threshold THRESHOLD_DIR... --out DIR [--tractions 20,25]
          [--no-cohesion SWEEP_DIR...] [--delta-c 0.2e-6]
      threshold cohesive traction of deposition against velocity, per
      resolution and method (traction_threshold.py), with a Richardson
      extrapolation per velocity: threshold.md, threshold.png (threshold_report.py)
  numerics LABEL=SWEEP_DIR... --out DIR
      COR and the energy shares (artificial viscosity, plastic work) against
      the numerical parameters (viscosity, switches, resolution): cor_numerics.md

Debian's python3-matplotlib, python3-numpy and python3-h5py only.
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import csbench_runs as runs_io  # noqa: E402
from . import threshold_report  # noqa: E402
from .csbench_runs import COL_KE, COL_TIME, COL_VY  # noqa: E402
from .derived import richardson, turn_around, write  # noqa: E402

SEED = "seed SPH: rebound at every velocity without cohesion, COR minimum at 780 m/s; " \
       "with cohesion COR = 0 from 650 to 900 m/s; experiment 680-880 m/s"


def records(dirs):
    out = []
    for d in dirs:
        out += runs_io.read_sweep(d)["records"]
    return out


def cmd_cor(a):
    recs = records(a.dirs)
    by = {}
    for r in recs:
        by.setdefault((r["method"], r["resolution"]), {}).setdefault(r["velocity_m_s"], {})[r["cohesion"]] = r
    lines = ["| method | resolution | velocity [m/s] | COR, no cohesion | COR, cohesion | bonded (cohesion) |",
             "|---|---|---|---|---|---|"]
    rows = [["method", "resolution", "velocity_m_s", "cor_no_cohesion", "cor_cohesion", "bonded_cohesion",
             "status_no_cohesion", "status_cohesion"]]

    def cell(r, key="cor"):
        if r is None:
            return "missing"
        if r["status"] != "ok":
            return r["status"]
        return f"{r[key]:.3f}" if key == "cor" else ("yes" if r[key] else "no")

    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.axvspan(680, 880, color="0.9", label="experimental window 680-880 m/s")
    for (m, res), vs in sorted(by.items()):
        for v in sorted(vs):
            off, on = vs[v].get(False), vs[v].get(True)
            lines.append(f"| {m} | {res} | {v:g} | {cell(off)} | {cell(on)} | {cell(on, 'bonded')} |")
            rows.append([m, res, v, off and off["cor"], on and on["cor"], on and on["bonded"],
                         off and off["status"], on and on["status"]])
        for coh, color in ((False, "tab:blue"), (True, "tab:red")):
            pts = [(v, vs[v][coh]["cor"]) for v in sorted(vs) if coh in vs[v] and vs[v][coh]["status"] == "ok"]
            if pts:
                ax.plot(*zip(*pts), "o-" if res == max(r for _, r in by) else "o--", color=color,
                        label=f"{m.upper()} r={res}, {'with' if coh else 'without'} cohesion")
    for v in (650, 900):
        ax.axvline(v, color="0.4", ls="--", lw=1)
    ax.axvline(780, color="0.4", ls=":", lw=1)
    ax.set_xlabel("impact velocity [m/s]")
    ax.set_ylabel("coefficient of restitution")
    ax.set_title("COR vs impact velocity (seed Fig. 3 style)")
    ax.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, "cor_vs_velocity.png"), dpi=150)
    write(os.path.join(a.out, "cor_vs_velocity.md"),
          "COR against impact velocity (dashed lines: seed SPH window 650/900 m/s; dotted: seed COR "
          "minimum 780 m/s).\n\n" + "\n".join(lines) + "\n\nSeed: " + SEED + "\n")
    with open(os.path.join(a.out, "cor_vs_velocity.csv"), "w", newline="") as f:
        csv.writer(f).writerows(rows)


def cmd_histories(a):
    d = a.dirs[0]
    s = runs_io.read_series(d)
    rec = runs_io.read_record(d)
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.8))
    t = s[COL_TIME] * 1e9
    a1.plot(t, s[COL_VY], color="tab:blue")
    a1.axhline(0, color="0.5", lw=0.8)
    a1.set_xlabel("time [ns]")
    a1.set_ylabel("particle velocity [m/s] (negative: towards the substrate)")
    a2.plot(t, s[COL_KE] * 1e3, color="tab:red")
    a2.set_xlabel("time [ns]")
    a2.set_ylabel("particle kinetic energy [mJ/m]")
    fig.suptitle(f"{rec['method'].upper()} {rec['velocity_m_s']:g} m/s, cohesion "
                 f"{'on' if rec['cohesion'] else 'off'}, r={rec['resolution']}: COR {rec['cor']:.3f} "
                 f"(seed Fig. 2 style)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, a.name or f"histories_{rec['method']}_{rec['velocity_m_s']:g}.png"), dpi=150)


def cmd_snapshots(a):
    n = len(a.dirs)
    fig, axes = plt.subplots(2, n, figsize=(3.6 * n, 6.4), squeeze=False)
    for j, d in enumerate(a.dirs):
        rec = runs_io.read_record(d)
        # the last frame; the cohesive bond state (1 intact, -1 broken) where the run has it
        fr, t = runs_io.read_frame(d, ("position", "damage", "temperature", "body"), optional=("bond",))
        p = fr["position"] * 1e6
        D = fr["damage"].ravel()
        T = fr["temperature"].ravel()
        # Window around the impact: 1.5 D either side, from 1 D deep to 1.2 D high.
        body = fr["body"].ravel()
        cx = np.mean(p[body == 0, 0])
        keep = (np.abs(p[:, 0] - cx) < 40) & (p[:, 1] > -25) & (p[:, 1] < 32)
        ax = axes[0, j]
        colors = np.where(D[keep] >= 1.0, "red", "tab:blue")
        ax.scatter(p[keep, 0], p[keep, 1], c=colors, s=1.2, linewidths=0)
        title = f"{rec['velocity_m_s']:g} m/s, t = {t * 1e9:.0f} ns\nred: D >= 1"
        if "bond" in fr:
            bond = fr["bond"].ravel()
            intact = bond > 0.5
            ax.scatter(p[intact, 0], p[intact, 1], c="black", s=4, marker="s", linewidths=0)
            title += f"; black: intact bond ({int(intact.sum())})"
        ax.set_title(title, fontsize=9)
        ax.set_aspect("equal")
        ax2 = axes[1, j]
        sc = ax2.scatter(p[keep, 0], p[keep, 1], c=T[keep], s=1.2, linewidths=0, cmap="inferno",
                         vmin=300, vmax=max(400, float(T.max())))
        ax2.set_aspect("equal")
        fig.colorbar(sc, ax=ax2, shrink=0.7, label="T [K]")
        for x in (ax, ax2):
            x.set_xlabel("x [um]")
    axes[0, 0].set_ylabel("y [um]")
    axes[1, 0].set_ylabel("y [um]")
    fig.suptitle("Deformation (damage) and temperature, with cohesion (seed Fig. 4 style)")
    fig.tight_layout()
    fig.savefig(os.path.join(a.out, a.name or "snapshots.png"), dpi=150)


def plot_convergence(table, ends, path):
    """Critical (filled) and maximum (open) velocity against D/dx, one colour per
    series, brackets as error bars (every transition of a resolution: a
    resolution with two windows has two of each). A resolution whose fastest
    (slowest) run bonded gets a triangle there: the window reaches beyond."""
    series = sorted({(label, m) for (label, m, _) in table} | {(l, m) for (l, m, _) in ends})
    fig, ax = plt.subplots(figsize=(9.6, 4.4))
    colours = plt.rcParams["axes.prop_cycle"].by_key()["color"]
    for n, (label, m) in enumerate(series):
        c = colours[n % len(colours)]
        name = f"{label} ({m})" if label else m
        for kind, marker, face in (("critical", "o", c), ("maximum", "s", "none")):
            byres = table.get((label, m, kind), {})
            if not byres:
                continue
            pts = sorted(((r, t) for r in byres for t in byres[r]), key=lambda rt: (rt[0], rt[1]["estimate_m_s"]))
            res = [r for r, _ in pts]
            est = [t["estimate_m_s"] for _, t in pts]
            lo = [t["estimate_m_s"] - t["lo_m_s"] for _, t in pts]
            hi = [t["hi_m_s"] - t["estimate_m_s"] for _, t in pts]
            ax.errorbar(res, est, yerr=[lo, hi], marker=marker, mfc=face, color=c, capsize=2,
                        ls="none", label=f"{name}, {kind}")
        for side, marker in (("high", "^"), ("low", "v")):
            pts = [(res, e[side][0]) for (l, mm, res), e in ends.items()
                   if (l, mm) == (label, m) and e[side][1]]
            if pts:
                ax.plot([p[0] for p in pts], [p[1] for p in pts], marker, color=c, ls="none",
                        label=f"{name}, bonded at the sweep's {'top' if side == 'high' else 'bottom'}")
    ax.axhspan(650, 900, color="0.85", zorder=0, label="seed SPH window 650-900 m/s")
    ax.set_xlabel("resolution D/dx (points per diameter)")
    ax.set_ylabel("transition velocity [m/s]")
    ax.set_title("Deposition window against resolution (refined to <= 10 m/s)")
    ax.legend(fontsize=7, loc="center left", bbox_to_anchor=(1.01, 0.5))
    fig.tight_layout()
    fig.savefig(path, dpi=150)
    plt.close(fig)


def bonded_length_table(items):
    """Bonded length at the end of loading at the grid velocities (multiples of
    100 m/s), per series and resolution: is the bonded interface itself
    resolution-independent? (B = the run bonded, R = it rebounded.)"""
    rows = {}
    velocities = set()
    for item in items:
        label, d = item.split("=", 1) if "=" in item else ("", item)
        for run, rec in runs_io.find_runs([d]):
            v = rec["velocity_m_s"]
            if rec["status"] != "ok" or not rec["cohesion"] or v % 100 != 0:
                continue
            ta = turn_around(run)
            if ta is None:
                continue
            velocities.add(v)
            rows.setdefault((label, rec["method"], rec["resolution"]), {})[v] = (ta, rec["bonded"])
    if not rows:
        return []
    vs = sorted(velocities)
    out = ["", "Bonded length [µm] (intact bonds × dx) when the particle stops moving down, and "
           "the outcome (B bonded, R rebounded):", "",
           "| series | method | resolution | " + " | ".join(f"{v:g} m/s" for v in vs) + " |",
           "|---|---|---|" + "---|" * len(vs)]
    for (label, m, res), byv in sorted(rows.items()):
        cells = [f"{byv[v][0][1] * 1e6:.1f} {'B' if byv[v][1] else 'R'}" if v in byv else "" for v in vs]
        out.append(f"| {label} | {m} | {res} | " + " | ".join(cells) + " |")
    return out


def cmd_convergence(a):
    """Transitions per resolution; arguments SWEEP_DIR or LABEL=SWEEP_DIR (e.g.
    one label per cohesive traction), each label its own series."""
    table = {}
    outcomes = {}
    ends = {}  # (label, method, resolution) -> lowest and highest velocity run, bonded?
    for item in a.dirs:
        label, d = item.split("=", 1) if "=" in item else ("", item)
        sw = runs_io.read_sweep(d)
        for t in sw["transitions"]:
            if t["cohesion"]:
                table.setdefault((label, t["method"], t["kind"]), {}).setdefault(
                    t["resolution"], []).append(t)
        for r in sw["records"]:
            if r["cohesion"] and r["status"] == "ok":
                o = outcomes.setdefault((label, r["method"], r["resolution"]), [0, 0])
                o[0 if r["bonded"] else 1] += 1
                e = ends.setdefault((label, r["method"], r["resolution"]), {})
                for side, better in (("low", lambda v, w: v < w), ("high", lambda v, w: v > w)):
                    if side not in e or better(r["velocity_m_s"], e[side][0]):
                        e[side] = (r["velocity_m_s"], r["bonded"])
    lines = ["| series | method | velocity | resolution | estimate [m/s] | bracket [m/s] |",
             "|---|---|---|---|---|---|"]
    summary = ["", "| series | method | velocity | observed order p | Richardson extrapolation [m/s] |",
               "|---|---|---|---|---|"]
    for (label, m, kind), byres in sorted(table.items()):
        for res in sorted(byres):
            for t in sorted(byres[res], key=lambda t: t["estimate_m_s"]):
                lines.append(f"| {label} | {m} | {kind} | {res} | {t['estimate_m_s']:.1f} | "
                             f"[{t['lo_m_s']:g}, {t['hi_m_s']:g}] |")
        res = sorted(byres)[-3:]
        several = [r for r in res if len(byres[r]) > 1]
        if len(byres) < 3:
            summary.append(f"| {label} | {m} | {kind} | n/a: a transition at {len(byres)} of the "
                           f"resolutions only | n/a |")
        elif several:
            # Two windows at one resolution: which transition continues which is a guess.
            summary.append(f"| {label} | {m} | {kind} | n/a: several {kind} transitions at r = "
                           f"{', '.join(map(str, several))} | n/a |")
        else:
            p, fx = richardson([1.0 / r for r in res], [byres[r][0]["estimate_m_s"] for r in res])
            summary.append(f"| {label} | {m} | {kind} | {f'n/a ({fx})' if p is None else f'{p:.2f}'} | "
                           f"{'n/a' if p is None else f'{fx:.1f}'} |")
    counts = ["", "| series | method | resolution | runs bonded | runs rebounded |", "|---|---|---|---|---|"]
    for (label, m, res), (b, rb) in sorted(outcomes.items()):
        counts.append(f"| {label} | {m} | {res} | {b} | {rb} |")
    plot_convergence(table, ends, os.path.join(a.out, "convergence.png"))
    bonded = bonded_length_table(a.dirs)
    write(os.path.join(a.out, "convergence.md"),
          "Critical and maximum deposition velocities with cohesion, by `csbench sweep --refine`, "
          "per resolution (points per diameter); h = D/resolution. A resolution with no "
          "transition has no row in the first table; the last table counts its outcomes.\n\n"
          + "\n".join(lines + summary + counts + bonded) + "\n")


def cmd_sensitivity(a):
    """Outcome per velocity and the transitions, one row per traction."""
    sweeps = []
    for item in a.dirs:
        label, d = item.split("=", 1)
        sw = runs_io.read_sweep(d)
        sweeps.append((label, [r for r in sw["records"] if r["cohesion"]],
                       [t for t in sw["transitions"] if t["cohesion"]]))
    # Velocities every sweep has (the traction sweeps may share a finer one).
    velocities = sorted(set.intersection(*({r["velocity_m_s"] for r in rs} for _, rs, _ in sweeps)))
    head = "| traction | " + " | ".join(f"{v:g}" for v in velocities) + " | critical [m/s] | maximum [m/s] |"
    lines = [head, "|" + "---|" * (len(velocities) + 3)]

    def outcome(rs, v):
        r = next((x for x in rs if x["velocity_m_s"] == v), None)
        if r is None:
            return "missing"
        if r["status"] != "ok":
            return "failed"
        return "**bonded**" if r["bonded"] else f"COR {r['cor']:.3f}"

    def fmt(ts):
        return "; ".join(f"{t['estimate_m_s']:.0f} [{t['lo_m_s']:g}, {t['hi_m_s']:g}]" for t in ts) or "none"

    for label, rs, ts in sweeps:
        cells = [outcome(rs, v) for v in velocities]
        lines.append(f"| {label} | " + " | ".join(cells) + f" | {fmt([t for t in ts if t['kind'] == 'critical'])} | "
                     f"{fmt([t for t in ts if t['kind'] == 'maximum'])} |")
    res = sorted({r["resolution"] for _, rs, _ in sweeps for r in rs})
    write(os.path.join(a.out, "sensitivity.md"),
          "Outcome with cohesion against the Dugdale-Barenblatt traction sigma_c (delta_c = 0.2 um), "
          f"SPH, resolution {', '.join(map(str, res))}, impact velocity in m/s across. Seed: deposition "
          "650-900 m/s; experiment 680-880 m/s. Mappings of the seed's F = 3 mN: over the projected "
          "area pi D^2/4 -> 6.1 MPa; over the sphere's surface pi D^2 -> 1.5 MPa; over a band "
          "pi D delta_c -> 190 MPa.\n\n" + "\n".join(lines) + "\n")


def cmd_numerics(a):
    """One row per (variant, resolution, velocity): how much the COR and the
    energy shares move with the numerical parameters."""
    lines = ["| variant | resolution | velocity [m/s] | COR | viscous / E0 | plastic / E0 | "
             "energy error | wall [s] |", "|---|---|---|---|---|---|---|---|"]
    for item in a.dirs:
        label, d = item.split("=", 1)
        for run, r in sorted(runs_io.find_runs([d]), key=lambda x: (x[1]["resolution"], x[1]["velocity_m_s"])):
            if r["status"] != "ok":
                lines.append(f"| {label} | {r['resolution']} | {r['velocity_m_s']:g} | {r['status'][:60]} | | | | |")
                continue
            e, e0 = r["energy"], runs_io.validity(r)["initial_energy"]
            cor = "bonded" if r["bonded"] else f"{r['cor']:.4f}"
            lines.append(f"| {label} | {r['resolution']} | {r['velocity_m_s']:g} | {cor} | "
                         f"{e['viscous'] / e0:.3f} | {e['plastic'] / e0:.3f} | "
                         f"{e['total_error_rel']:.1e} | {r['wall_s']:.1f} |")
    write(os.path.join(a.out, "cor_numerics.md"),
          "COR without cohesion against the numerical parameters of the SPH solver (seed case). "
          "E0: the impact kinetic energy; viscous: work of the artificial viscosity and stress; "
          "plastic: plastic work. Wall time on the shared 2-core machine, for orientation only.\n\n"
          + "\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("what", choices=["cor", "histories", "snapshots", "convergence", "sensitivity", "numerics",
                                       "threshold"])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--out", default="results")
    ap.add_argument("--name", default=None, help="output file name (histories, snapshots)")
    ap.add_argument("--tractions", default="20,25", type=lambda x: [float(v) for v in x.split(",")],
                    help="tractions whose windows the threshold step reads off [MPa]")
    ap.add_argument("--no-cohesion", nargs="*", default=[],
                    help="sweep directories without cohesion (threshold: rebound energies)")
    ap.add_argument("--delta-c", type=float, default=0.2e-6,
                    help="critical opening of the decks' cohesive law [m] (threshold)")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    if a.what == "threshold":  # the report is its own module
        threshold_report.cmd_threshold(a)
    else:
        globals()["cmd_" + a.what](a)


if __name__ == "__main__":
    main()
