#!/usr/bin/env bash
# Instructions and L1 instruction-cache misses per call (valgrind
# --tool=callgrind --cache-sim=yes) of the emitted functions and the
# runtime's forward dynamics; prints a Markdown table for
# docs/performance.md. Counts, unlike times, do not depend on the load of
# the machine. "with trig" rows compute the sines and cosines inside the
# measured call, "without" rows get them precomputed.
# Usage: bench/instruction-counts.sh [build-dir] [function...]
set -euo pipefail
build=${1:-build}
shift || true
exe="$build/bench/instruction_counts"
functions=("$@")
if [ ${#functions[@]} -eq 0 ]; then
  functions=($("$exe" --list))
fi
calls=1000
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
# callgrind's cache model: the host's L1i is 32 KiB, 8-way, 64-byte lines
# The toggle pattern ends in '&)', the end of the measured function's own
# name: g++ may move part of it into a '[clone .cold]', whose entry would
# otherwise toggle the collection off again (leg3's factorisation counted 13).
cache="--I1=32768,8,64 --D1=49152,12,64 --LL=1048576,16,64"
echo "| model | function | instructions per call | L1i misses per call |"
echo "|---|---|---:|---:|"
for model in leg3 tripod15 tripod12; do
  for fn in "${functions[@]}"; do
    valgrind --tool=callgrind --cache-sim=yes $cache --callgrind-out-file="$tmp/out" --collect-atstart=no \
      --toggle-collect='*measured_call*&)' "$exe" "$model" "$fn" "$calls" >/dev/null 2>&1
    # events: Ir Dr Dw I1mr D1mr D1mw ILmr DLmr DLmw
    read -r ir i1 < <(awk '/^events:/ {for (i = 2; i <= NF; ++i) col[$i] = i - 1}
                           /^(summary|totals):/ {print $(col["Ir"] + 1), $(col["I1mr"] + 1); exit}' "$tmp/out")
    printf '| %s | %s | %d | %.1f |\n' "$model" "$fn" $(( ir / calls )) "$(echo "$i1 / $calls" | bc -l)"
  done
done
