#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, -fsanitize=fuzzer,address,undefined) into
# build-fuzz/ and runs each for SECONDS_PER_TARGET seconds (default 60: four targets, about
# four minutes in all) from a seed corpus the generators write (fuzz/make_seeds.cpp) plus the
# committed seeds of fuzz/seeds/. Exits non-zero when a target finds a contract violation, a
# crash, undefined behaviour, a leak or a hang; the reproducer is saved as
# build-fuzz/artifacts/<target>/crash-* (or timeout-*, oom-*, leak-*), and
#   build-fuzz/fuzz/<target> build-fuzz/artifacts/<target>/crash-...
# replays it. New inputs that reach new code stay in build-fuzz/corpus/<target>/, so a later
# run (or the longer campaign of README's "Fuzzing") starts where this one stopped.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]      targets: fuzz_readers fuzz_mesh fuzz_verify
#                                                         fuzz_json_readers (suite config, event logs, reproducers)
#   FUZZ_JOBS=N  run N fuzzing processes per target (libFuzzer -fork=N; default 1)
#   FUZZ_BUILD_DIR=DIR  the build directory (default build-fuzz; scripts/test.sh: build-asan)
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_PER_TARGET=${1:-60}
shift || true
TARGETS=("$@")
[ ${#TARGETS[@]} -gt 0 ] || TARGETS=(fuzz_readers fuzz_mesh fuzz_verify fuzz_json_readers)
ROOT=$(pwd)
BUILD_DIR=$(realpath -m "${FUZZ_BUILD_DIR:-build-fuzz}")
JOBS=${JOBS:-$(nproc)}

bash scripts/install-deps.sh
# A directory configured for fuzzing already is built as it is: scripts/test.sh's build-asan/
# (FUZZ_BUILD_DIR=build-asan), where the sanitized suites and the fuzz targets share one
# compilation of the libraries. Any other is configured for the fuzz targets alone.
if ! grep -qsx 'DRLAB_FUZZ:BOOL=ON' "$BUILD_DIR/CMakeCache.txt"; then
  cmake -S . -B "$BUILD_DIR" -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DDRLAB_FUZZ=ON -DDRLAB_BUILD_TESTS=OFF -DDRLAB_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$BUILD_DIR" -j "$JOBS" --target fuzz_targets

# Seeds: regenerated every time (deterministic, milliseconds), then the committed ones.
"$BUILD_DIR/fuzz/make_seeds" "$BUILD_DIR/seeds" >/dev/null

export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}
status=0
for t in "${TARGETS[@]}"; do
  corpus="$BUILD_DIR/corpus/$t"
  artifacts="$BUILD_DIR/artifacts/$t"
  mkdir -p "$corpus" "$artifacts" "$BUILD_DIR/seeds/$t"  # make_seeds writes no seeds for every target
  extra=()
  [ -d "$ROOT/fuzz/seeds/$t" ] && extra+=("$ROOT/fuzz/seeds/$t")
  fork=()
  [ "${FUZZ_JOBS:-1}" -gt 1 ] && fork=(-fork="$FUZZ_JOBS")
  echo "fuzz: $t for ${SECONDS_PER_TARGET} s"
  log="$BUILD_DIR/artifacts/$t.log"
  stamp="$BUILD_DIR/artifacts/$t.started"
  touch "$stamp"
  # -timeout: one input may take at most 20 s (the mesh target runs seven engines under
  # ASan); -max_len: small inputs, so that every execution takes milliseconds (a mesh of the
  # verify target's seeds, a .poly and a .node and an .ele, needs more room).
  max_len=4096
  [ "$t" = fuzz_verify ] && max_len=20000
  if (cd "$BUILD_DIR" && "$BUILD_DIR/fuzz/$t" -max_total_time="$SECONDS_PER_TARGET" -timeout=20 -rss_limit_mb=2048 \
        -max_len="$max_len" -dict="$ROOT/fuzz/triangle.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
        "${fork[@]}" "$corpus" "$BUILD_DIR/seeds/$t" "${extra[@]}") >"$log" 2>&1; then
    echo "fuzz: $t: $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') inputs, no violation"
  else
    status=1
    echo "fuzz: $t FAILED; log $log; reproducer(s):"
    find "$artifacts" -type f -newer "$stamp" | sed 's/^/  /'
    grep -E "contract violated|ERROR: |runtime error" "$log" | head -5 | sed 's/^/  /'
  fi
done
exit $status
