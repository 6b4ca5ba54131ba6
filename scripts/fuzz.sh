#!/usr/bin/env bash
# Builds the libFuzzer targets of fuzz/ (clang, -fsanitize=fuzzer,address,undefined) into
# build-fuzz/ and runs each for SECONDS_PER_TARGET seconds (default 60: four targets, JOBS at a
# time, about two minutes in all on two cores) from a seed corpus the generators write (fuzz/make_seeds.cpp) plus the
# committed seeds of fuzz/seeds/. Exits non-zero when a target finds a contract violation, a
# crash, undefined behaviour, a leak or a hang; the reproducer is saved as
# build-fuzz/artifacts/<target>/crash-* (or timeout-*, oom-*, leak-*), and
#   build-fuzz/fuzz/<target> build-fuzz/artifacts/<target>/crash-...
# replays it. New inputs that reach new code stay in build-fuzz/corpus/<target>/, so a later
# run (or the longer campaign of README's "Fuzzing") starts where this one stopped.
#
#   scripts/fuzz.sh [SECONDS_PER_TARGET] [TARGET...]      targets: fuzz_readers fuzz_mesh fuzz_verify
#                                                         fuzz_json_readers (suite config, event logs, reproducers)
#   JOBS=N       run N targets at a time (default: every core)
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
# The targets run JOBS at a time (default: every core), each for its own SECONDS_PER_TARGET with
# its own corpus and artifacts, so that the test command's fuzzing takes the time of half the
# targets on two cores (issue 25), with every target fuzzed as long as before. Each result is
# printed in the targets' order once all have ended.
fuzz_one() {  # target: exit status 0 when the target found nothing
  local t=$1
  local corpus="$BUILD_DIR/corpus/$t"
  local artifacts="$BUILD_DIR/artifacts/$t"
  mkdir -p "$corpus" "$artifacts" "$BUILD_DIR/seeds/$t"  # make_seeds writes no seeds for every target
  local extra=()
  [ -d "$ROOT/fuzz/seeds/$t" ] && extra+=("$ROOT/fuzz/seeds/$t")
  local fork=()
  [ "${FUZZ_JOBS:-1}" -gt 1 ] && fork=(-fork="$FUZZ_JOBS")
  local log="$BUILD_DIR/artifacts/$t.log"
  local stamp="$BUILD_DIR/artifacts/$t.started"
  touch "$stamp"
  # -timeout: one input may take at most 20 s (the mesh target runs seven engines under
  # ASan); -max_len: small inputs, so that every execution takes milliseconds (a mesh of the
  # verify target's seeds, a .poly and a .node and an .ele, needs more room).
  local max_len=4096
  [ "$t" = fuzz_verify ] && max_len=20000
  if (cd "$BUILD_DIR" && "$BUILD_DIR/fuzz/$t" -max_total_time="$SECONDS_PER_TARGET" -timeout=20 -rss_limit_mb=2048 \
        -max_len="$max_len" -dict="$ROOT/fuzz/triangle.dict" -artifact_prefix="$artifacts/" -print_final_stats=1 \
        "${fork[@]}" "$corpus" "$BUILD_DIR/seeds/$t" "${extra[@]}") >"$log" 2>&1; then
    echo "fuzz: $t: $(grep -E '^stat::number_of_executed_units' "$log" | awk '{print $2}') inputs, no violation" \
      >"$BUILD_DIR/artifacts/$t.result"
    return 0
  fi
  {
    echo "fuzz: $t FAILED; log $log; reproducer(s):"
    find "$artifacts" -type f -newer "$stamp" | sed 's/^/  /'
    grep -E "contract violated|ERROR: |runtime error" "$log" | head -5 | sed 's/^/  /' || true
  } >"$BUILD_DIR/artifacts/$t.result"
  return 1
}
for t in "${TARGETS[@]}"; do
  while [ "$(jobs -rp | wc -l)" -ge "$JOBS" ]; do wait -n || true; done
  echo "fuzz: $t for ${SECONDS_PER_TARGET} s"
  rm -f "$BUILD_DIR/artifacts/$t.result"
  fuzz_one "$t" &
done
wait
# The status is read from each target's result, which a target that ended any other way than
# "no violation" (a finding, or killed before it wrote one) does not pass.
status=0
for t in "${TARGETS[@]}"; do
  if [ -s "$BUILD_DIR/artifacts/$t.result" ]; then cat "$BUILD_DIR/artifacts/$t.result"; else echo "fuzz: $t ended without a result"; fi
  grep -q ', no violation$' "$BUILD_DIR/artifacts/$t.result" 2>/dev/null || status=1
done
exit $status
