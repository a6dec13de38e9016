#!/usr/bin/env bash
# The long fuzz run: each target for MINUTES (default 60) on a corpus kept
# in build-fuzz/ between runs, then every accepted model of the generate
# corpus is generated again and its code compiled with g++ -fsyntax-only.
# Reports executions and coverage (libFuzzer's cov: edges and ft: features).
#   MINUTES=30 fuzz/long-run.sh
set -euo pipefail
cd "$(dirname "$0")/.."
MINUTES=${MINUTES:-60}
SECONDS_EACH=0 fuzz/smoke.sh   # builds and seeds the corpora
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
status=0
for target in parser generate; do
  echo "fuzz: $target for $MINUTES min"
  build-fuzz/fuzz/tripodyn_fuzz_$target build-fuzz/corpus-$target -max_total_time=$((MINUTES * 60)) -max_len=16384 \
    -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/findings/$target- \
    >build-fuzz/long-$target.log 2>&1 || status=1
  grep -E "^#[0-9]+ +DONE|stat::number_of_executed_units|==ERROR|SUMMARY" build-fuzz/long-$target.log || true
done
# every accepted model's code compiles
out=build-fuzz/emitted
rm -rf "$out" && mkdir -p "$out"
TRIPODYN_FUZZ_EMIT_DIR=$out build-fuzz/fuzz/tripodyn_fuzz_generate build-fuzz/corpus-generate -runs=0 >/dev/null 2>&1 || status=1
compiled=0
for cpp in "$out"/*/*.cpp; do
  [ -e "$cpp" ] || break
  g++ -std=c++20 -fsyntax-only "$cpp" || { echo "fuzz: $cpp does not compile"; status=1; }
  compiled=$((compiled + 1))
done
echo "fuzz: $compiled accepted models' code compiled with -fsyntax-only"
exit $status
