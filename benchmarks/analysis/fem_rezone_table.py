"""The FEM with and without its rezone ([fem.experimental] rezone; the FEM at the jet,
results/README.md item 21): per velocity and resolution, the outcome of the
default run beside the rezoned one, and what the rezone did.

The rezone's remap changes the kinetic energy (rezone.json of each rezoned
run, RezoneSummary): that change is not booked in the energy ledger, so it is
part of the budget's error, and it is set against the rebound energy
COR² E0 that a COR measures. Usage:

  python3 -m benchmarks.analysis.fem_rezone_table --default runs/agreement_conduction/fem ... \\
      --rezone runs/rezone/fem ... --out results/fem_rezone.md
"""
import argparse
import json
import os

from . import csbench_runs


def key(rec):
    return (round(rec["velocity_m_s"], 1), rec["resolution"])


def summary(rec):
    """COR, contact time [ns], flattening, crater [µm], energy error [% of E0],
    steps, wall [s], or the failure."""
    if rec.get("status") != "ok":
        return None
    return (rec["cor"], 1e9 * rec["contact_time_s"], rec["flattening_ratio"], 1e6 * rec["crater_depth_m"],
            100.0 * rec["energy"]["total_error_rel"], rec["n_steps"], rec["wall_s"])


def cell(s, k, fmt):
    return fmt.format(s[k]) if s else "failed"


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--default", nargs="+", required=True, help="sweep or run directories without the rezone")
    ap.add_argument("--rezone", nargs="+", required=True, help="sweep or run directories with it")
    ap.add_argument("--out", required=True)
    a = ap.parse_args()
    plain = {key(rec): rec for _, rec in csbench_runs.find_runs(a.default)}
    rows = []
    for d, rec in csbench_runs.find_runs(a.rezone):
        z_path = os.path.join(d, "rezone.json")
        z = json.load(open(z_path)) if os.path.isfile(z_path) else None
        rows.append((key(rec), plain.get(key(rec)), rec, z))
    rows.sort(key=lambda r: (r[0][1], r[0][0]))
    lines = ["# The FEM with its rezone", "",
             "RZ seed case, no cohesion, heat conduction on, 1 thread a run. \"default\": the runs of "
             "`agreement_conduction`; \"rezone\": the same deck with `[fem.experimental] rezone = true` (interval 10 "
             "steps, quality 0.3; step `fem_rezone`). The rezone's kinetic-energy change is what its remap "
             "did to Σ ½ m v² (rezone.json); it is not booked in the ledger, so it is part of the "
             "energy error. The elastic shear change is what mixing the points' deviatoric stresses took "
             "from Σ m s:s/(4 G ρ): elastic energy the remap turned into heat (it stays in Σ m e_int). "
             "COR² E0 is the rebound energy of the default run: what the remap's energy changes compete "
             "with.", "",
             "| v [m/s] | r | COR default | COR rezone | contact [ns] default / rezone | flattening default / rezone "
             "| crater [µm] default / rezone | energy error [% E0] default / rezone | steps default / rezone "
             "| node moves | kinetic change [% E0] | elastic shear change [% E0] | COR² E0 default [% E0] "
             "| (kinetic + shear) / COR² E0 default |",
             "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|"]
    for (v, r), p, rec, z in rows:
        sp, sz = summary(p) if p else None, summary(rec)
        ke = 100.0 * z["kinetic_change_of_E0"] if z else float("nan")
        shear = 100.0 * z["shear_elastic_change_of_E0"] if z else float("nan")
        verdict = csbench_runs.validity(p) if sp else None
        cor2 = 100.0 * verdict["rebound_energy"] / verdict["initial_energy"] if verdict else float("nan")  # COR² E0 [% E0]
        ratio = f"{(ke + shear) / cor2:+.2f}" if sp and cor2 > 0 and z else "—"
        lines.append(
            f"| {v:g} | {r} | {cell(sp, 0, '{:.4f}')} | {cell(sz, 0, '{:.4f}')} | "
            f"{cell(sp, 1, '{:.1f}')} / {cell(sz, 1, '{:.1f}')} | {cell(sp, 2, '{:.3f}')} / {cell(sz, 2, '{:.3f}')} | "
            f"{cell(sp, 3, '{:.2f}')} / {cell(sz, 3, '{:.2f}')} | {cell(sp, 4, '{:.3f}')} / {cell(sz, 4, '{:.3f}')} | "
            f"{cell(sp, 5, '{:d}')} / {cell(sz, 5, '{:d}')} | {z['node_moves'] if z else '—'} | {ke:+.3f} | {shear:+.4f} | "
            f"{cor2:.3f} | {ratio} |".replace("nan", "—"))
    failed = [(k, rec["status"]) for k, _, rec, _ in rows if rec.get("status") != "ok"]
    failed += [(k, p["status"]) for k, p, _, _ in rows if p and p.get("status") != "ok"]
    if failed:
        lines += ["", "Failed runs:", ""] + [f"- {v:g} m/s, r = {r}: {why}" for (v, r), why in failed]
    with open(a.out, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main()
