#!/usr/bin/env bash
# Mutation check (issue 22): does the test suite catch deliberate faults?
# Copies a commit's tree (git archive, so the copy holds no build and no
# uncommitted change) to WORK/src, builds it once in WORK/build, then for
# each fault: applies it (one text replacement in one file), rebuilds
# incrementally, runs the suite, restores the file. A fault is caught if a
# test fails; a fault whose text is not found, or that does not build, is
# reported as such (a broken check, not a caught fault). Every build and
# every ctest run takes the shared lock /tmp/tetopt-build.lock on its own.
#
# Usage: scripts/mutation_check.sh [COMMIT] [WORK] [FAULT...]
#   COMMIT  default HEAD; WORK default /tmp/tetopt-mut
#   FAULT   names of faults to run (default: all); `--list` lists them
# Environment: TETOPT_MUT_JOBS (default 2), TETOPT_MUT_CTEST_ARGS (extra
# ctest arguments, e.g. "-R test_cli" for a subset; default: the whole
# suite), TETOPT_MUT_REUSE=1 (keep WORK's copy and build from an earlier
# run of the same commit and append to its table).
# Prints one table row per fault and writes WORK/table.md.
set -uo pipefail

repo=$(cd "$(dirname "$0")/.." && pwd)
list=false
[ "${1:-}" = --list ] && list=true
commit=${1:-HEAD}
work=${2:-/tmp/tetopt-mut}
shift $(( $# >= 2 ? 2 : $# ))
jobs=${TETOPT_MUT_JOBS:-2}
lock=/tmp/tetopt-build.lock
python=/usr/bin/python3

# Four entries per fault: name, file, the text to find (exactly once), its
# replacement. The first twelve are issue 22's list.
faults=(
  $'swap-does-nothing' $'mesh/swap/swap.cpp' $'  SwapSummary summary;\n  SwapContext context(' $'  SwapSummary summary;\n  if (!options.criteria.empty()) return summary;\n  SwapContext context('
  $'smoother-keeps-input' $'mesh/smooth/vertex_smoother.cpp' $'  mesh_.SetPoint(v, proposal.x);' $'  mesh_.SetPoint(v, mesh_.Point(v));'
  $'orient3d-no-exact-stage' $'mesh/core/predicates.cpp' $'  return Orient3dExact(a, b, c, d, PredicateStage::kDifferences).sign;' $'  const double ux = b[0] - a[0], uy = b[1] - a[1], uz = b[2] - a[2];\n  const double vx = c[0] - a[0], vy = c[1] - a[1], vz = c[2] - a[2];\n  const double wx = d[0] - a[0], wy = d[1] - a[1], wz = d[2] - a[2];\n  const double det = ux * (vy * wz - vz * wy) + uy * (vz * wx - vx * wz) + uz * (vx * wy - vy * wx);\n  return (det > 0) - (det < 0);'
  $'insphere-sign-flipped' $'mesh/core/predicates.h' $'  if (sign != predicates_internal::kUndecided) [[likely]] return sign;\n  return predicates_internal::InSphereAdaptive(a, b, c, d, e);' $'  if (sign != predicates_internal::kUndecided) [[likely]] return -sign;\n  return -predicates_internal::InSphereAdaptive(a, b, c, d, e);'
  $'writer-drops-last-tet' $'mesh/io/io_medit.cpp' $'    for (std::size_t i = 0; i < d.tets.size(); ++i) {\n      const Tet& t = d.tets[i];' $'    for (std::size_t i = 0; i + 1 < d.tets.size(); ++i) {\n      const Tet& t = d.tets[i];'
  $'reader-ignores-boundary-tags' $'mesh/io/io_medit.cpp' $'    t.tag = in.Int("a triangle reference");' $'    t.tag = 1 + 0 * in.Int("a triangle reference");'
  $'solver-one-iteration' $'minimax/solver.h' $'      if (summary.iterations >= options_.max_iterations) {' $'      if (summary.iterations >= 1) {'
  $'kuhn-tucker-always-stops' $'minimax/solver.h' $'      if (d_norm <= options_.kkt_tolerance * std::sqrt(hull_.MaxSquaredNorm())) {' $'      if (d_norm >= 0.0) {'
  $'quality-bin-off-by-one' $'mesh/measure/quality_report.cpp' $'      const int bin = std::clamp(static_cast<int>(std::floor(x)), 0, 179);' $'      const int bin = std::clamp(static_cast<int>(std::floor(x)) + 1, 0, 179);'
  $'hex-scaled-jacobian-ignores-a-corner' $'quality/hex_criterion.h' $'    HexCornerScaledJacobians(hex, values);' $'    HexCornerScaledJacobians(hex, values);\n    values[7] = 1.0;'
  $'atomic-writer-in-place' $'mesh/io/atomic_file.cpp' $'      fd_ = ::open(temp_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);' $'      fd_ = ::open((temp_ = target_).c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0666);'
  $'sigint-ignored' $'apps/interrupt.cpp' $'extern "C" void OnSigint(int) { interrupt_flag = 1; }' $'extern "C" void OnSigint(int) {}'
  $'dihedral-normals-from-p0-edges' $'mesh/measure/quality_report.cpp' $'    const Eigen::Vector3d d[3] = {q[c[1]] - q[c[0]], q[c[2]] - q[c[1]], q[c[0]] - q[c[2]]};' $'    const Eigen::Vector3d d[3] = {(q[c[1]] - q[0]) - (q[c[0]] - q[0]), (q[c[2]] - q[0]) - (q[c[1]] - q[0]),\n                                  (q[c[0]] - q[0]) - (q[c[2]] - q[0])};'
  $'cli-parse-error-two-lines' $'apps/main.cpp' $'    if (e.get_exit_code() == 0) return app.exit(e);' $'    if (e.get_exit_code() != 12345) return app.exit(e) == 0 ? 0 : 2;'
  $'colouring-ignores-ranking' $'mesh/smooth/smooth_schedule.cpp' $'    colouring_ = ColourVertices(mesh_, topology_.incidence, order);' $'    colouring_ = ColourVertices(mesh_, topology_.incidence, [&] {\n      std::vector<Index> sorted = order;\n      std::sort(sorted.begin(), sorted.end());\n      return sorted;\n    }());'
)

if $list; then
  for ((k = 0; k < ${#faults[@]}; k += 4)); do echo "${faults[k]}"; done
  exit 0
fi
wanted=("$@")

# Replaces the one occurrence of $3 in file $2 by $4; exit 3 if it is not there exactly once.
apply() {
  "$python" - "$1" "$2" "$3" <<'PY'
import sys
path, old, new = sys.argv[1:4]
text = open(path).read()
if text.count(old) != 1:
    sys.exit(3)
open(path, "w").write(text.replace(old, new))
PY
}

mkdir -p "$work"
src=$work/src
build=$work/build
log=$work/logs
table=$work/table.md
if [ "${TETOPT_MUT_REUSE:-0}" = 1 ] && [ -f "$build/build.ninja" ] && [ -f "$log/baseline.txt" ]; then
  # A copy and build left by an earlier run (whose suite passed): new rows
  # are appended to its table.
  echo "mutation check reusing $src"
else
  rm -rf "$src"
  mkdir -p "$src" "$log"
  git -C "$repo" archive "$commit" | tar -x -C "$src" || { echo "cannot archive $commit" >&2; exit 1; }
  echo "mutation check of $(git -C "$repo" rev-parse --short "$commit") in $src"
  cmake -S "$src" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=Release >"$log/configure.txt" 2>&1 ||
    { echo "configure failed: $log/configure.txt" >&2; exit 1; }
  start=$(date +%s)
  flock "$lock" cmake --build "$build" -j"$jobs" >"$log/build.txt" 2>&1 ||
    { echo "the unmutated tree does not build: $log/build.txt" >&2; exit 1; }
  # The unmutated suite must pass, or no failure below means anything.
  # shellcheck disable=SC2086
  flock "$lock" ctest --test-dir "$build" -j"$jobs" --timeout 300 ${TETOPT_MUT_CTEST_ARGS:-} >"$log/baseline.txt" 2>&1 ||
    { echo "the unmutated suite fails: $log/baseline.txt" >&2; rm -f "$log/baseline.txt"; exit 1; }
  echo "baseline: $(grep -E 'tests passed' "$log/baseline.txt") (build and suite $(( $(date +%s) - start )) s)"
  {
    echo "| fault | file | result | failing tests (first 3) | seconds |"
    echo "|---|---|---|---|---:|"
  } >"$table"
fi
caught=0 missed=0 broken=0
for ((k = 0; k < ${#faults[@]}; k += 4)); do
  name=${faults[k]} file=${faults[k + 1]} old=${faults[k + 2]} new=${faults[k + 3]}
  if [ ${#wanted[@]} -gt 0 ] && [[ " ${wanted[*]} " != *" $name "* ]]; then continue; fi
  t0=$(date +%s)
  cp "$src/$file" "$work/pristine"
  result="" failing=""
  if ! apply "$src/$file" "$old" "$new"; then
    result="not applied (text not found)"
    broken=$((broken + 1))
  elif ! flock "$lock" cmake --build "$build" -j"$jobs" >"$log/$name.build.txt" 2>&1; then
    result="does not build"
    broken=$((broken + 1))
  else
    # shellcheck disable=SC2086
    if flock "$lock" ctest --test-dir "$build" -j"$jobs" --timeout 300 ${TETOPT_MUT_CTEST_ARGS:-} \
        >"$log/$name.ctest.txt" 2>&1; then
      result="**missed**"
      missed=$((missed + 1))
    else
      result="caught"
      caught=$((caught + 1))
      failing=$(sed -n '/The following tests FAILED/,$p' "$log/$name.ctest.txt" | grep -E '^\s+[0-9]+ - ' |
                sed -E 's/^\s+[0-9]+ - //; s/ \((Failed|Timeout|SEGFAULT|Subprocess aborted|Not Run|Exception)\)$//' |
                head -3 | paste -sd ';' - | sed 's/;/; /g')
      count=$(grep -cE '^\s+[0-9]+ - ' <(sed -n '/The following tests FAILED/,$p' "$log/$name.ctest.txt"))
      failing="$count failed: $failing"
    fi
  fi
  cp "$work/pristine" "$src/$file"
  seconds=$(( $(date +%s) - t0 ))
  printf '%-40s %-28s %s\n' "$name" "$result" "$failing"
  echo "| $name | \`$file\` | $result | ${failing//|/\\|} | $seconds |" >>"$table"
done
echo "caught $caught, missed $missed, not applicable $broken; table in $table"
[ "$missed" -eq 0 ] && [ "$broken" -eq 0 ]
