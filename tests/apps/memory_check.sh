#!/usr/bin/env bash
# Memory check of issue 8: the whole pipeline (swap insphere,minmax, then
# opt:maxmin-sine smoothing on 2 threads) must stay within LIMIT bytes of
# peak resident memory per tet. The peak (maximum resident set size from
# /usr/bin/time) is measured on a large and on a small generated mesh; the
# small run is the fixed baseline (executable, shared libraries, allocator
# arenas, thread stacks), so (big - small) / (tets_big - tets_small) is what
# each further tet costs. Two passes: the state does not grow with passes.
# Usage: memory_check.sh TETOPT WORKDIR [POINTS] [LIMIT]
set -euo pipefail
tetopt=$1
dir=$2
points=${3:-35000}
limit=${4:-150}
mkdir -p "$dir"

tets() { awk '/^ *Tetrahedra/ { getline; print $1; exit }' "$1"; }
# The peak of one improve run; a run that fails (a crash included: time(1)
# passes the status on) fails the check, since its peak means nothing.
peak_kb() {
  rm -f "$dir/out.mesh"
  local status=0
  /usr/bin/time -f %M -o "$dir/rss.txt" "$tetopt" improve "$1" -o "$dir/out.mesh" \
    --swap insphere,minmax --smooth opt:maxmin-sine --passes 2 --threads 2 >/dev/null 2>"$dir/improve.err" ||
    status=$?
  if [ "$status" -ne 0 ] || [ ! -s "$dir/out.mesh" ]; then
    echo "memory check failed: tetopt improve $1 exited with status $status" >&2
    tail -n 5 "$dir/improve.err" >&2
    return 1
  fi
  tail -n 1 "$dir/rss.txt"
}

"$tetopt" generate uniform --points 300 -o "$dir/small.mesh" >/dev/null 2>&1
"$tetopt" generate uniform --points "$points" -o "$dir/big.mesh" >/dev/null 2>&1
small_tets=$(tets "$dir/small.mesh")
big_tets=$(tets "$dir/big.mesh")
small_kb=$(peak_kb "$dir/small.mesh") || exit 1
big_kb=$(peak_kb "$dir/big.mesh") || exit 1
per_tet=$(( (big_kb - small_kb) * 1024 / (big_tets - small_tets) ))
echo "baseline ${small_kb} KB (${small_tets} tets); ${big_kb} KB for ${big_tets} tets;" \
     "${per_tet} bytes per further tet (limit ${limit}); $(( big_kb * 1024 / big_tets )) bytes per tet overall"
if [ "$per_tet" -gt "$limit" ]; then
  echo "memory check failed: ${per_tet} > ${limit} bytes per tet" >&2
  exit 1
fi
