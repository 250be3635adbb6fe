#!/usr/bin/env bash
# Checks that no source file includes a header of a layer above its own
# (docs/ARCHITECTURE.md). The layers, lowest first:
#   minimax -> quality -> mesh/core -> mesh/io, mesh/measure, mesh/generate
#   -> mesh/swap, mesh/smooth -> mesh/reconnect (on swap) -> mesh/improve
#   -> mesh/report -> apps -> python
# io, measure and generate do not include each other; neither do swap and
# smooth. Prints one line per crossing include (FILE:LINE: ...) and exits
# 1 if there is any, 0 otherwise.
# Usage: scripts/check_layers.sh [SOURCE_DIR]
set -euo pipefail
root=${1:-$(cd "$(dirname "$0")/.." && pwd)}

# What each layer may include, besides itself.
allowed() {
  case $1 in
    minimax) echo "" ;;
    quality) echo "minimax" ;;
    mesh/core) echo "minimax quality" ;;
    mesh/io|mesh/measure|mesh/generate) echo "minimax quality mesh/core" ;;
    mesh/swap|mesh/smooth) echo "minimax quality mesh/core mesh/measure" ;;
    mesh/reconnect) echo "minimax quality mesh/core mesh/measure mesh/swap" ;;
    mesh/improve) echo "minimax quality mesh/core mesh/measure mesh/swap mesh/smooth mesh/reconnect" ;;
    mesh/report) echo "minimax quality mesh/core mesh/io mesh/measure mesh/generate mesh/swap mesh/smooth mesh/reconnect mesh/improve" ;;
    apps) echo "minimax quality mesh/core mesh/io mesh/measure mesh/generate mesh/swap mesh/smooth mesh/reconnect mesh/improve mesh/report" ;;
    python) echo "minimax quality mesh/core mesh/io mesh/measure mesh/generate mesh/swap mesh/smooth mesh/reconnect mesh/improve mesh/report apps" ;;
  esac
}

bad=0
cd "$root"
for dir in minimax quality mesh/core mesh/io mesh/measure mesh/generate mesh/swap mesh/smooth mesh/reconnect mesh/improve mesh/report apps python; do
  [ -d "$dir" ] || continue
  # One awk pass per layer: the include's layer is its first path component,
  # or the first two under mesh/.
  out=$(grep -Hn '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$dir"/*.h "$dir"/*.cpp 2>/dev/null |
    awk -v dir="$dir" -v ok=" $dir $(allowed "$dir") " '
      {
        split($0, part, ":"); file = part[1]; line = part[2]
        if (!match($0, /"[^"]*"/)) next
        target = substr($0, RSTART + 1, RLENGTH - 2)
        n = split(target, c, "/")
        if (n < 2) next
        if (c[1] == "minimax" || c[1] == "quality" || c[1] == "apps" || c[1] == "python") layer = c[1]
        else if (c[1] == "mesh") layer = (n > 2 ? "mesh/" c[2] : "mesh/?")
        else next
        if (index(ok, " " layer " ") == 0)
          printf "%s:%s: includes \"%s\": %s may not include %s (docs/ARCHITECTURE.md)\n", file, line, target, dir, layer
      }') || true
  if [ -n "$out" ]; then
    echo "$out"
    bad=1
  fi
done
# Sources directly in mesh/ belong to no layer.
for f in mesh/*.h mesh/*.cpp; do
  [ -e "$f" ] || continue
  echo "$f: a source outside the layers of mesh/ (put it in the folder that owns its concern)"
  bad=1
done
exit $bad
