#!/usr/bin/env bash
# The README's test command: set up, build, run the whole ctest suite.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/build.sh
ctest --preset release -j"$(nproc)" "$@"
