#!/usr/bin/env bash
# The generator, runtime and CLI tests built with AddressSanitizer +
# UndefinedBehaviorSanitizer (clang 14, build-sanitize/), then the fuzz
# smoke run (fuzz/smoke.sh) on the same build. Only what those tests need
# is built, so that CI stays within its time. Any report fails the run
# (halt_on_error; LeakSanitizer on, libcln's known leak suppressed in
# scripts/lsan.supp).
#   scripts/sanitize.sh                  # tests, then 15 s per fuzz target
#   SECONDS_EACH=0 scripts/sanitize.sh   # tests only
set -euo pipefail
cd "$(dirname "$0")/.."
source scripts/configure-sanitized.sh
# The determinism suite is left out: the build itself has already run the
# sanitized tripodyn-gen on every bundled model (generated/ is regenerated).
tests="tripodyn_model_parser_tests tripodyn_hostile_input_tests tripodyn_runtime_tests tripodyn_cli_tests tripodyn_cli_unit_tests"
# the executables those ctest tests run (tests/*/CMakeLists.txt: a suite runs several)
executables="tripodyn_generator_input_tests tripodyn_runtime_tests tripodyn_cli_test_suite"
# shellcheck disable=SC2086
cmake --build build-sanitize --target tripodyn-gen $executables -j "$(nproc)"
ctest --test-dir build-sanitize --output-on-failure -j "$(nproc)" -R "^($(echo $tests | tr ' ' '|'))\$"
echo "sanitize: the tests are clean under ASan + UBSan"
[ "${SECONDS_EACH:-15}" = 0 ] || fuzz/smoke.sh
