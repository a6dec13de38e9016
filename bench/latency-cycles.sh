#!/usr/bin/env bash
# Cycles of one call alone and a call back to back, from llvm-mca's model of
# a core (default Zen 3), for emitted functions of a generated model: the
# chain of dependent operations that a single call waits for, free of the
# noise of a shared machine. The AVX2 code is what is modelled (the clone
# that runs where the CPU has AVX2), compiled as the build compiles it but
# with -mavx2 in place of target_clones. Needs llvm-mca (Debian: llvm-14).
# Usage: bench/latency-cycles.sh [model] [function...]
#   e.g. bench/latency-cycles.sh leg3 trig inverse_dynamics
#   TRIPODYN_MCA_CPU=znver2 bench/latency-cycles.sh tripod15 mass_matrix
set -euo pipefail
cd "$(dirname "$0")/.."
model=${1:-leg3}
shift || true
functions=("$@")
[ ${#functions[@]} -eq 0 ] && functions=(trig inverse_dynamics mass_matrix gravity)
cpu=${TRIPODYN_MCA_CPU:-znver3}
command -v llvm-mca >/dev/null || { echo "latency-cycles.sh: llvm-mca not found (apt-get install llvm-14)" >&2; exit 1; }
[ -f "generated/$model.cpp" ] || { echo "latency-cycles.sh: no generated/$model.cpp" >&2; exit 1; }
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
sed 's/__attribute__((target_clones("avx2", "default")))//' "generated/$model.cpp" >"$tmp/model.cpp"
${CXX:-g++} -std=c++20 -O3 -DNDEBUG -mavx2 -ffp-contract=off -Igenerated -S -o "$tmp/model.s" "$tmp/model.cpp"

# The body of the function whose label matches $2 (its .cold part left out:
# the rare branch), without assembler directives.
body() {
  awk -v pat="$2" '
    $0 ~ "^" pat ".*:$" && !/\.cold/ { on = 1; next }
    on && /^\t\.cfi_endproc/ { exit }
    on && /^\t[a-z]/ && !/^\t\.(cfi|p2align|align|loc|type|size)/ { print }
  ' "$1"
}

echo "| $model ($cpu) | instructions in the body | cycles, one call | cycles a call, back to back |"
echo "|---|---:|---:|---:|"
for fn in "${functions[@]}"; do
  if [ "$fn" = trig ]; then
    # M::trig dispatches to the kernel's AVX2 path; that path is the work
    label=$(grep -o '^_ZN[^:]*tripodyn_sincos_avx2I[^:]*' "$tmp/model.s" | grep -v '\.cold' | head -1 || true)
  else
    label=$(grep -o "^_ZN8tripodyn6models${#model}${model}${#fn}${fn}E[^:]*" "$tmp/model.s" | head -1 || true)
  fi
  [ -n "$label" ] || { echo "latency-cycles.sh: $model has no function $fn" >&2; exit 1; }
  body "$tmp/model.s" "$label" >"$tmp/fn.s"
  one=$(llvm-mca -mcpu="$cpu" -iterations=1 "$tmp/fn.s" 2>/dev/null | awk '/^Total Cycles:/ {print $3}')
  hundred=$(llvm-mca -mcpu="$cpu" -iterations=100 "$tmp/fn.s" 2>/dev/null | awk '/^Total Cycles:/ {print $3}')
  printf '| %s | %d | %d | %d |\n' "$fn" "$(wc -l <"$tmp/fn.s")" "$one" $(( hundred / 100 ))
done
