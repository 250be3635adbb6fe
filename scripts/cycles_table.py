#!/usr/bin/env python3
"""Swap-then-smooth cycles (tetopt improve --cycles) on rand1 and rand2.

    scripts/cycles_table.py TETOPT [--seeds 1-5] [--cycles 4] [--smooth opt:maxmin-sine]

For each mesh: the paper's pipeline (cycle 1) beside the mesh that
--cycles N keeps, the worst angle from either end after each cycle, and the
wall time of the whole run. Prints a Markdown table.
"""
import argparse
import json
import os
import subprocess
import tempfile


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("tetopt")
    ap.add_argument("--seeds", default="1-5")
    ap.add_argument("--cycles", type=int, default=4)
    ap.add_argument("--smooth", default="opt:maxmin-sine")
    a = ap.parse_args()
    first, last = (int(x) for x in a.seeds.split("-"))
    print(f"| mesh | seed | cycle 1: min / max / <12 % / >168 % | kept cycle | kept: min / max / <12 % / >168 % "
          f"| worst end by cycle | seconds |")
    print("|---|---:|---|---:|---|---|---:|")
    fmt = lambda q: (f"{q['min_dihedral']:.3g} / {q['max_dihedral']:.5g} / {q['pct_below_12']:.3g} / "
                     f"{q['pct_above_168']:.3g}")
    with tempfile.TemporaryDirectory() as d:
        for seed in range(first, last + 1):
            for kind in ("rand1", "rand2"):
                mesh = os.path.join(d, f"{kind}-{seed}.mesh")
                subprocess.run([a.tetopt, "generate", kind, "--seed", str(seed), "-o", mesh], check=True,
                               capture_output=True)
                r = subprocess.run([a.tetopt, "improve", mesh, "-o", os.path.join(d, "out.mesh"), "--swap",
                                    "insphere,minmax", "--smooth", a.smooth, "--cycles", str(a.cycles),
                                    "--json", "-"], check=True, capture_output=True, text=True)
                j = json.loads(r.stdout)
                cycles = j["cycles"]
                ends = " / ".join(f"{c['worst_end_angle']:.3g}" for c in cycles["list"])
                print(f"| {kind} | {seed} | {fmt(cycles['list'][0]['after'])} | {cycles['kept_cycle']} | "
                      f"{fmt(j['after'])} | {ends} | {j['limits']['elapsed_seconds']:.2f} |", flush=True)


if __name__ == "__main__":
    main()
