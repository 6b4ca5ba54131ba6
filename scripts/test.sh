#!/usr/bin/env bash
# The tests: install what is missing, build, run every GoogleTest suite through ctest; then the
# same suites built with AddressSanitizer and UndefinedBehaviorSanitizer (build-asan/), and
# each libFuzzer target of fuzz/ for a bounded time (scripts/fuzz.sh, build-fuzz/).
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
  # RelWithDebInfo: file:line in every sanitizer stack. The benchmarks are not tests.
  BUILD_DIR=build-asan bash scripts/build.sh -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDRLAB_SANITIZE=ON \
    -DDRLAB_BUILD_BENCHMARKS=OFF
  ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 \
  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
    ctest --test-dir build-asan --output-on-failure -j "${JOBS:-$(nproc)}" \
      -E 'RefinementCorpus.EveryEngineEndsAsTheReadmeTallies|EventChecks.TheEnginesPassEveryApplicableCheckOnASeededCorpusOf200'
  echo "test: sanitizer build and suites: $((SECONDS - start)) s"
fi

if [ "${DRLAB_FUZZ_SECONDS:-45}" != 0 ]; then
  start=$SECONDS
  bash scripts/fuzz.sh "${DRLAB_FUZZ_SECONDS:-45}"
  echo "test: fuzzing: $((SECONDS - start)) s"
fi
