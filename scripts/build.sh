#!/usr/bin/env bash
# Configures and builds drlab (Release) into build/. Idempotent: re-running rebuilds
# only what changed. Arguments go to the configure step (-DOPTION=VALUE).
#
#   BUILD_DIR=DIR   the build directory (default build)
#   JOBS=N          compile jobs (default: every core)
#   TARGETS="T..."  build only these targets (default: everything; scripts/main.sh builds drlab)
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD_DIR=${BUILD_DIR:-build}
JOBS=${JOBS:-$(nproc)}
targets=()
for t in ${TARGETS:-}; do targets+=(--target "$t"); done
cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=Release "$@" >/dev/null
cmake --build "$BUILD_DIR" -j "$JOBS" "${targets[@]}"
