#!/usr/bin/env bash
# All-hex test meshes from Gmsh (Debian's gmsh: TETOPT_SETUP_RESULTS=1
# bash scripts/setup.sh installs it): the CAD-like parts of data/geo/hex
# and the application stand-ins of data/geo, each meshed with tets and then
# subdivided into hexes (Mesh.SubdivisionAlgorithm 2), as a Gmsh user makes
# unstructured all-hex meshes. Checks that tetopt reads each one; a mesh
# that tetopt refuses (Gmsh's subdivision folds the boiler's thin tubes) is
# reported and removed.
# Usage: scripts/make_hex_meshes.sh OUTDIR [TETOPT]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: make_hex_meshes.sh OUTDIR [TETOPT]}
tetopt=${2:-$here/build/apps/tetopt}
command -v gmsh >/dev/null || { echo "make_hex_meshes.sh: gmsh is not installed (TETOPT_SETUP_RESULTS=1 bash scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
# name geo clscale: the bracket at 1.2 keeps it near 10k hexes.
while read -r name geo scale; do
  gmsh -3 "$here/$geo" -clscale "$scale" -o "$out/$name.msh" -format msh41 -nt 1 \
    -setnumber Mesh.SubdivisionAlgorithm 2 -setnumber Mesh.Binary 0 >"$out/$name.gmsh.log" 2>&1 ||
    { tail -20 "$out/$name.gmsh.log" >&2; exit 1; }
  if ! line=$("$tetopt" quality "$out/$name.msh" --element hex 2>&1); then
    echo "$name: refused: $line" >&2
    rm -f "$out/$name.msh"
    continue
  fi
  echo "$line" | sed -n 2p
done <<'LIST'
box_hole data/geo/hex/box_hole.geo 1
bracket data/geo/hex/bracket.geo 1.2
tire data/geo/tire.geo 1
wing data/geo/wing.geo 1
boiler data/geo/boiler.geo 1
LIST
