#!/usr/bin/env python3
"""Issue 18's mesh-patch speed figure, before and after, in one run.

Runs bench_smooth (rand2 seed 1, in-sphere then minmax swapping, 6 passes of
opt:maxmin-sine, one thread) with each configuration in turn, ROUNDS times,
alternating them so that the machine's load falls on both alike, and prints
per configuration the median over the rounds of the per-call median and mean
microseconds, with the quality reached (which does not vary between rounds).

A configuration is a bench_smooth binary followed by its extra arguments,
separated by '::', for example

  scripts/bench_patch_speed.py --rounds 5 \\
      'OLD/bench/bench_smooth' \\
      'build/bench/bench_smooth :: --step-search halving' \\
      'build/bench/bench_smooth'

Run it holding the build lock (flock /tmp/tetopt-build.lock ...) so that no
build shares the cores.
"""
import argparse
import os
import shlex
import statistics
import subprocess
import sys

COMMON = ["--mesh", "rand2", "--seed", "1", "--passes", "6", "--swap", "insphere,minmax"]


def run(binary, extra, spec):
    env = dict(os.environ, OMP_NUM_THREADS="1", OMP_WAIT_POLICY="passive")
    out = subprocess.run([binary] + COMMON + extra + [spec], capture_output=True, text=True,
                         env=env, check=True)
    header = None
    for line in out.stdout.splitlines():
        cells = [c.strip() for c in line.strip().strip("|").split("|")]
        if header is None and "spec" in cells:
            header = cells
        elif header and len(cells) == len(header) and cells[1] == spec:
            return dict(zip(header, cells)), out.stderr.strip()
    raise SystemExit(f"bench_patch_speed: no row for {spec} from {binary}:\n{out.stdout}")


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--spec", default="opt:maxmin-sine")
    parser.add_argument("configs", nargs="+", help="'BINARY [:: ARGS]'")
    args = parser.parse_args()
    configs = []
    for text in args.configs:
        binary, _, extra = text.partition("::")
        configs.append((text, binary.strip(), shlex.split(extra)))
    rows = {text: [] for text, _, _ in configs}
    notes = {}
    for _ in range(args.rounds):
        for text, binary, extra in configs:
            row, note = run(binary, extra, args.spec)
            rows[text].append(row)
            notes[text] = note
    print(f"median of {args.rounds} rounds, alternating; load {os.getloadavg()[0]:.2f} at the end")
    print("| configuration | median us/call | mean us/call | values/call | min dihed | max dihed |"
          " <6 % |")
    print("|---|---:|---:|---:|---:|---:|---:|")
    for text, _, _ in configs:
        rs = rows[text]
        med = statistics.median(float(r["median us/call"]) for r in rs)
        mean = statistics.median(float(r["timed mean us/call"]) for r in rs)
        last = rs[-1]
        print(f"| {text} | {med:.2f} | {mean:.2f} | {last['values/call']} | {last['min dihed']} |"
              f" {last['max dihed']} | {last['<6 %']} |")
    for text, _, _ in configs:
        print(f"{text}: {notes[text]}", file=sys.stderr)


if __name__ == "__main__":
    main()
