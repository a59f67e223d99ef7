#!/usr/bin/env bash
# Builds the suite with AddressSanitizer and UBSan (CMake preset `asan`,
# build/asan) and runs the unit and verification tests under them. Any
# report fails the run; OpenMPI's own leaks from MPI_Init_thread are
# suppressed (scripts/sanitize.supp). The preset's ASAN_OPTIONS record every
# allocation's stack with the slow unwinder (fast_unwind_on_malloc=0): the
# frame-pointer unwinder stops at the first frame inside OpenMPI's plugins,
# which leaves stacks of one "<unknown module>" frame that no suppression
# can match. It makes the run slower (8 min on 2 cores; the build ~10 min
# incremental, ~25 from scratch). Run it before every stop. Usage:
#   scripts/sanitize.sh [extra ctest arguments, e.g. -R Deck]
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
if [ ! -f build/asan/build.ninja ]; then
  cmake --preset asan >/dev/null
fi
cmake --build --preset asan -j"$(nproc)"
ctest --preset asan -j"$(nproc)" -L "unit|verification" "$@"
