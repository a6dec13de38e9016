#!/usr/bin/env bash
# Installs tripodyn's build and test dependencies from Debian 12 packages
# (README "Dependencies" says why each one is there). Needs root or sudo.
set -euo pipefail
SUDO=""
if [ "$(id -u)" != 0 ]; then SUDO=sudo; fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends \
  g++ cmake ninja-build pkg-config git \
  libginac-dev libcln-dev \
  libeigen3-dev libfmt-dev libyaml-cpp-dev libcli11-dev nlohmann-json3-dev libboost-dev \
  liburdfdom-dev libtinyxml-dev \
  catch2 libbenchmark-dev liborocos-kdl-dev \
  gnuplot-nox valgrind libjs-three chromium \
  python3-dev python3-numpy pybind11-dev python3-pytest python3-matplotlib \
  clang-14 libclang-rt-14-dev >/dev/null
echo "tripodyn: dependencies installed"
