"""Comparison figures of ColdSprayBench runs (called by `csbench compare`).

Reads the same directories as the tables (run directories with summary.json,
series.csv and frames.h5, or directories of them) and writes into --out:

  cor_vs_velocity.png   COR against impact velocity, per method and cohesion,
                        with the seed's SPH window and the experimental window
  histories_<v>.png     particle centre-of-mass velocity and kinetic energy
                        of every method at the same velocity (seed Fig. 2 style)
  shapes_<v>.png        deformed shapes of every method at the same times
  cost_vs_resolution.png  wall time and point-steps/s against resolution

Debian's python3-matplotlib, python3-numpy and python3-h5py only.
"""
import argparse
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from . import csbench_runs as runs_io  # noqa: E402
from .csbench_runs import COL_KE, COL_TIME, COL_VY  # noqa: E402

# External data of the seed paper (Figs. 3 and 6), drawn as such.
SEED_WINDOW = (650.0, 900.0)        # SPH with cohesion: COR = 0 inside
SEED_COR_MINIMUM = 780.0            # SPH without cohesion
EXPERIMENT_WINDOW = (680.0, 880.0)  # bond ratio > 0

STYLE = {"sph": dict(color="tab:blue", marker="o"), "fem": dict(color="tab:red", marker="s")}


def plot_cor(runs, out, case, suffix):
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    if case.startswith("al_on_al"):  # the seed's external data are Al on Al
        ax.axvspan(*EXPERIMENT_WINDOW, color="0.88", label="experimental window (seed Fig. 6)")
        for v in SEED_WINDOW:
            ax.axvline(v, color="0.35", ls="--", lw=1)
        ax.plot([], [], color="0.35", ls="--", lw=1, label="seed SPH window 650–900 m/s")
        ax.axvline(SEED_COR_MINIMUM, color="0.35", ls=":", lw=1, label="seed COR minimum, 780 m/s")
    series = {}
    for d, r in runs:
        key = (r["method"], r["cohesion"], r["resolution"])
        series.setdefault(key, []).append(r)
    for (method, coh, res), rs in sorted(series.items()):
        ok = sorted((x for x in rs if x["status"] == "ok"), key=lambda x: x["velocity_m_s"])
        failed = [x for x in rs if x["status"] != "ok"]
        st = STYLE.get(method, dict(color="k", marker="^"))
        ls = "-" if coh else "--"
        label = f"{method.upper()} r={res}, cohesion {'on' if coh else 'off'}"
        ax.plot([x["velocity_m_s"] for x in ok], [x["cor"] for x in ok], ls=ls,
                mfc="white" if not coh else st["color"], label=label, **st)
        if failed:
            ax.plot([x["velocity_m_s"] for x in failed], [0.0] * len(failed), "x",
                    color=st["color"], ms=9, label=f"{method.upper()} r={res}: failed run")
    ax.set_xlabel("impact velocity [m/s]")
    ax.set_ylabel("coefficient of restitution")
    ax.set_ylim(bottom=-0.01)
    ax.legend(fontsize=7, loc="best")
    ax.set_title(f"COR vs impact velocity, {case} (seed Fig. 3 style)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"cor_vs_velocity{suffix}.png"), dpi=150)
    plt.close(fig)


def pick_common_velocity(runs):
    by_v = {}
    for d, r in runs:
        if r["status"] == "ok" and not r["cohesion"] and runs_io.read_series(d, required=False) is not None:
            by_v.setdefault(r["velocity_m_s"], {})[r["method"]] = d
    if not by_v:
        return None, {}
    both = [v for v, m in by_v.items() if len(m) >= 2]
    pool = both or list(by_v)
    v = min(pool, key=lambda x: abs(x - 780.0))
    return v, by_v[v]


def plot_histories(runs, out, suffix):
    v, dirs = pick_common_velocity(runs)
    if v is None:
        return
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.8))
    for method, d in sorted(dirs.items()):
        s = runs_io.read_series(d, required=False)
        st = STYLE.get(method, dict(color="k"))
        a1.plot(s[COL_TIME] * 1e9, s[COL_VY], color=st["color"], label=method.upper())
        a2.plot(s[COL_TIME] * 1e9, s[COL_KE], color=st["color"], label=method.upper())
    a1.axhline(0.0, color="0.5", lw=0.8)
    a1.set_xlabel("time [ns]")
    a1.set_ylabel("particle velocity (normal) [m/s]")
    a2.set_xlabel("time [ns]")
    a2.set_ylabel("particle kinetic energy [J/m]")
    a1.legend()
    fig.suptitle(f"Particle velocity and kinetic energy at {v:g} m/s, no cohesion (seed Fig. 2 style)")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"histories{suffix}_{v:g}.png"), dpi=150)
    plt.close(fig)


def particle_points(run_dir, time):
    """Points of the particle body nearest `time` (SPH particles or FEM nodes)."""
    frame = runs_io.read_frame(run_dir, ("position", "body"), time=time, required=False)
    if frame is None:
        return None
    fr, t = frame
    return fr["position"][fr["body"].ravel() == 0], t


def plot_shapes(runs, out, suffix):
    v, dirs = pick_common_velocity(runs)
    if v is None:
        return
    times = [25e-9, 50e-9, 150e-9]
    fig, axes = plt.subplots(1, len(times), figsize=(11, 3.8), sharey=True)
    for ax, t in zip(axes, times):
        for method, d in sorted(dirs.items()):
            pts = particle_points(d, t)
            if pts is None:
                continue
            p, tf = pts
            st = STYLE.get(method, dict(color="k"))
            ax.plot(p[:, 0] * 1e6, p[:, 1] * 1e6, ".", ms=1.5, color=st["color"],
                    label=f"{method.upper()} t={tf * 1e9:.0f} ns")
        ax.set_aspect("equal")
        ax.set_xlabel("x [um]")
        ax.legend(fontsize=7, markerscale=6)
    axes[0].set_ylabel("y [um]")
    fig.suptitle(f"Particle shape at {v:g} m/s, no cohesion")
    fig.tight_layout()
    fig.savefig(os.path.join(out, f"shapes{suffix}_{v:g}.png"), dpi=150)
    plt.close(fig)


def plot_cost(runs, out):
    data = {}
    for d, r in runs:
        if r["status"] == "ok":
            data.setdefault(r["method"], []).append((r["resolution"], r["wall_s"], r["point_steps_per_s"]))
    if not data:
        return
    fig, (a1, a2) = plt.subplots(1, 2, figsize=(9.6, 3.6))
    for method, rows in sorted(data.items()):
        rows.sort()
        res = sorted({x[0] for x in rows})
        wall = [np.mean([x[1] for x in rows if x[0] == q]) for q in res]
        rate = [np.mean([x[2] for x in rows if x[0] == q]) for q in res]
        st = STYLE.get(method, dict(color="k", marker="^"))
        a1.loglog(res, wall, label=method.upper(), **st)
        a2.semilogx(res, rate, label=method.upper(), **st)
    a1.set_xlabel("resolution [points per diameter]")
    a1.set_ylabel("mean wall time per run [s]")
    a2.set_xlabel("resolution [points per diameter]")
    a2.set_ylabel("point-steps per second")
    a1.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "cost_vs_resolution.png"), dpi=150)
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("dirs", nargs="+")
    ap.add_argument("--out", default="results")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    runs = runs_io.find_runs(a.dirs, on_error=lambda d, e: print(
        f"compare_plots: skipping {d}: {e}", file=sys.stderr))
    cases = sorted({r["case"] for _, r in runs})
    for case in cases:  # one set of figures per case; no suffix when there is one case
        mine = [x for x in runs if x[1]["case"] == case]
        suffix = "" if len(cases) == 1 else f"_{case}"
        plot_cor(mine, a.out, case, suffix)
        plot_histories(mine, a.out, suffix)
        plot_shapes(mine, a.out, suffix)
    plot_cost(runs, a.out)
    print(f"compare_plots: {len(runs)} runs -> {a.out}/*.png")


if __name__ == "__main__":
    main()
