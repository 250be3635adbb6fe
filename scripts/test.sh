#!/usr/bin/env bash
# The whole test suite, as CI runs it (.ci/run):
#  1. installs the packages (unless TETOPT_SKIP_SETUP=1);
#  2. builds everything in ./build (Release) and runs every test through CTest;
#  3. builds the suite again with clang, AddressSanitizer and
#     UndefinedBehaviorSanitizer in ./build-asan, with the fuzz targets, and
#     runs every test there (scripts/test_sanitize.sh; TETOPT_SKIP_SANITIZE=1
#     skips it);
#  4. fuzzes each reader for 60 s, two targets at a time (scripts/fuzz.sh;
#     TETOPT_SKIP_FUZZ=1 skips it).
# On a fresh 2-core machine, installing every package, the whole run took
# 2,599 s (43.3 min) at commit b74de15 (2026-12-23): the Release build
# spanned 1,329 s (2,681 s of CPU, 680 of them in python/bind_minimax.cpp,
# since cut to about 130), 414 tests 76 s, the sanitizer build 535 s and
# its 406 tests 406 s, fuzzing 3 min.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${TETOPT_SKIP_SETUP:-0}" != 1 ]; then bash scripts/setup.sh; fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j"$(nproc)"
(cd build && ctest --output-on-failure -j"$(nproc)" --timeout 900)
if [ "${TETOPT_SKIP_SANITIZE:-0}" != 1 ]; then
  bash scripts/test_sanitize.sh
  # The sanitizer build made the fuzz targets too.
  if [ "${TETOPT_SKIP_FUZZ:-0}" != 1 ]; then
    TETOPT_FUZZ_BUILD_DIR=build-asan TETOPT_FUZZ_NO_BUILD=1 TETOPT_FUZZ_JOBS=2 bash scripts/fuzz.sh 60
  fi
elif [ "${TETOPT_SKIP_FUZZ:-0}" != 1 ]; then
  TETOPT_FUZZ_JOBS=2 bash scripts/fuzz.sh 60
fi
