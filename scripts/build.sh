#!/usr/bin/env bash
# Configures (CMake + Ninja, Release) and builds into ./build: everything, or the targets named.
# The build regenerates generated/ from models/ when a model or the generator changed.
#   scripts/build.sh                      # everything (the programs, libraries, tests, benchmarks)
#   scripts/build.sh tripodyn-gen tripodyn  # only those (and what they need)
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
targets=()
for t in "$@"; do targets+=(--target "$t"); done
cmake --build build -j "$(nproc)" "${targets[@]}"
