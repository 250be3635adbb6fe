#!/usr/bin/env bash
# Compares two builds of a Google Benchmark binary on a noisy machine: runs
# them in alternation, ROUNDS times, each with --benchmark_repetitions=5,
# and prints per benchmark the median of the per-round medians of each and
# the median of the paired ratios B/A.
#   scripts/bench_ab.sh ROUNDS OLD/bench/bench_swap build/bench/bench_swap
set -euo pipefail
if [ $# -ne 3 ]; then
  echo "usage: $0 ROUNDS BINARY_A BINARY_B" >&2
  exit 2
fi
rounds=$1 a=$2 b=$3
out=$(mktemp)
trap 'rm -f "$out"' EXIT
for _ in $(seq "$rounds"); do
  for bin in "$a" "$b"; do
    "$bin" --benchmark_repetitions=5 --benchmark_report_aggregates_only=true 2>/dev/null |
      awk -v bin="$bin" '/_median/ {print bin, $1, $4, $5}'
  done
done >"$out"
/usr/bin/python3 - "$a" "$b" "$out" <<'PY'
import collections, statistics, sys
a, b, path = sys.argv[1:4]
runs = collections.defaultdict(list)
units = {}
for line in open(path):
    binary, name, value, unit = line.split()
    runs[(binary, name)].append(float(value))
    units[name] = unit
for name in sorted(units, reverse=True):
    xa, xb = runs[(a, name)], runs[(b, name)]
    ratio = statistics.median(y / x for x, y in zip(xa, xb))
    print(f"{name:34s} A {statistics.median(xa):8.3f} {units[name]}  "
          f"B {statistics.median(xb):8.3f} {units[name]}  B/A {ratio:.3f}  ({len(xa)} rounds)")
PY
