#!/usr/bin/env bash
# Prints, as Markdown, the operation counts of every emitted function of the
# bundled models, from the committed generated/ headers (their table), and
# the length in lines of each function in the .cpp. docs/performance.md
# ("Operation counts of every emitted function") is this script's output.
#   ./scripts/operation-counts.sh [model...]     (default: all bundled models)
set -euo pipefail
cd "$(dirname "$0")/.."
models=("$@")
[ ${#models[@]} -gt 0 ] || models=(leg3 pendulum2 semisimple tripod15 tripod12)
for m in "${models[@]}"; do
  hpp=generated/$m.hpp cpp=generated/$m.cpp
  [ -f "$hpp" ] || { echo "operation-counts.sh: no $hpp" >&2; exit 2; }
  printf '**%s**\n\n| function | add | mul | div | sin/cos | sqrt | lines |\n|---|---:|---:|---:|---:|---:|---:|\n' "$m"
  # function lengths: from "void M::f(" (or "double M::f(") to the closing "}" at column 0
  awk -v m="$m" '
    FNR == NR {
      if (match($0, "^(void|double) " m "::[a-z_A-Z0-9]+\\(")) {
        name = substr($0, RSTART, RLENGTH - 1); sub("^(void|double) " m "::", "", name); start = FNR
      } else if ($0 == "}" && name != "") { lines[name] = FNR - start + 1; name = "" }
      next
    }
    /^\/\/ Operation counts per call/ { table = 1; next }
    table && /^\/\/   function / { next }
    table && /^\/\/   / {
      sub("^//   ", ""); n = split($0, f, " +")
      mark = ""
      if (f[2] == "*") { mark = " *"; for (i = 2; i < n; i++) f[i] = f[i + 1]; n-- }
      if (f[1] == "trig") printf "| trig (shared, once per q) | %s | %s | %s | %s | %s | |\n", f[n-4], f[n-3], f[n-2], f[n-1], f[n]
      else if (f[1] == "constants") printf "| constants (once per Params) | %s | %s | %s | %s | %s | |\n", f[n-4], f[n-3], f[n-2], f[n-1], f[n]
      else printf "| %s%s | %s | %s | %s | %s | %s | %s |\n", f[1], mark, f[2], f[3], f[4], f[5], f[6], lines[f[1]]
      next
    }
    table { exit }
  ' "$cpp" "$hpp"
  echo
done
