#!/usr/bin/env bash
# The layer check passes on the source tree, and fails, naming the file and
# line, on copies of it with a wrong include planted: io including swap,
# core including smooth, minimax including mesh, apps including python,
# and a file outside the layers of mesh/.
set -euo pipefail
source_dir=$1
check="$source_dir/scripts/check_layers.sh"
bash "$check" "$source_dir"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
plant() {  # plant FILE LINE: copies the tree, appends LINE to FILE, expects a failure naming FILE
  rm -rf "$work/tree"
  mkdir -p "$work/tree"
  cp -r "$source_dir/minimax" "$source_dir/quality" "$source_dir/mesh" "$source_dir/apps" "$source_dir/python" "$work/tree"
  echo "$2" >> "$work/tree/$1"
  if out=$(bash "$check" "$work/tree"); then
    echo "check_layers passed with $2 in $1" >&2
    exit 1
  fi
  echo "$out" | grep -q "^$1:[0-9]*: includes" || { echo "no line naming $1: $out" >&2; exit 1; }
  [ "$(echo "$out" | wc -l)" -eq 1 ] || { echo "more than the planted crossing: $out" >&2; exit 1; }
}
plant mesh/io/mesh_io.cpp '#include "mesh/swap/swap.h"'
plant mesh/core/tet_mesh.h '#include "mesh/smooth/smooth.h"'
plant minimax/solver.h '#include "mesh/core/tet_mesh.h"'
plant mesh/swap/flip.cpp '#include "mesh/smooth/vertex_smoother.h"'
plant apps/main.cpp '#include "python/bindings.h"'
rm -rf "$work/tree" && mkdir -p "$work/tree"
cp -r "$source_dir/minimax" "$source_dir/quality" "$source_dir/mesh" "$source_dir/apps" "$source_dir/python" "$work/tree"
echo '// stray' > "$work/tree/mesh/stray.cpp"
if bash "$check" "$work/tree" > "$work/out.txt"; then echo "a stray mesh/stray.cpp passed" >&2; exit 1; fi
grep -q "mesh/stray.cpp" "$work/out.txt"
echo "check_layers: the tree passes; 6 planted crossings each fail with their file named"
