#!/usr/bin/env bash
# The long version of the randomized property test (tests/mesh/improve/test_properties.cpp):
# SEEDS generated meshes of up to POINTS vertices through every swap option
# and every smoother. CI runs 3 seeds of up to 120 vertices.
#   scripts/test_properties_long.sh [SEEDS] [POINTS]     (default 100 400)
set -euo pipefail
cd "$(dirname "$0")/.."
if [ ! -d build ]; then cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release; fi
cmake --build build -j"$(nproc)" --target test_properties
TETOPT_PROPERTY_SEEDS=${1:-100} TETOPT_PROPERTY_POINTS=${2:-400} build/tests/mesh/test_properties
