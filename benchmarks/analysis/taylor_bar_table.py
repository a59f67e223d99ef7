"""The copper Taylor bar (benchmarks/cases/taylor_bar_cu.toml) against its
reference values: final length and foot radius per method, geometry and
resolution from the runs of `scripts/make_results.sh taylor`, with the
shares of the impact energy in plastic and artificial-viscosity work.
Writes results/taylor_bar.md."""
import argparse
import os
import sys

from . import csbench_runs

# Wilkins & Guinan (1973) copper bar: reference ranges of the final state
# (Simo 1992; Zienkiewicz; a converged FE study), as the deck quotes them.
LENGTH_MM = (21.42, 21.48)
FOOT_MM = (7.11, 7.22)


def off(value, band):
    """Signed distance from a reference band, in per cent of its nearer end."""
    lo, hi = band
    if value < lo:
        return 100.0 * (value / lo - 1.0)
    if value > hi:
        return 100.0 * (value / hi - 1.0)
    return 0.0


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("sweeps", nargs="+", metavar="GEOMETRY=DIR",
                    help="a sweep directory per geometry label, e.g. axisymmetric=runs/taylor_rz")
    ap.add_argument("--out", default="results")
    a = ap.parse_args()
    rows = []
    for item in a.sweeps:
        label, d = item.split("=", 1)
        for _, r in csbench_runs.find_runs([d]):
            rows.append((label, r))
    if not rows:
        sys.exit("taylor_bar_table: no runs found")
    order = {label: k for k, label in enumerate(dict.fromkeys(lr[0] for lr in rows))}
    rows.sort(key=lambda lr: (order[lr[0]], lr[1]["method"], lr[1]["resolution"]))
    lines = [
        "# The copper Taylor bar",
        "",
        "`scripts/make_results.sh taylor`: `benchmarks/cases/taylor_bar_cu.toml` (Wilkins & "
        "Guinan 1973: L0 = 32.4 mm, R0 = 3.2 mm, 227 m/s onto a rigid frictionless wall, "
        "elastic-linear-hardening copper, 80 µs), per method, geometry and resolution (points "
        "across the rod's diameter). Reference: final length "
        f"{LENGTH_MM[0]}–{LENGTH_MM[1]} mm, foot radius {FOOT_MM[0]}–{FOOT_MM[1]} mm (Simo "
        "1992 7.12, Zienkiewicz 7.11, a converged FE study 7.22). \"off\": distance from the "
        "reference band. Plastic and viscous: shares of the impact energy E0 = ½ m v². One run "
        "at a time on the 2-core machine.",
        "",
        "| geometry, variant | method | resolution | points | final length [mm] | off | foot radius [mm] "
        "| off | plastic / E0 | viscous / E0 | energy error | wall [s] |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for label, r in rows:
        if r["status"] != "ok":
            lines.append(f"| {label} | {r['method']} | {r['resolution']} | {r['n_points']} | "
                         f"{r['status']} |||||||")
            continue
        e = r["energy"]
        e0 = e["plastic"] + e["viscous"] + e["internal"] + e["kinetic"] + e["contact"]
        L = r["final_length_m"] * 1e3
        R = r["foot_radius_m"] * 1e3
        lines.append(
            f"| {label} | {r['method']} | {r['resolution']} | {r['n_points']} | {L:.2f} | "
            f"{off(L, LENGTH_MM):+.1f} % | {R:.2f} | {off(R, FOOT_MM):+.1f} % | "
            f"{e['plastic'] / e0:.3f} | {e['viscous'] / e0:.3f} | {e['total_error_rel']:.2e} | "
            f"{r['wall_s']:.1f} |")
    lines.append("")
    with open(os.path.join(a.out, "taylor_bar.md"), "w") as f:
        f.write("\n".join(lines))


if __name__ == "__main__":
    main()
