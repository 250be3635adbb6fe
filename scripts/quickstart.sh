#!/usr/bin/env bash
# The main job on a built-in mesh: installs the packages, builds tetopt,
# generates the paper's rand1 mesh, improves it with the paper's best
# pipeline (in-sphere then minmax swapping, then six passes of maxmin-sine
# optimization-based smoothing) and prints the before/after quality table.
set -euo pipefail
cd "$(dirname "$0")/.."
if [ "${TETOPT_SKIP_SETUP:-0}" != 1 ]; then bash scripts/setup.sh; fi
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release > /dev/null
cmake --build build -j"$(nproc)" --target tetopt
out=${TETOPT_OUT:-out}
mkdir -p "$out"
tetopt=./build/apps/tetopt
$tetopt generate rand1 --seed 1 -o "$out/rand1.mesh"
$tetopt improve "$out/rand1.mesh" -o "$out/rand1-improved.mesh" \
  --swap insphere,minmax --smooth opt:maxmin-sine --passes 6 --json "$out/rand1-report.json"
# Beyond the paper: edge removal, multi-face removal and focused smoothing (docs/RECONNECT.md).
$tetopt improve "$out/rand1.mesh" -o "$out/rand1-aggressive.mesh" --preset aggressive --json "$out/rand1-aggressive.json"
$tetopt quality "$out/rand1.mesh" --svg "$out/rand1-before.svg" --log > /dev/null
$tetopt quality "$out/rand1-improved.mesh" --svg "$out/rand1-after.svg" --log > /dev/null
echo "meshes, report and histograms are in $out/"
