#!/usr/bin/env bash
# Regenerates the study behind docs/RESULTS.md with one command: generates
# rand1 and rand2 (seed 1), meshes the Gmsh stand-ins of the paper's
# application meshes (data/geo), runs every experiment of `tetopt study` on
# all five, and rewrites the generated section of docs/RESULTS.md from the
# study's report.json (the prose around it was written from the run named
# there; read it again after regenerating).
# Usage: scripts/results.sh [OUTDIR]   (default build/results; needs a
# built build/apps/tetopt, python3 and gmsh)
set -euo pipefail
here=$(cd "$(dirname "$0")/.." && pwd)
out=${1:-$here/build/results}
tetopt=${TETOPT:-$here/build/apps/tetopt}
mkdir -p "$out/meshes"
"$tetopt" generate rand1 --seed 1 -o "$out/meshes/rand1.mesh"
"$tetopt" generate rand2 --seed 1 -o "$out/meshes/rand2.mesh"
bash "$here/scripts/make_geo_meshes.sh" "$out/meshes" "$tetopt"
cd "$out/meshes"
nice -n 10 "$tetopt" study rand1.mesh rand2.mesh boiler.msh tire.msh wing.msh --out "$out/study" 2>&1 | tee "$out/study.log"
python3 "$here/scripts/results_tables.py" "$out/study/report.json" "$here/docs/RESULTS.md"
echo "results.sh: report in $out/study/report.md, docs/RESULTS.md updated"
