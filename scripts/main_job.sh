#!/usr/bin/env bash
# The README's main job on the seed case (benchmarks/cases/al_on_al_seed.toml).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
csbench=build/release/benchmarks/csbench
deck=benchmarks/cases/al_on_al_seed.toml

"$csbench" check "$deck"
echo
echo "Symmetric planar impact of the seed aluminium (EOS Hugoniot):"
for v in 500 650 700 780 900 1000; do
  "$csbench" hugoniot --material aluminium-seed --velocity "$v" | grep -E "pressure|shock velocity"
done
