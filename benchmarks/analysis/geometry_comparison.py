"""The seed case in plane strain and in axisymmetry side by side: COR,
deposition and splat shape against impact velocity for both methods, with and
without cohesion. Reads two sweep directories (the same deck, velocities,
resolution and methods, one with case.geometry = "axisymmetric") and writes
results/geometry_cor.md and results/geometry_cor.png
(scripts/make_results.sh geometry)."""
import argparse
import os
import sys

from . import csbench_runs

GEOMETRIES = ("plane strain", "axisymmetric")


def load(plane_dir, axi_dir):
    """{(geometry, method, cohesion, velocity): record} of the ok and failed runs."""
    table = {}
    for geometry, d in zip(GEOMETRIES, (plane_dir, axi_dir)):
        for _, rec in csbench_runs.find_runs([d]):
            key = (geometry, rec["method"], bool(rec["cohesion"]), round(rec["velocity_m_s"]))
            table[key] = rec
    return table


def cell(rec, fmt):
    if rec is None:
        return "-"
    if rec["status"] != "ok":
        return "failed"
    return fmt(rec)


def cor_cell(rec):
    """The COR, and the verdict where the particle stays: "bonded" by cohesion,
    "held" where nothing but contact keeps it (cohesion off)."""
    if not rec["bonded"]:
        return f"{rec['cor']:.3f}"
    return f"{rec['cor']:.3f} " + ("bonded" if rec["cohesion"] else "held")


def write_table(table, out):
    methods = sorted({k[1] for k in table})
    velocities = sorted({k[3] for k in table})
    resolution = sorted({r["resolution"] for r in table.values()})
    lines = [
        "# The seed case in plane strain and in axisymmetry",
        "",
        "`scripts/make_results.sh geometry`: `benchmarks/cases/al_on_al_seed.toml` at "
        f"r = {', '.join(map(str, resolution))}, swept over {velocities[0]}–{velocities[-1]} m/s "
        "by both methods in plane strain and with `--set case.geometry=axisymmetric`, with and "
        "without the seed's cohesion (6.1 MPa, 0.2 µm). COR: rebound over impact speed of the "
        "particle's centre of mass; \"bonded\": the outcome layer's verdict (\"held\" where it "
        "says bonded without cohesion: contact alone keeps the particle); flattening: splat "
        "width over D (axisymmetric: twice the radius). No times are compared here, so the "
        "sweeps may share the machine: the results do not depend on its load.",
        "",
    ]
    for cohesion in (False, True):
        lines += [f"## {'With' if cohesion else 'Without'} cohesion", "",
                  "| velocity [m/s] | " + " | ".join(
                      f"{m} {g} COR" for m in methods for g in GEOMETRIES) + " | " + " | ".join(
                      f"{m} {g} flattening" for m in methods for g in GEOMETRIES) + " |",
                  "|---" * (1 + 4 * len(methods)) + "|"]
        for v in velocities:
            cors = [cell(table.get((g, m, cohesion, v)), cor_cell) for m in methods for g in GEOMETRIES]
            flats = [cell(table.get((g, m, cohesion, v)), lambda r: f"{r['flattening_ratio']:.2f}")
                     for m in methods for g in GEOMETRIES]
            lines.append(f"| {v} | " + " | ".join(cors) + " | " + " | ".join(flats) + " |")
        lines.append("")
    failed = sorted((k, r) for k, r in table.items() if r["status"] != "ok")
    if failed:
        lines += ["## Failed runs", ""]
        lines += [f"- {m} {g}, {v} m/s, cohesion {'on' if c else 'off'}: {r['status']}"
                  for (g, m, c, v), r in failed]
        lines.append("")
    with open(os.path.join(out, "geometry_cor.md"), "w") as f:
        f.write("\n".join(lines))


def plot(table, out):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    methods = sorted({k[1] for k in table})
    fig, axes = plt.subplots(1, 2, figsize=(10, 4), sharey=True)
    for ax, cohesion in zip(axes, (False, True)):
        for m in methods:
            for g, style in zip(GEOMETRIES, ("--", "-")):
                pts = sorted((k[3], r["cor"]) for k, r in table.items()
                             if k[:3] == (g, m, cohesion) and r["status"] == "ok")
                if pts:
                    ax.plot(*zip(*pts), style, marker="o" if m == "sph" else "s",
                            label=f"{m.upper()}, {g}")
        ax.set_title(f"{'with' if cohesion else 'without'} cohesion")
        ax.set_xlabel("impact velocity [m/s]")
        ax.grid(alpha=0.3)
    axes[0].set_ylabel("coefficient of restitution")
    axes[0].legend()
    fig.tight_layout()
    fig.savefig(os.path.join(out, "geometry_cor.png"), dpi=120)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--plane", required=True, help="sweep directory, plane strain")
    ap.add_argument("--axisymmetric", required=True, help="sweep directory, axisymmetric")
    ap.add_argument("--out", default="results")
    a = ap.parse_args()
    table = load(a.plane, a.axisymmetric)
    if not table:
        sys.exit("geometry_comparison: no runs found")
    write_table(table, a.out)
    plot(table, a.out)


if __name__ == "__main__":
    main()
