#!/usr/bin/env bash
# Configures (CMake + Ninja, Release) and builds everything into ./build.
# The build regenerates generated/ from models/ when a model or the generator changed.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j "$(nproc)"
