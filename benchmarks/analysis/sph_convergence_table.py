"""diagnosis.md and ladders.csv of the SPH convergence study (studies/sph_convergence/run_study.sh).

Reads every run directory RUNS/<variant>/sph_v500_r<r>_coh-off (summary.json,
series.csv, frames.h5) and RUNS/measure/<variant>_r<r>.csv (`csbench measure`:
the outcome layer's metrics at every frame), and writes

  - ladders.csv beside diagnosis.md: one row per run, the record's metrics
    (flattening, crater depth, COR, contact time, energy error) and the
    energy ledger's shares of E0 at the end (viscous, plastic, absorbed,
    kinetic; contact at its peak, it is a stored penalty energy);
  - diagnosis.md: one table, one row per candidate, with its effect on the
    ladder of flattening, crater depth and COR.

A candidate is a variant run (one [sph] switch changed) or another reading
of the same frames (the particles' centres without the half-size a = dx/2;
the peak over the frames instead of the end state). Its effect on a metric
f is split into a shift and a slope against the defaults' ladder B:

  slope ratio k = (V(r_n) - V(20)) / (B(r_n) - B(20))   over the common rungs
  last step   q = (V(r_n) - V(r_n-1)) / (B(r_n) - B(r_n-1))
  shift         = V(r_n) - B(r_n)                        at the finest rung

k = 1: the same drift with dx, only shifted; k = 0: the drift is gone; k = 2:
twice the drift (r = 12 is left out of k: its step is not yet asymptotic, and
any switch moves it most). The noise floor sigma of a value is the scatter of
the defaults' ladder about a fit f* + C h^p, h = 1/r (or the gap -1 % run's
difference, were it larger: it is not, the gap is inert). k is called changed
when |k - 1| exceeds both 0.25 and 2 x its noise 2 sigma / |B(r_n) - B(20)|,
and a shift is called one when it exceeds 2 sqrt(2) sigma. The order p of a
ladder is that of the least-squares fit f* + C h^p over its rungs (three-rung
orders swing with the rung-to-rung scatter). The viscous line is the
defaults' flattening against the ledger's viscous term W_visc / E0 (a
straight-line fit over the five rungs); each variant's distance from it says
whether the switch moves the flattening other than through W_visc.

Usage: python3 -m benchmarks.analysis.sph_convergence_table --runs runs/studies/sph_convergence \
         --out studies/sph_convergence/diagnosis.md
"""
import argparse
import csv
import glob
import json
import math
import os
import re

import h5py
import numpy as np

METRICS = [("flattening_ratio", "flattening", 1.0, "", 3),
           ("crater_depth_m", "crater depth", 1e6, " µm", 3),
           ("cor", "COR", 1.0, "", 4)]
K_FROM = 20  # k leaves out the coarsest rung, r = 12: its steps are not yet asymptotic
NOISE = ("gap-", "gap+")  # ensemble members: the defaults perturbed
LABELS = {  # variant directory -> what the candidate changes
    "av_half": "artificial viscosity halved (α 0.5, β 1)",
    "balsara": "Balsara shear switch on the viscosity",
    "contact_1.25": "pair contact's reach 1.25 dx (1 dx)",
    "contact_0.75": "pair contact's reach 0.75 dx (1 dx)",
    "segment": "segment backstop on the substrate's top row",
    "no_kernel_correction": "no kernel-gradient correction (free surfaces uncorrected)",
    "square_lattice": "square initial lattice of the particle (rings)",
    "skin_0.6": "neighbour search skin 0.6 dx (0.3 dx)",
    "av_off": "no artificial viscosity",
    "balsara_segment": "Balsara switch and segment backstop",
    "limiter": "limited artificial viscosity ([sph.experimental] av_limiter)",
    "limiter_no_as": "limited viscosity, no artificial stress",
    "limiter_segment": "limited viscosity and segment backstop",
    "cfl_half": "half the time step (CFL 0.15)",
    "h1.6": "smoothing length 1.6 dx (1.3 dx)",
    "no_art_stress": "no artificial stress",
    "read_centres": "reading: particle centres, no half-size a = dx/2 (same frames)",
    "read_peak": "reading: peak over the frames, not the end state (same frames)",
}


def read_csv(path):
    with open(path) as f:
        rows = list(csv.DictReader(f))
    return {k: np.array([float(r[k]) for r in rows]) for k in rows[0]} if rows else None


def half_size(run_dir):
    """The particles' half-size a (dx/2) and the particle's diameter D as its frames show them."""
    with h5py.File(os.path.join(run_dir, "frames.h5"), "r") as f:
        g = f[sorted(k for k in f if k.startswith("frame_"))[0]]
        body, a, y0 = g["body"][...].ravel(), g["half_size"][...].ravel(), g["initial_position"][...]
    par = body == 0
    y0 = y0.reshape(len(body), -1)[:, 1]
    return float(a[par].max()), float((y0[par] + a[par]).max() - (y0[par] - a[par]).min())


def load_run(run_dir, measure_csv):
    rec = json.load(open(os.path.join(run_dir, "summary.json")))
    if rec.get("status") != "ok":
        return None
    s = read_csv(os.path.join(run_dir, "series.csv"))
    e0 = s["total"][0]
    e = rec["energy"]
    row = {"resolution": rec["resolution"], "cor": rec["cor"],
           "flattening_ratio": rec["flattening_ratio"], "crater_depth_m": rec["crater_depth_m"],
           "contact_time_ns": 1e9 * rec["contact_time_s"], "energy_error_pct": 100 * e["total_error_rel"],
           "viscous_pct": 100 * s["viscous"][-1] / e0, "plastic_pct": 100 * s["plastic"][-1] / e0,
           "absorbed_pct": 100 * s["absorbed"][-1] / e0, "kinetic_pct": 100 * s["kinetic"][-1] / e0,
           "contact_peak_pct": 100 * s["contact"].max() / e0,
           "n_points": rec["n_points"], "n_steps": rec["n_steps"], "wall_s": rec["wall_s"]}
    a, d = half_size(run_dir)
    row["a_over_D"], row["a_m"] = a / d, a
    m = read_csv(measure_csv) if os.path.isfile(measure_csv) else None
    if m is not None:  # the last frame is the record's (csbench.measure_sph)
        row["peak_flattening"] = m["flattening_ratio"].max()
        row["peak_crater_depth_m"] = m["crater_depth_m"].max()
        row["peak_time_ns"] = 1e9 * m["time_s"][np.argmax(m["flattening_ratio"])]
        row["detached_points"] = m["detached_points"][-1]
    return row


def load(root):
    """{variant: {r: row}} of the complete runs."""
    out = {}
    for run_dir in sorted(glob.glob(os.path.join(root, "*", "sph_v500_r*_coh-off"))):
        variant = os.path.basename(os.path.dirname(run_dir))
        r = int(re.search(r"_r(\d+)_", os.path.basename(run_dir)).group(1))
        if not os.path.isfile(os.path.join(run_dir, "summary.json")):
            continue
        row = load_run(run_dir, os.path.join(root, "measure", f"{variant}_r{r}.csv"))
        if row is not None:
            out.setdefault(variant, {})[r] = row
    return out


def readings(runs):
    """The defaults' frames read two other ways, as candidates of their own."""
    base = runs.get("base", {})
    cen, peak = {}, {}
    for r, row in base.items():
        a = 2.0 * row["a_over_D"]  # 2a/D in the flattening, a in the crater
        cen[r] = dict(row, flattening_ratio=row["flattening_ratio"] - a,
                      crater_depth_m=row["crater_depth_m"] + row["a_m"], cor=None)
        if "peak_flattening" in row:
            peak[r] = dict(row, flattening_ratio=row["peak_flattening"],
                           crater_depth_m=row["peak_crater_depth_m"], cor=None)
    return {"read_centres": cen, "read_peak": peak}


def fit(points):
    """(f*, C, p, rms) of f = f* + C h^p, h = 1/r, least squares over p in [0.05, 4];
    rms is the scatter about it with n - 3 degrees of freedom."""
    h = 1.0 / np.array([r for r, _ in points], float)
    f = np.array([v for _, v in points], float)
    best = None
    for p in np.linspace(0.05, 4.0, 396):
        A = np.c_[np.ones_like(h), h ** p]
        c = np.linalg.lstsq(A, f, rcond=None)[0]
        ss = float(((A @ c - f) ** 2).sum())
        if best is None or ss < best[3]:
            best = (c[0], c[1], p, ss)
    return best[0], best[1], best[2], math.sqrt(best[3] / max(1, len(f) - 3))


def noise(runs, key):
    """sigma: the larger of the scatter of the defaults' ladder about its fit
    and the half range of {defaults, gap -1 %} at any rung both ran."""
    base = runs.get("base", {})
    sig = fit(sorted((r, row[key]) for r, row in base.items()))[3] if len(base) > 3 else 0.0
    for r, row in base.items():
        vals = [row[key]] + [runs[n][r][key] for n in NOISE if r in runs.get(n, {})]
        if len(vals) > 1:
            sig = max(sig, 0.5 * (max(vals) - min(vals)))
    return sig


def fmt(x, digits):
    return "–" if x is None else f"{x:.{digits}f}"


def effect(base, var, key, sigma, scale, digits):
    """(cell text, verdict word) of one candidate on one metric."""
    rs = sorted(r for r in var if r in base and var[r].get(key) is not None)
    if len(rs) < 2:
        return "–", None
    b = [base[r][key] for r in rs]
    v = [var[r][key] for r in rs]
    i0 = next((i for i, r in enumerate(rs) if r >= K_FROM), 0)  # the first rung of k
    drift_b, last_b = b[-1] - b[i0], b[-1] - b[-2]
    k = (v[-1] - v[i0]) / drift_b if drift_b else float("nan")
    k_noise = 2 * sigma / abs(drift_b) if drift_b else float("inf")
    q = (v[-1] - v[-2]) / last_b if last_b else float("nan")
    q_noise = 2 * sigma / abs(last_b) if last_b else float("inf")
    shift = v[-1] - b[-1]
    word = ("slope" if abs(k - 1) > max(0.25, 2 * k_noise) else
            "shift" if abs(shift) > 2 * math.sqrt(2) * sigma else "none")
    p = fit(list(zip(rs, v)))[2] if len(rs) > 3 else None
    span = f" (r {rs[0]}–{rs[-1]})" if rs[-1] != max(base) else ""
    text = (f"{fmt(scale * v[0], digits)} → {fmt(scale * v[-1], digits)}{span}; k {k:.2f} ± {k_noise:.2f}, "
            f"q {q:.2f} ± {q_noise:.2f}; p {fmt(p, 2)}; shift {scale * shift:+.{digits}f}")
    return text, word


def viscous_line(base):
    """(a, b) of flattening = a + b (W_visc / E0 in %) over the defaults' ladder."""
    x = np.array([row["viscous_pct"] for row in base.values()])
    y = np.array([row["flattening_ratio"] for row in base.values()])
    b, a = np.polyfit(x, y, 1)
    return a, b


def viscous_cell(var):
    """W_visc / E0 at every rung, and its decay exponent s (W ~ h^s) over the
    last two rungs where both are positive."""
    rs = sorted(var)
    w = [var[r]["viscous_pct"] for r in rs]
    cell = " → ".join(f"{x:.1f}" for x in w)
    if len(rs) > 1 and w[-1] > 0 and w[-2] > 0:
        cell += f" (s {math.log(w[-2] / w[-1]) / math.log(rs[-1] / rs[-2]):.2f})"
    return cell


def off_line(var, line):
    """Mean and largest |flattening - line(viscous share)| over a variant's runs."""
    d = [row["flattening_ratio"] - (line[0] + line[1] * row["viscous_pct"]) for row in var.values()]
    return float(np.mean(d)), float(np.max(np.abs(d)))


BANDS = (1, 2, 4)  # interface layers, in spacings from the two bodies' initial contact surfaces


def viscous_location(run_dir):
    """{band k: W_visc/E0 [%] within k spacings of the interface, "all": the
    total} of the last frame's per-particle viscous work; None where the
    frames carry none (runs of csbench 0.27 and older). The layers are read
    on the initial positions: the particle's lower hemisphere within k dx of
    its surface, the substrate's top k rows."""
    path = os.path.join(run_dir, "frames.h5")
    if not os.path.isfile(path):
        return None
    with h5py.File(path, "r") as f:
        g = f[sorted(k for k in f if k.startswith("frame_"))[-1]]
        if "viscous_work" not in g:
            return None
        w, body, p0, a = g["viscous_work"][:], g["body"][:], g["initial_position"][:], g["half_size"][:]
    rec = json.load(open(os.path.join(run_dir, "summary.json")))
    e0 = rec["validity"]["initial_energy"]
    par, sub = body == 0, body == 1
    d = (p0[par, 1] + a[par]).max() - (p0[par, 1] - a[par]).min()  # the particle's diameter
    dx = 2.0 * a[par].max()
    yc = (p0[par, 1] - a[par]).min() + 0.5 * d
    from_centre = np.hypot(p0[:, 0], p0[:, 1] - yc)
    out = {"all": 100.0 * w.sum() / e0}
    for k in BANDS:
        band = (par & (p0[:, 1] < yc) & (from_centre > 0.5 * d - k * dx)) | (sub & (p0[:, 1] > -k * dx))
        out[k] = 100.0 * w[band].sum() / e0
    return out


def location_lines(root, runs):
    """Where the viscous work is, per variant whose frames carry it."""
    rows = []
    for name in sorted(runs):
        for r in sorted(runs[name]):
            loc = viscous_location(os.path.join(root, name, f"sph_v500_r{r}_coh-off"))
            if loc:
                rows.append(f"| {LABELS.get(name, name if name != 'base' else 'defaults')} | {r} | "
                            f"{loc['all']:.2f} | " + " | ".join(f"{loc[k]:.2f}" for k in BANDS) +
                            f" | {loc['all'] - loc[BANDS[-1]]:.2f} |")
    if not rows:
        return []
    return ["", "## Where the viscous work is", "",
            "W_visc/E0 [%] at the end, from each particle's share in the last frame (`viscous_work`): "
            "all of it, within 1, 2 and 4 spacings of the interface (the particle's lower "
            "hemisphere within k dx of its surface and the substrate's top k rows, by initial "
            "position), and the rest, more than 4 spacings from it.", "",
            "| candidate | r | all | 1 dx | 2 dx | 4 dx | rest |", "|---|---|---|---|---|---|---|"] + rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--runs", default="runs/studies/sph_convergence")
    ap.add_argument("--out", default="studies/sph_convergence/diagnosis.md")
    a = ap.parse_args()
    runs = load(a.runs)
    if "base" not in runs:
        raise SystemExit(f"{a.runs}: no complete run of the defaults (base)")
    # ladders.csv: every run as it is
    cols = ["variant", "resolution", "flattening_ratio", "crater_depth_m", "cor", "contact_time_ns",
            "energy_error_pct", "viscous_pct", "plastic_pct", "absorbed_pct", "kinetic_pct",
            "contact_peak_pct", "peak_flattening", "peak_crater_depth_m", "peak_time_ns",
            "detached_points", "a_over_D", "n_points", "n_steps", "wall_s"]
    with open(os.path.join(os.path.dirname(a.out), "ladders.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(cols)
        for name in sorted(runs):
            for r in sorted(runs[name]):
                w.writerow([name, r] + [runs[name][r].get(c) for c in cols[2:]])
    base = runs["base"]
    sig = {key: noise(runs, key) for key, *_ in METRICS}
    cands = {n: v for n, v in runs.items() if n != "base" and n not in NOISE}
    cands.update({n: v for n, v in readings(runs).items() if v})
    rb = sorted(base)
    line = viscous_line(base)
    sig_line = math.sqrt(sum((row["flattening_ratio"] - line[0] - line[1] * row["viscous_pct"]) ** 2
                             for row in base.values()) / max(1, len(base) - 2))
    lines = [
        "# SPH convergence: what sets the slope of the ladder",
        "",
        f"RZ seed case, 500 m/s, no cohesion, heat conduction on; r = {', '.join(map(str, rb))} "
        "(run_study.sh). Per metric: its value at the coarsest and the finest rung; k, the candidate's "
        "drift from r = 20 to the finest rung against the defaults' drift there, and q, its last step "
        "against the defaults' last step, each with its noise (1: the same slope, the ladder only "
        "shifted; 0: no drift left; the verdict reads k, q is the noisier local slope); p, the order "
        "of a fit f* + C h^p over the rungs; the shift from the defaults at the finest rung. Noise floor σ (scatter of the defaults' ladder about its fit): "
        + ", ".join(f"{lab} {scale * sig[key]:.{d}f}{u}" for key, lab, scale, u, d in METRICS) + ". "
        f"Off the line: the flattening's distance from the defaults' line flattening = {line[0]:.3f} "
        f"{line[1]:+.5f} × W_visc/E0 [%] (scatter {sig_line:.4f}), mean and largest over the variant's runs. "
        "W_visc: the ledger's viscous term (artificial viscosity and artificial stress) at the end, "
        "r = 12 → finest, and s, its decay exponent W ~ h^s over the last step.",
        "",
        "| candidate | flattening | crater depth [µm] | COR | W_visc / E0 [%] | flattening off the line | verdict |",
        "|---|---|---|---|---|---|---|",
    ]
    row = ["**defaults** (the ladder)"]
    for key, _, scale, unit, d in METRICS:
        pts = [(r, base[r][key]) for r in rb]
        fs, _, p, _ = fit(pts)
        v = [x for _, x in pts]
        row.append(f"{fmt(scale * v[0], d)} → {fmt(scale * v[-1], d)}, steps "
                   f"{', '.join(f'{100 * (v[i + 1] - v[i]) / v[i]:+.1f}' for i in range(len(v) - 1))} %, "
                   f"p {p:.2f}, f* {scale * fs:.{d}f}")
    row.append(viscous_cell(base))
    row += [f"{off_line(base, line)[1]:.4f}", "reference"]
    lines.append("| " + " | ".join(row) + " |")
    for name in sorted(cands, key=lambda n: (n.startswith("read_"), n)):
        var = cands[name]
        row, words = [LABELS.get(name, name)], {}
        for key, lab, scale, unit, d in METRICS:
            text, word = effect(base, var, key, sig[key], scale, d)
            row.append(text)
            if word:
                words[lab] = word
        if name.startswith("read_"):
            row += ["same runs", "–"]
        else:
            m, mx = off_line(var, line)
            row += [viscous_cell(var), f"{m:+.4f} (max {mx:.4f})"]
        slope = [m for m, w in words.items() if w == "slope"]
        shift = [m for m, w in words.items() if w == "shift"]
        verdict = "; ".join(x for x in (("changes the drift of " + ", ".join(slope)) if slope else "",
                                         ("shifts " + ", ".join(shift)) if shift else "") if x)
        verdict = verdict or "no effect beyond the noise"
        if not name.startswith("read_"):
            m, mx = off_line(var, line)
            verdict += ("; flattening on the viscous line" if mx <= 3 * sig_line else
                        f"; flattening off the viscous line by up to {mx:.3f}")
        row.append(verdict)
        lines.append("| " + " | ".join(row) + " |")
    notes = []
    for name in sorted(runs):
        for r in sorted(x for x in runs[name] if x > max(rb)):
            row = runs[name][r]
            notes.append(f"- {LABELS.get(name, name)}, r = {r} (beyond the defaults' ladder): flattening "
                         f"{row['flattening_ratio']:.3f}, crater depth {1e6 * row['crater_depth_m']:.3f} µm, "
                         f"COR {row['cor']:.4f}, W_visc/E0 {row['viscous_pct']:.1f} %.")
    for path in sorted(glob.glob(os.path.join(a.runs, "*", "sph_v500_r*_coh-off", "summary*.json"))):
        rec = json.load(open(path))
        if rec.get("status", "ok") != "ok":
            name = os.path.basename(os.path.dirname(os.path.dirname(path)))
            notes.append(f"- {LABELS.get(name, name)}, r = {rec['resolution']}: {rec['status'][:120]}…")
    if notes:
        lines += [""] + notes
    lines += location_lines(a.runs, runs)
    lines += ["", "Every run's numbers and energy shares: ladders.csv. Generated by "
              "benchmarks.analysis.sph_convergence_table; do not edit.", ""]
    with open(a.out, "w") as f:
        f.write("\n".join(lines))
    print(a.out)


if __name__ == "__main__":
    main()
