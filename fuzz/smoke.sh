#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for
# SECONDS_EACH seconds (default 30) from a seed corpus of the bundled models
# and the broken-model corpus. CI runs it; a finding fails the script and
# leaves the input that crashed in build-fuzz/findings/.
#   fuzz/smoke.sh            # both targets, 30 s each
#   SECONDS_EACH=5 fuzz/smoke.sh
#   SECONDS_EACH=0 fuzz/smoke.sh   # only build and seed the corpora
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${SECONDS_EACH:-30}
CXX=${FUZZ_CXX:-clang++-14}
if [ ! -f build-fuzz/build.ninja ]; then
  CXX=$CXX cmake -S . -B build-fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g" -DTRIPODYN_FUZZ=ON \
    -DTRIPODYN_BUILD_TESTS=OFF -DTRIPODYN_BUILD_BENCH=OFF >/dev/null
fi
cmake --build build-fuzz --target tripodyn_fuzz_parser tripodyn_fuzz_generate -j "$(nproc)"
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}
export LSAN_OPTIONS=suppressions=$PWD/scripts/lsan.supp
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p build-fuzz/findings
for target in parser generate; do
  corpus=build-fuzz/corpus-$target
  mkdir -p "$corpus"
  cp models/*.yaml tests/generator/bad_models/*.yaml "$corpus"/
  [ "$SECONDS_EACH" = 0 ] && continue  # only build and seed (fuzz/long-run.sh)
  echo "fuzz: $target for ${SECONDS_EACH} s"
  log=build-fuzz/smoke-$target.log
  if ! build-fuzz/fuzz/tripodyn_fuzz_$target "$corpus" -max_total_time="$SECONDS_EACH" -max_len=16384 -timeout=20 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-fuzz/findings/$target- >"$log" 2>&1; then
    tail -40 "$log"
    echo "fuzz: $target found a problem (the input is in build-fuzz/findings/)"
    exit 1
  fi
  grep -E "^#[0-9]+ +DONE|stat::number_of_executed_units|stat::peak_rss_mb" "$log" || true
done
[ "$SECONDS_EACH" = 0 ] || echo "fuzz: no finding"
