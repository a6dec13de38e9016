#!/usr/bin/env bash
# CI's build and checks after the generator check (.ci/run, scripts/measure-build.sh):
# the Release build, the check that it left generated/ as committed, the README's
# test command (scripts/test.sh), and beside them, at the same time, the sanitized
# build, its tests and the fuzz smoke run (scripts/sanitize.sh, log in
# build/sanitize.log). On 2 cores neither keeps both busy alone (links, a long
# last compile, the package test's own build, the fuzzers, serial tests); run
# together they do. A failure of either fails the script, after the other ends.
#   scripts/ci-build-and-test.sh   # needs build/ configured (Release)
set -euo pipefail
cd "$(dirname "$0")/.."
log=build/sanitize.log
# one slot a core for both builds' compiles and links (scripts/job-slots.pl,
# when the build folders were configured with it as their launcher)
export TRIPODYN_JOB_SLOTS_DIR=$PWD/build/job-slots TRIPODYN_JOB_SLOTS=$(nproc)
mkdir -p "$TRIPODYN_JOB_SLOTS_DIR"
timing=build/sanitize.time
( /usr/bin/time -o "$timing" -f "%U %S %e" ./scripts/sanitize.sh >"$log" 2>&1 ) &
sanitize=$!
trap 'kill 0' INT TERM  # the sanitized build with everything else
release=0
{ cmake --build build -j "$(nproc)" && git diff --exit-code -- generated/ && ./scripts/test.sh; } || release=$?
sanitized=0
wait "$sanitize" || sanitized=$?
echo "== sanitize (ran beside the Release build): the last lines of $log"
tail -25 "$log"
[ -f "$timing" ] && awk '{printf "sanitize: %.1f s of CPU, %.1f s wall\n", $1 + $2, $3}' "$timing"
git diff --exit-code -- generated/
if [ "$release" != 0 ]; then echo "the Release build or its tests failed (exit $release)"; exit "$release"; fi
if [ "$sanitized" != 0 ]; then echo "the sanitized build, its tests or the fuzz smoke run failed: $log"; exit "$sanitized"; fi
