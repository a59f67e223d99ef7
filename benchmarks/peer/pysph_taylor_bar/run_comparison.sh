#!/usr/bin/env bash
# PySPH vs ColdSprayBench on PySPH's own 2D Taylor bar (examples/solid_mech/
# taylor_bar.py, unchanged), same particle lattice, support, fixed 1 ns step,
# number of steps and threads. Prints both step-loop times and their ratio.
#   benchmarks/peer/pysph_taylor_bar/run_comparison.sh BUILD_DIR [STEPS] [THREADS]
set -euo pipefail
build=${1:?build directory (with benchmarks/sph_peer_taylor_bar)}
steps=${2:-1000}
threads=${3:-2}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
example=$(/usr/bin/python3 -c 'import pysph, os; print(os.path.join(os.path.dirname(pysph.__file__), "examples/solid_mech/taylor_bar.py"))')
cp "$example" "$work/"
# PySPH (Debian python3-pysph) is installed for the system interpreter.
pysph_out=$(cd "$work" && OMP_NUM_THREADS=$threads /usr/bin/python3 taylor_bar.py --openmp \
  --max-steps "$steps" --disable-output -d "$work/out" 2>&1)
pysph_particles=$(echo "$pysph_out" | awk '/Total:/ {print $2}')
pysph_s=$(echo "$pysph_out" | awk '/Run took:/ {print $3}')
ours_out=$(OMP_NUM_THREADS=$threads "$build/benchmarks/sph_peer_taylor_bar" "$steps")
ours_s=$(echo "$ours_out" | awk '/run took/ {print $4}')
echo "$ours_out"
echo "pysph: $pysph_particles particles, $steps steps (PEC integrator: 2 evaluations/step), run took $pysph_s s"
awk -v a="$pysph_s" -v b="$ours_s" -v t="$threads" \
  'BEGIN { printf "time ratio PySPH / ColdSprayBench = %.1f (%d threads each)\n", a / b, t }'
