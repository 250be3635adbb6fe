"""Compare the smoothing objectives on one mesh, as a researcher would.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_objectives.py [MESH] [-o hist.png]

Swaps the mesh (in-sphere, then minmax) and smooths a copy with each
criterion of optimization-based smoothing, prints the worst angles of each,
and, if matplotlib is installed, plots the dihedral-angle histograms into
one PNG. Without MESH it uses the paper's rand1 mesh (seed 1).
"""
import argparse
import sys

import tetopt

CRITERIA = ["maxmin-angle", "minmax-angle", "maxmin-cosine", "minmax-cosine", "maxmin-sine", "maxmin-aspect"]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("mesh", nargs="?", help="input mesh (default: rand1, seed 1)")
    parser.add_argument("-o", "--output", default="compare_objectives.png", help="histogram PNG")
    parser.add_argument("--passes", type=int, default=6)
    args = parser.parse_args()

    base = tetopt.read(args.mesh) if args.mesh else tetopt.generate("rand1", seed=1)
    tetopt.improve(base, swap="insphere,minmax")
    results = {"swapped": tetopt.quality(base)}
    for criterion in CRITERIA:
        m = base.copy()
        tetopt.improve(m, smooth="opt:" + criterion, passes=args.passes)
        results[criterion] = tetopt.quality(m)

    print(f"{'objective':<16}{'min angle':>10}{'max angle':>10}{'< 12 deg %':>12}")
    for name, q in results.items():
        print(f"{name:<16}{q['min_dihedral']:>10.2f}{q['max_dihedral']:>10.2f}{q['pct_below_12']:>12.3f}")

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        print("matplotlib is not installed: no histogram", file=sys.stderr)
        return
    fig, ax = plt.subplots(figsize=(9, 5))
    for name, q in results.items():
        counts = q["histogram"]  # 180 bins of one degree
        ax.step(range(len(counts)), counts, where="post", label=name)
    ax.set_yscale("log")
    ax.set_xlabel("dihedral angle (degrees)")
    ax.set_ylabel("dihedral angles per 1-degree bin")
    ax.set_title("Optimization-based smoothing objectives" + (f" on {args.mesh}" if args.mesh else " on rand1"))
    ax.legend()
    fig.savefig(args.output, dpi=120, bbox_inches="tight")
    print(f"wrote {args.output}")


if __name__ == "__main__":
    main()
