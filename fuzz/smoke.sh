#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for
# SECONDS_EACH seconds (default 15: four targets in a minute) from a seed
# corpus: the bundled models and the broken-model corpus for the model-file
# targets, the bundled and test URDF files (real robots among them) for the
# URDF importer, the command lines of fuzz/cli_seeds/ for the CLI's
# options (stdout closed: help texts; its messages go to the log). CI runs
# it; a finding fails the script and leaves the input that crashed in
# build-sanitize/findings/.
#   fuzz/smoke.sh            # every target, 15 s each
#   SECONDS_EACH=5 fuzz/smoke.sh
#   SECONDS_EACH=0 fuzz/smoke.sh   # only build and seed the corpora
set -euo pipefail
cd "$(dirname "$0")/.."
SECONDS_EACH=${SECONDS_EACH:-15}
source scripts/configure-sanitized.sh  # build-sanitize/, shared with scripts/sanitize.sh
cmake --build build-sanitize --target tripodyn_fuzz_parser tripodyn_fuzz_generate tripodyn_fuzz_urdf \
  tripodyn_fuzz_cli_options -j "$(nproc)"
mkdir -p build-sanitize/findings
for target in parser generate urdf cli_options; do
  corpus=build-sanitize/corpus-$target
  mkdir -p "$corpus"
  extra=""
  if [ "$target" = urdf ]; then
    cp models/*.urdf tests/urdf/*.urdf tests/urdf/robots/*.urdf "$corpus"/
  elif [ "$target" = cli_options ]; then
    cp fuzz/cli_seeds/* "$corpus"/
    extra="-close_fd_mask=1"
  else
    cp models/*.yaml tests/generator/bad_models/*.yaml "$corpus"/
  fi
  [ "$SECONDS_EACH" = 0 ] && continue  # only build and seed (fuzz/long-run.sh)
  echo "fuzz: $target for ${SECONDS_EACH} s"
  log=build-sanitize/smoke-$target.log
  if ! build-sanitize/fuzz/tripodyn_fuzz_$target "$corpus" -max_total_time="$SECONDS_EACH" -max_len=16384 -timeout=20 \
      -rss_limit_mb=2048 -print_final_stats=1 -artifact_prefix=build-sanitize/findings/$target- $extra >"$log" 2>&1; then
    tail -40 "$log"
    echo "fuzz: $target found a problem (the input is in build-sanitize/findings/)"
    exit 1
  fi
  grep -E "^#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::peak_rss_mb" "$log" || true
done
[ "$SECONDS_EACH" = 0 ] || echo "fuzz: no finding"
