#!/usr/bin/env bash
# Builds the suite with AddressSanitizer and UBSan (CMake preset `asan`,
# build/asan) and runs the unit and verification tests under them, then the
# checkpoint and record fuzzer (tests/fuzz/fuzz_records.py) against the
# sanitized csbench for CS_FUZZ_SECONDS (default 600) seconds. Any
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
# The fuzzer runs csbench outside ctest: the sanitizer options of the
# preset's tests, and malloc may return NULL as glibc's does: HDF5 allocates
# sizes it reads from a damaged file (2^56 bytes, say), which ASan would
# abort on, and turns the NULL into an error that csbench reports.
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:fast_unwind_on_malloc=0:allocator_may_return_null=1 \
LSAN_OPTIONS=suppressions=$PWD/scripts/sanitize.supp:print_suppressions=0 \
UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
OMPI_MCA_mca_base_component_disable_dlclose=1 OMP_WAIT_POLICY=passive \
  tests/fuzz/fuzz_records.py --csbench build/asan/benchmarks/csbench --seconds "${CS_FUZZ_SECONDS:-600}"
