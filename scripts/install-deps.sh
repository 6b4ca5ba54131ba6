#!/usr/bin/env bash
# Installs drlab's build and plot dependencies from Debian 12 packages, idempotently:
# nothing is downloaded from anywhere but Debian's archive, and apt runs only when a
# package is actually missing (so a warm machine pays nothing).
set -euo pipefail
packages=(
  build-essential cmake git pkg-config
  libcgal-dev libboost-dev libgmp-dev libmpfr-dev
  nlohmann-json3-dev libcli11-dev libgtest-dev libgmock-dev libbenchmark-dev
  python3 python3-matplotlib python3-numpy
  # The fuzz targets (scripts/fuzz.sh): clang 14, its libFuzzer and sanitizer runtimes, and
  # llvm-symbolizer (in llvm-14, only recommended by clang) for file:line in their stacks.
  clang libclang-rt-14-dev llvm-14
  # LLVM's linker for that build's large sanitized executables (CMakeLists.txt: -fuse-ld=lld).
  lld
  # The suite's MPI launcher (build/drlab-suite-mpi, experiments/suite/mpi_main.cpp) and the
  # test that runs it under mpirun on this machine.
  openmpi-bin libopenmpi-dev
  # VTU export read back by meshio in the tests (drlab mesh --vtu).
  python3-meshio
  # drlab search's optimisers (experiments/search/: CRS2, ISRES, ESCH, BOBYQA, Nelder-Mead, Sbplx).
  libnlopt-cxx-dev
)
missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "install-deps: all ${#packages[@]} packages present"
  exit 0
fi
echo "install-deps: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
