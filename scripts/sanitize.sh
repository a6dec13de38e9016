#!/usr/bin/env bash
# The generator, runtime and CLI tests built with AddressSanitizer +
# UndefinedBehaviorSanitizer (TRIPODYN_SANITIZE) in build-asan/. Only what
# those tests need is built, so that CI stays within its time. Any report
# fails the run (halt_on_error; LeakSanitizer on, libcln's known leak
# suppressed in scripts/lsan.supp).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -f build-asan/build.ninja ]; then
  cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DTRIPODYN_SANITIZE=ON -DTRIPODYN_BUILD_BENCH=OFF >/dev/null
fi
tests="tripodyn_model_parser_tests tripodyn_hostile_input_tests tripodyn_determinism_tests tripodyn_runtime_tests tripodyn_cli_tests tripodyn_cli_unit_tests"
# shellcheck disable=SC2086
cmake --build build-asan --target $tests -j "$(nproc)"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
ctest --test-dir build-asan --output-on-failure -j "$(nproc)" -R "^($(echo $tests | tr ' ' '|'))\$"
