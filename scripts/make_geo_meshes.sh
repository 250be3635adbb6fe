#!/usr/bin/env bash
# Meshes the application stand-ins of data/geo/*.geo with Gmsh (Debian's
# gmsh package: TETOPT_SETUP_RESULTS=1 bash scripts/setup.sh installs it)
# and checks that tetopt reads each one. Gmsh's optimizers are off and the
# 3D algorithm is plain Delaunay, so the meshes keep their poor tets, like
# the paper's application meshes before smoothing.
# Usage: scripts/make_geo_meshes.sh OUTDIR [TETOPT]
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:?usage: make_geo_meshes.sh OUTDIR [TETOPT]}
tetopt=${2:-$here/build/apps/tetopt}
command -v gmsh >/dev/null || { echo "make_geo_meshes.sh: gmsh is not installed (TETOPT_SETUP_RESULTS=1 bash scripts/setup.sh)" >&2; exit 2; }
mkdir -p "$out"
for geo in "$here"/data/geo/*.geo; do
  name=$(basename "$geo" .geo)
  gmsh -3 "$geo" -o "$out/$name.msh" -format msh41 -nt 1 \
    -setnumber Mesh.Optimize 0 -setnumber Mesh.OptimizeNetgen 0 -setnumber Mesh.Algorithm3D 1 \
    -setnumber Mesh.Binary 0 >"$out/$name.gmsh.log" 2>&1 || { tail -20 "$out/$name.gmsh.log" >&2; exit 1; }
  if grep -q '^Error' "$out/$name.gmsh.log"; then grep '^Error' "$out/$name.gmsh.log" >&2; exit 1; fi
  "$tetopt" quality "$out/$name.msh" | sed -n 2p
done
