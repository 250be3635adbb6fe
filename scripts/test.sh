#!/usr/bin/env bash
# Installs the packages (unless TETOPT_SKIP_SETUP=1), builds everything in
# ./build and runs the whole test suite through CTest, then fuzzes each
# reader for 60 s, two targets at a time (scripts/fuzz.sh; TETOPT_SKIP_FUZZ=1
# skips it). TETOPT_SANITIZE_TESTS=1 also runs the whole suite under ASan +
# UBSan (scripts/test_sanitize.sh); it is off by default because it takes
# about 40 min on a 2-core machine (docs/RELIABILITY.md, section 3).
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${TETOPT_SKIP_SETUP:-0}" != 1 ]; then bash scripts/setup.sh; fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
(cd build && ctest --output-on-failure -j"$(nproc)" --timeout 900)
if [ "${TETOPT_SKIP_FUZZ:-0}" != 1 ]; then TETOPT_FUZZ_JOBS=2 bash scripts/fuzz.sh 60; fi
if [ "${TETOPT_SANITIZE_TESTS:-0}" = 1 ]; then bash scripts/test_sanitize.sh; fi
