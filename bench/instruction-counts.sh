#!/usr/bin/env bash
# Instructions per call (valgrind --tool=callgrind) of the emitted functions
# and the runtime's forward dynamics; prints a Markdown table for
# docs/performance.md. Usage: bench/instruction-counts.sh [build-dir]
set -euo pipefail
build=${1:-build}
exe="$build/bench/instruction_counts"
calls=1000
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
echo "| model | function | instructions per call |"
echo "|---|---|---|"
for model in leg3 tripod15 tripod12; do
  for fn in trig mass_matrix coriolis_vector gravity inverse_dynamics forward_dynamics; do
    valgrind --tool=callgrind --callgrind-out-file="$tmp/out" --collect-atstart=no \
      --toggle-collect='*measured_call*' "$exe" "$model" "$fn" "$calls" >/dev/null 2>&1
    total=$(grep -E '^(summary|totals):' "$tmp/out" | head -1 | awk '{print $2}')
    echo "| $model | $fn | $(( total / calls )) |"
  done
done
