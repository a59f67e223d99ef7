#!/usr/bin/env bash
# The README's main job: a velocity sweep of the seed case (benchmarks/cases/
# al_on_al_seed.toml) with both methods, with and without cohesion, at a
# resolution that finishes in minutes on two cores, then the cross-method
# comparison (tables and figures) into results/main/. Restartable: a second
# call skips the runs that are complete in runs/main.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
B=build/release/benchmarks/csbench
DECK=benchmarks/cases/al_on_al_seed.toml

"$B" check "$DECK"
"$B" sweep "$DECK" --methods sph,fem --velocities 500:1000:100 --cohesion off,on \
  --resolutions "${CS_MAIN_RESOLUTION:-12}" --out runs/main
"$B" compare runs/main --out results/main
