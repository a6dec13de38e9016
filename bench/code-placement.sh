#!/usr/bin/env bash
# Code placement: runs the builds of bench_code_placement.cpp (the same calls,
# their code 0, 16, 32, 48, 1 552 and 3 104 bytes further on) alternately,
# `rounds` times 8 repetitions each, and prints the fastest time of each call
# in each build and the spread between builds. The fastest of many runs is
# the statistic that a shared, loaded machine disturbs least.
# Usage: bench/code-placement.sh [build-dir] [rounds]
set -euo pipefail
build=${1:-build}
rounds=${2:-3}
pads="0 16 32 48 1552 3104"
for round in $(seq "$rounds"); do
  for pad in $pads; do
    "$build/bench/tripodyn_bench_placement_$pad" --benchmark_repetitions=8 --benchmark_min_time=0.05 \
      --benchmark_format=csv 2>/dev/null | grep '^"' | grep -v '_mean"\|_median"\|_stddev"\|_cv"' |
      awk -F, -v pad="$pad" '{gsub(/"/, "", $1); print $1, pad, $3}'
  done
done | awk -v pads="$pads" '
  { key = $1 " " $2; if (!(key in best) || $3 < best[key]) best[key] = $3; calls[$1] = 1 }
  END {
    n = split(pads, p, " ");
    printf "| call |"; for (i = 1; i <= n; ++i) printf " +%s B |", p[i]; print " spread |";
    printf "|---|"; for (i = 1; i <= n; ++i) printf "---:|"; print "---:|";
    for (c in calls) {
      lo = 1e30; hi = 0; printf "| %s |", c;
      for (i = 1; i <= n; ++i) { t = best[c " " p[i]]; printf " %.1f |", t; if (t < lo) lo = t; if (t > hi) hi = t }
      printf " %.1f %% |\n", 100 * (hi - lo) / lo;
    }
  }'
