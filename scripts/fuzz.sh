#!/usr/bin/env bash
# Builds the libFuzzer targets (the "fuzz" preset: clang, ASan + UBSan) in
# ./build-fuzz and runs each for SECONDS (default 60), one after the other,
# or TETOPT_FUZZ_JOBS (default 1) at a time. TETOPT_FUZZ_BUILD_DIR=build-asan
# with TETOPT_FUZZ_NO_BUILD=1 runs the targets that the "sanitize" preset
# built beside the test suite (scripts/test.sh does that).
#   scripts/fuzz.sh [SECONDS] [FORMAT...]     FORMAT: medit gmsh vtk vtu tetgen
# Seeds come from tests/data and tests/data/bad; the grown corpus is kept in
# BUILD_DIR/corpus/FORMAT for the next run. Any crash, leak, timeout or
# out-of-memory fails the script; the input is saved as
# BUILD_DIR/artifacts/FORMAT-crash-... (add it to tests/data/bad/).
# TETOPT_FUZZ_NO_BUILD=1 skips the build (for runs after a build made elsewhere).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-60}
shift || true
formats=("$@")
if [ ${#formats[@]} -eq 0 ]; then formats=(medit gmsh vtk vtu tetgen); fi

targets=()
for f in "${formats[@]}"; do targets+=("fuzz_$f"); done
if [ "${TETOPT_FUZZ_NO_BUILD:-0}" != 1 ]; then
  cmake --preset fuzz > /dev/null
  cmake --build --preset fuzz -j"$(nproc)" --target "${targets[@]}"
fi

data=tests/data
out=${TETOPT_FUZZ_BUILD_DIR:-build-fuzz}

# Writes the seed inputs of one format into directory $2.
make_seeds() {
  local format=$1 dir=$2 f base
  rm -rf "$dir"
  mkdir -p "$dir"
  case $format in
    medit) cp "$data"/*.mesh "$data"/bad/*.mesh "$dir"/ ;;
    gmsh) cp "$data"/*.msh "$data"/bad/*.msh "$dir"/ ;;
    vtk) cp "$data"/*.vtk "$data"/bad/*.vtk "$dir"/ ;;
    vtu) cp "$data"/*.vtu "$data"/bad/*.vtu "$dir"/ ;;
    tetgen)
      # One input per mesh: node, NUL, ele, and NUL, face if there is one.
      for f in "$data"/*.node "$data"/bad/*.node "$data"/bad/*.ele; do
        base=${f%.*}
        [ -f "$base.node" ] || continue
        {
          cat "$base.node"
          printf '\0'
          if [ -f "$base.ele" ]; then cat "$base.ele"; fi
          if [ -f "$base.face" ]; then printf '\0'; cat "$base.face"; fi
        } > "$dir/$(basename "$base")"
      done ;;
  esac
}

# Runs one target; its output goes to $out/logs/FORMAT.log. Fails on a finding.
run_one() {
  local format=$1 seeds=$out/seeds/$1 corpus=$out/corpus/$1 log=$out/logs/$1.log
  if ! ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
      "$out/fuzz/fuzz_$format" -max_total_time="$seconds" -max_len=32768 -timeout=10 \
      -rss_limit_mb=2048 -dict="fuzz/$format.dict" -artifact_prefix="$out/artifacts/$format-" \
      -print_final_stats=1 "$corpus" "$seeds" > "$log" 2>&1; then
    tail -n 60 "$log"
    echo "fuzz_$format: FAILED (input saved under $out/artifacts/, log $log)" >&2
    return 1
  fi
  echo "fuzz_$format: $(grep -E '^stat::number_of_executed_units|^Done' "$log" | tr '\n' ' ')"
}

jobs=${TETOPT_FUZZ_JOBS:-1}
mkdir -p "$out/artifacts" "$out/logs"
failed=0
running=0
for format in "${formats[@]}"; do
  make_seeds "$format" "$out/seeds/$format"
  mkdir -p "$out/corpus/$format"
  echo "fuzz_$format: ${seconds}s, $(ls "$out/seeds/$format" | wc -l) seeds, $(ls "$out/corpus/$format" | wc -l) corpus files"
  run_one "$format" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || failed=1
    running=$((running - 1))
  fi
done
while [ "$running" -gt 0 ]; do
  wait -n || failed=1
  running=$((running - 1))
done
if [ "$failed" != 0 ]; then
  echo "fuzzing found something: see above" >&2
  exit 1
fi
echo "all fuzz targets ran ${seconds}s without a finding"
