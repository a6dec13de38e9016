#!/usr/bin/env bash
# The long fuzz run: each target for MINUTES (default 60) on a corpus kept
# in build-sanitize/ between runs, then every accepted model of the generate
# corpus is generated again and its code compiled with g++ -fsyntax-only.
# Reports executions and coverage (libFuzzer's cov: edges and ft: features).
#   MINUTES=30 fuzz/long-run.sh
set -euo pipefail
cd "$(dirname "$0")/.."
MINUTES=${MINUTES:-60}
SECONDS_EACH=0 fuzz/smoke.sh   # builds and seeds the corpora
source scripts/configure-sanitized.sh
status=0
for target in parser generate urdf cli_options; do
  echo "fuzz: $target for $MINUTES min"
  extra=""
  [ "$target" = cli_options ] && extra="-close_fd_mask=1"
  build-sanitize/fuzz/tripodyn_fuzz_$target build-sanitize/corpus-$target -max_total_time=$((MINUTES * 60)) -max_len=16384 \
    -timeout=20 $extra -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-sanitize/findings/$target- \
    >build-sanitize/long-$target.log 2>&1 || status=1
  grep -E "^#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|==ERROR|SUMMARY" build-sanitize/long-$target.log || true
done
# every accepted model's code compiles
out=build-sanitize/emitted
rm -rf "$out" && mkdir -p "$out"
TRIPODYN_FUZZ_EMIT_DIR=$out build-sanitize/fuzz/tripodyn_fuzz_generate build-sanitize/corpus-generate -runs=0 >/dev/null 2>&1 || status=1
# one compiler per core; a file that does not compile is named and fails the run
compiled=$(find "$out" -name '*.cpp' | wc -l)
find "$out" -name '*.cpp' -print0 |
  xargs -0 -r -n 1 -P "$(nproc)" sh -c 'g++ -std=c++20 -fsyntax-only "$1" || { echo "fuzz: $1 does not compile"; exit 1; }' sh ||
  status=1
echo "fuzz: $compiled accepted models' code compiled with -fsyntax-only"
exit $status
