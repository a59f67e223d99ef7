#!/usr/bin/env bash
# How far round-off moves the seed-case metrics: both methods at 800 m/s and
# r = 12 without cohesion (a point of the main job), and again with the
# impact speed changed in its 12th digit (and 10th). A build for another CPU
# changes results by round-off too, so the regression tolerances of
# tests/regression/outcome_regression_test.cpp are set a few times above the
# spread this prints. With a portable build in build/generic
# (cmake -S . -B build/generic -G Ninja -DCMAKE_BUILD_TYPE=Release
# -DCS_NATIVE_ARCH=OFF; cmake --build build/generic --target csbench) it also
# runs SPH, the method CS_NATIVE_ARCH compiles differently, with that build.
# Writes results/outcome_sensitivity.md; ~1 minute (+5 s with the build).
set -euo pipefail
cd "$(dirname "$0")/.."
B=build/release/benchmarks/csbench
DECK=benchmarks/cases/al_on_al_seed.toml
OUT=runs/sensitivity
mkdir -p "$OUT"
for m in sph fem; do
  for v in 800 800.0000000008 800.00000008; do
    d="$OUT/${m}_$v"
    [ -f "$d/summary.json" ] || "$B" run "$DECK" --method "$m" --velocity "$v" --resolution 12 \
      --threads 1 --set output.frames=0 --out "$d" > /dev/null 2>&1 || true
  done
done
G=build/generic/benchmarks/csbench
if [ -x "$G" ] && [ ! -f "$OUT/sph_800-generic/summary.json" ]; then
  "$G" run "$DECK" --method sph --velocity 800 --resolution 12 --threads 1 \
    --set output.frames=0 --out "$OUT/sph_800-generic" > /dev/null 2>&1 || true
fi
python3 - "$OUT" > results/outcome_sensitivity.md <<'PY'
import json, sys, pathlib
out = pathlib.Path(sys.argv[1])
keys = [("cor", "COR", 1), ("flattening_ratio", "flattening", 1), ("crater_depth_m", "crater [um]", 1e6),
        ("penetration_depth_m", "penetration [um]", 1e6), ("max_temperature_K", "max T [K]", 1),
        ("max_eqps", "max eqps", 1), ("contact_time_s", "contact [ns]", 1e9)]
print("# Round-off sensitivity of the seed-case metrics (800 m/s, r = 12, no cohesion)\n")
print("Made by `scripts/outcome_sensitivity.sh`: each method at 800 m/s and at 800 m/s "
      "changed in the 12th and the 10th digit. The relative change of a metric is what "
      "round-off amplified through the run does to it; the regression tolerances of "
      "`tests/regression/outcome_regression_test.cpp` are a few times the largest.\n")
print("| method | v [m/s] | status | " + " | ".join(k[1] for k in keys) + " |")
print("|---|---|---|" + "---|" * len(keys))
for m in ("sph", "fem"):
    runs = sorted((p for p in out.glob(f"{m}_*") if "generic" not in p.name),
                  key=lambda p: float(p.name.split("_")[1]))
    generic = out / f"{m}_800-generic"
    if (generic / "summary.json").exists():
        runs.append(generic)
    recs = [(p.name.split("_")[1].replace("-generic", " (CS_NATIVE_ARCH=OFF build)"),
             json.load(open(p / "summary.json"))) for p in runs]
    base = recs[0][1]
    for v, r in recs:
        print(f"| {m} | {v} | {r['status'][:30]} | " + " | ".join(f"{r[k] * s:.6g}" for k, _, s in keys) + " |")
    for v, r in recs[1:]:
        rel = [abs(r[k] - base[k]) / abs(base[k]) if base[k] else 0.0 for k, _, _ in keys]
        print(f"| {m} | rel. change at {v} | | " + " | ".join(f"{x:.1e}" for x in rel) + " |")
PY
cat results/outcome_sensitivity.md
