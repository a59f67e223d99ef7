#!/usr/bin/env bash
# Installs ColdSprayBench's build and run dependencies from Debian 12 packages.
# Idempotent: when every package is already installed it only runs dpkg-query
# (well under a second) and installs nothing.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config git
  libeigen3-dev
  libdeal.ii-dev              # deal.II 9.4 (fem_reference/ only)
  libgmsh-dev                 # gmsh, the FEM remesh's mesher (deal.II 9.4 depends on it too)
  libhdf5-openmpi-dev         # the HDF5 build deal.II links (DESIGN.md pitfalls)
  libopenmpi-dev openmpi-bin
  libgtest-dev libgmock-dev googletest
  libbenchmark-dev
  libtomlplusplus-dev
  libcli11-dev
  nlohmann-json3-dev          # result records (summary.json, sweep.json)
  libssl-dev                  # SHA-256 of decks (provenance)
  libomp-dev
  python3-matplotlib python3-h5py-mpi python3-numpy
  texlive-latex-base texlive-latex-recommended   # compiles the LaTeX tables (booktabs) in tests
  python3-pysph               # peer comparison (benchmarks/peer/pysph_taylor_bar)
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "install_deps: installing ${missing[*]}" >&2
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
