#!/usr/bin/env bash
# The tests: install what is missing, build, run every GoogleTest suite through ctest; then the
# same suites built with AddressSanitizer and UndefinedBehaviorSanitizer (clang, build-asan/),
# and each libFuzzer target of fuzz/ for a bounded time (scripts/fuzz.sh), from the same
# build-asan/: its libraries are compiled once, with the sanitizers (and, those the fuzz targets
# link, libFuzzer's coverage instrumentation, -fsanitize=fuzzer-no-link), for both the suites and
# the fuzz targets.
# Exits non-zero on any failure, sanitizer report or fuzzer finding.
#
#   DRLAB_FUZZ_SECONDS=N   seconds per fuzz target (default 45; 0 skips fuzzing)
#   DRLAB_SKIP_ASAN=1      skip the sanitizer build of the suites
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
start=$SECONDS
bash scripts/build.sh
ctest --test-dir build --output-on-failure -j "${JOBS:-$(nproc)}"
echo "test: normal build and suites: $((SECONDS - start)) s"

# A build-asan/ of before (gcc, no fuzz targets) is made again from nothing: its compiler changes.
if [ -e build-asan/CMakeCache.txt ] && ! grep -qsx 'DRLAB_FUZZ:BOOL=ON' build-asan/CMakeCache.txt; then
  rm -rf build-asan
fi

# The corpus tallies are left out of the sanitizer run: its runs have a time budget (ping-pong
# inputs end at the floor or at the budget), and at the sanitizers' slowdown (11 minutes for
# the test) some reach the budget first, so its counts would measure the build, not the
# engines. Its code paths run in the other suites under the sanitizers; the normal run above
# checks the tallies. The per-event checks' corpus test (1,600 logged runs, a minute here) is
# left out for the same reason of time: at the sanitizers' slowdown it would approach ctest's
# 900 s limit; every check and the replay run under the sanitizers in the hand-made-log tests
# and on the shipped engines' own logs.
if [ "${DRLAB_SKIP_ASAN:-0}" != 1 ]; then
  start=$SECONDS
  # RelWithDebInfo: file:line in every sanitizer stack, which the line tables alone give
  # (-gline-tables-only: no types or variables, which only a debugger reads; a tenth less
  # compile time). The benchmarks are not tests. Clang, since libFuzzer is clang's: the fuzz
  # targets below link these same libraries.
  BUILD_DIR=build-asan bash scripts/build.sh -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -gline-tables-only -DNDEBUG" \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ -DDRLAB_SANITIZE=ON -DDRLAB_FUZZ=ON \
    -DDRLAB_BUILD_TESTS=ON -DDRLAB_BUILD_BENCHMARKS=OFF
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j "${JOBS:-$(nproc)}" \
      -E 'RefinementCorpus.EveryEngineEndsAsTheReadmeTallies|EventChecks.TheEnginesPassEveryApplicableCheckOnASeededCorpusOf200'
  echo "test: sanitizer build and suites: $((SECONDS - start)) s"
fi

if [ "${DRLAB_FUZZ_SECONDS:-45}" != 0 ]; then
  start=$SECONDS
  FUZZ_BUILD_DIR=build-asan bash scripts/fuzz.sh "${DRLAB_FUZZ_SECONDS:-45}"
  echo "test: fuzzing: $((SECONDS - start)) s"
fi
