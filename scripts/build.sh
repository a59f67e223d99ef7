#!/usr/bin/env bash
# Installs missing Debian packages, configures (once) and builds the release
# preset. Idempotent: a second call only checks packages and runs ninja's
# no-op build.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install_deps.sh
if [ ! -f build/release/build.ninja ]; then
  cmake --preset release >/dev/null
fi
cmake --build --preset release -j"$(nproc)"
