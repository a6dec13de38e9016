#!/usr/bin/env bash
# Configures build-sanitize/: clang 14 with AddressSanitizer +
# UndefinedBehaviorSanitizer and the libFuzzer targets (TRIPODYN_FUZZ), the
# one build that scripts/sanitize.sh (the tests) and fuzz/smoke.sh,
# fuzz/long-run.sh (the fuzzers) share, so that CI compiles the sanitized
# generator once. Also sets the sanitizers' options for the caller (source
# it): the build itself runs the sanitized tripodyn-gen, and libcln's leak at
# exit (scripts/lsan.supp) must not fail it.
ROOT=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export LSAN_OPTIONS=suppressions=$ROOT/scripts/lsan.supp:print_suppressions=0
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# -O0 -g1 (line tables only): the build is the slow part in CI, and the
# sanitizers see the same errors at -O0; -g1 is enough for stack traces.
# TRIPODYN_TEST_OPTIMIZATION empty: the tests' own sources at that -O0 too,
# not the Release build's -O1 (clang with the sanitizers takes about twice
# as long at -O1; the sanitized tests run in seconds either way).
# TRIPODYN_CLI_GAIT_RUNS=OFF: no test or fuzzer here runs the gait's search
# or walk (the fuzzer checks their options, which stay): their libraries
# would be the build's two costliest compiles.
SANITIZE_BUILD=$ROOT/build-sanitize
if [ ! -f "$SANITIZE_BUILD/build.ninja" ]; then
  CXX=${FUZZ_CXX:-clang++-14} cmake -S "$ROOT" -B "$SANITIZE_BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Debug \
    -DCMAKE_CXX_FLAGS_DEBUG="-O0 -g1" -DTRIPODYN_TEST_OPTIMIZATION= -DTRIPODYN_FUZZ=ON -DTRIPODYN_BUILD_BENCH=OFF \
    -DTRIPODYN_CLI_GAIT_RUNS=OFF >/dev/null
fi
