#!/usr/bin/env bash
# Builds the whole test suite with clang, AddressSanitizer (with
# LeakSanitizer) and UndefinedBehaviorSanitizer in ./build-asan (the
# "sanitize" preset of CMakePresets.json: -O2, no benchmarks or examples)
# and runs it. Any memory error, leak or undefined behaviour fails the test
# that hit it. scripts/test.sh runs this after the Release suite.
set -euo pipefail
cd "$(dirname "$0")/.."
jobs="$(nproc)"
cmake --preset sanitize
cmake --build --preset sanitize -j"$jobs"
ctest --preset sanitize -j"$jobs"
