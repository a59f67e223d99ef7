#!/usr/bin/env bash
# The README's test command: set up, build, run the whole ctest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
# Passive OpenMP waits: spinning threads collapse throughput when the two
# cores are shared (measured: 2.9 M vs 0.06-0.15 M element-steps/s).
export OMP_WAIT_POLICY=${OMP_WAIT_POLICY:-passive}
ctest --preset release -j"$(nproc)" "$@"
