#!/usr/bin/env bash
# Builds the libFuzzer targets (clang, ASan + UBSan) and runs each for
# SECONDS_EACH seconds (default 15; one target a core at a time: four targets
# in 30 s on 2 cores) from a seed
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
# One target per core at a time: the wall time is about SECONDS_EACH x targets / cores.
jobs=$(nproc)
run_target() {  # target: fuzz it for SECONDS_EACH seconds, its output in build-sanitize/smoke-<target>.log
  local target=$1 extra=""
  [ "$target" = cli_options ] && extra="-close_fd_mask=1"
  build-sanitize/fuzz/tripodyn_fuzz_$target build-sanitize/corpus-$target -max_total_time="$SECONDS_EACH" \
    -max_len=16384 -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
    -artifact_prefix=build-sanitize/findings/$target- $extra >build-sanitize/smoke-$target.log 2>&1
  echo $? >build-sanitize/smoke-$target.rc
}
targets="parser generate urdf cli_options"
for target in $targets; do
  corpus=build-sanitize/corpus-$target
  mkdir -p "$corpus"
  if [ "$target" = urdf ]; then
    cp models/*.urdf tests/urdf/*.urdf tests/urdf/robots/*.urdf "$corpus"/
  elif [ "$target" = cli_options ]; then
    cp fuzz/cli_seeds/* "$corpus"/
  else
    cp models/*.yaml tests/generator/bad_models/*.yaml "$corpus"/
  fi
done
[ "$SECONDS_EACH" = 0 ] && exit 0  # only build and seed (fuzz/long-run.sh)
failed=""
for target in $targets; do
  while [ "$(jobs -rp | wc -l)" -ge "$jobs" ]; do wait -n || true; done
  echo "fuzz: $target for ${SECONDS_EACH} s"
  rm -f build-sanitize/smoke-$target.rc
  run_target "$target" &
done
wait
for target in $targets; do
  log=build-sanitize/smoke-$target.log
  if [ "$(cat build-sanitize/smoke-$target.rc 2>/dev/null)" != 0 ]; then
    tail -40 "$log"
    echo "fuzz: $target found a problem (the input is in build-sanitize/findings/)"
    failed="$failed $target"
  fi
  grep -E "^#[0-9]+[[:space:]]+DONE|stat::number_of_executed_units|stat::peak_rss_mb" "$log" || true
done
[ -z "$failed" ] || exit 1
echo "fuzz: no finding"
