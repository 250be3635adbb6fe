#!/usr/bin/env bash
# Installs every Debian 12 package that tetopt's build, tests and benchmarks need.
# Run as root on a fresh machine. Safe to run again.
set -euo pipefail
export DEBIAN_FRONTEND=noninteractive
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update
# clang (14 on Debian 12) builds the sanitizer suite and the libFuzzer
# targets (scripts/test_sanitize.sh, scripts/fuzz.sh); libclang-rt-14-dev
# holds libFuzzer and the sanitizer runtimes and libomp-14-dev clang's
# OpenMP, which clang only recommends.
$SUDO apt-get install -y --no-install-recommends \
  build-essential cmake ninja-build pkg-config \
  libeigen3-dev libceres-dev libboost-dev \
  catch2 libbenchmark-dev libcli11-dev nlohmann-json3-dev \
  time chromium clang libclang-rt-14-dev libomp-14-dev
# The Python package (python/) and its tests, against Debian's python3:
# pybind11 builds it, pytest runs tests/python, meshio and numpy are its
# interfaces, matplotlib draws examples/python/compare_objectives.py.
$SUDO apt-get install -y --no-install-recommends \
  python3 python3-dev python3-pybind11 pybind11-dev python3-numpy python3-meshio python3-pytest \
  python3-matplotlib
# Only for scripts/results.sh (docs/RESULTS.md): Gmsh meshes the application
# stand-ins of data/geo. CI does not need it.
if [ "${TETOPT_SETUP_RESULTS:-0}" = 1 ]; then
  $SUDO apt-get install -y --no-install-recommends gmsh python3
fi
