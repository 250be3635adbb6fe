"""The hex pipelines side by side (docs/HEX.md): for each mesh, the input,
six passes of lap, six of opt:maxmin-scaled-jacobian, and the default hex
pipeline (no --smooth), with the min scaled Jacobian, the share below 0.5,
inverted hexes and the wall time of the whole `tetopt improve` run (median
of ROUNDS runs, one thread), and whether every boundary vertex stayed put.

    /usr/bin/python3 scripts/hex_table.py MESH... [--rounds 3] [--tetopt build/apps/tetopt]
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

RUNS = [("input", None), ("lap", ["--smooth", "lap", "--passes", "6"]),
        ("opt", ["--smooth", "opt:maxmin-scaled-jacobian", "--passes", "6"]), ("default", [])]


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("meshes", nargs="+")
    parser.add_argument("--rounds", type=int, default=3)
    parser.add_argument("--tetopt", default=os.path.join(os.path.dirname(__file__), "..", "build", "apps", "tetopt"))
    args = parser.parse_args()
    print("| mesh | hexes | run | min sJ | % < 0.5 | inverted | boundary kept | time (s) |")
    print("|---|---:|---|---:|---:|---:|---|---:|")
    with tempfile.TemporaryDirectory() as work:
        for mesh in args.meshes:
            name = os.path.splitext(os.path.basename(mesh))[0]
            for run, flags in RUNS:
                if flags is None:
                    q = json.loads(subprocess.run([args.tetopt, "quality", mesh, "--element", "hex", "--json"],
                                                  check=True, capture_output=True, text=True).stdout)
                    print(f"| {name} | {q['hexes']} | input | {q['min_scaled_jacobian']:.4f} | "
                          f"{q['pct_below_0_5']:.2f} | {q['inverted']} | | |")
                    continue
                out = os.path.join(work, name + "_" + run + ".vtu")
                times = []
                for _ in range(args.rounds):
                    start = time.perf_counter()
                    r = subprocess.run([args.tetopt, "improve", mesh, "--element", "hex", "-o", out, "--threads", "1",
                                        "--json", "-", *flags], check=True, capture_output=True, text=True)
                    times.append(time.perf_counter() - start)
                report = json.loads(r.stdout)
                a = report["after"]
                kept = BoundaryKept(mesh, out)
                print(f"| {name} | {a['hexes']} | {run} | {a['min_scaled_jacobian']:.4f} | {a['pct_below_0_5']:.2f} | "
                      f"{a['inverted']} | {'yes' if kept else 'NO'} | {statistics.median(times):.3f} |")


def BoundaryKept(before, after):
    """True if every vertex of a boundary quad has exactly the same coordinates after."""
    import sys
    sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "build", "python"))
    import numpy as np
    import tetopt
    a, b = tetopt.read(before, element="hex"), tetopt.read(after)
    on = np.unique(a.boundary_quads.reshape(-1))
    return bool(np.array_equal(a.points[on], b.points[on]))


if __name__ == "__main__":
    main()
