#!/usr/bin/env bash
# PySPH vs ColdSprayBench on PySPH's own 2D Taylor bar (examples/solid_mech/
# taylor_bar.py, unchanged) and the same problem as a ColdSprayBench deck
# (taylor_bar.toml: same particle lattice, support, fixed 1 ns step, number of
# steps, physics). Both run on the same number of OpenMP threads in this one
# script; it prints both step-loop times and their ratio.
#   benchmarks/peer/pysph_taylor_bar/run_comparison.sh BUILD_DIR [STEPS] [THREADS]
# STEPS defaults to 8000: the bar crosses PySPH's 3 dx gap in 5.8 µs and is
# then 2.2 µs into the impact, so both codes time contact and plastic flow.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
build=${1:?build directory (with benchmarks/csbench)}
steps=${2:-8000}
threads=${3:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
export OMP_WAIT_POLICY=passive  # a spinning runtime steals the other code's cores on a shared machine
example=$(/usr/bin/python3 -c 'import pysph, os; print(os.path.join(os.path.dirname(pysph.__file__), "examples/solid_mech/taylor_bar.py"))')
cp "$example" "$work/"
# PySPH (Debian python3-pysph) is installed for the system interpreter.
pysph_out=$(cd "$work" && OMP_NUM_THREADS=$threads /usr/bin/python3 taylor_bar.py --openmp \
  --max-steps "$steps" --disable-output -d "$work/out" 2>&1)
pysph_particles=$(echo "$pysph_out" | awk '/Total:/ {print $2}')
pysph_s=$(echo "$pysph_out" | awk '/Run took:/ {print $3}')
OMP_NUM_THREADS=$threads "$build/benchmarks/csbench" run "$here/taylor_bar.toml" --method sph \
  --threads "$threads" --set "simulation.end_time=${steps} ns" --out "$work/cs" --json \
  > "$work/cs.json" 2> "$work/cs.log" || true  # 8000 steps end mid-impact ("unresolved"): the step rate is what counts
[[ -s "$work/cs.json" ]] || { tail -3 "$work/cs.log" >&2; exit 1; }
# The step-loop time: point-steps over point-steps per second (setup and output excluded).
ours_s=$(/usr/bin/python3 - "$work/cs.json" <<'PY'
import json, sys
r = json.load(open(sys.argv[1]))
t = r["n_points"] * r["n_steps"] / r["point_steps_per_s"]
print(f"coldspraybench: {r['n_points']} particles, {r['n_steps']} steps, status {r['status']}, "
      f"foot width / bar width {r['flattening_ratio']:.3f}, {r['provenance']['threads']} threads",
      file=sys.stderr)
print(f"coldspraybench: run took {t:.4f} s ({r['point_steps_per_s']:.3g} particle-steps/s)", file=sys.stderr)
print(f"{t:.6f}")
PY
)
echo "pysph: $pysph_particles particles, $steps steps (PEC integrator: 2 evaluations/step), run took $pysph_s s"
awk -v a="$pysph_s" -v b="$ours_s" -v t="$threads" \
  'BEGIN { printf "time ratio PySPH / ColdSprayBench = %.1f (%d threads each)\n", a / b, t }'
