#!/usr/bin/env bash
# Builds the suite with AddressSanitizer and UBSan (CMake preset `asan`,
# build/asan) and runs the unit and verification tests under them. Any
# report fails the run; OpenMPI's own leaks from MPI_Init_thread are
# suppressed (scripts/sanitize.supp). Run it before every stop. Usage:
#   scripts/sanitize.sh [extra ctest arguments, e.g. -R Deck]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
if [ ! -f build/asan/build.ninja ]; then
  cmake --preset asan >/dev/null
fi
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)" -L "unit|verification" "$@"
