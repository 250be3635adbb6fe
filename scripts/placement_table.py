#!/usr/bin/env python3
"""The same quality on any placement (docs/SWAPPING.md, "Placement"): the
paper's pipeline on rand1 and rand2 (seeds 1-3, full size) and on copies
rotated (five random rotations, fixed seed), translated by (1000, -2000,
500) and scaled by 1e-3, written with 17 and with 9 significant digits.
Prints one Markdown row per mesh: the unmoved result and, per placement
kind, the worst ratio of minimum angles and the largest rise of the maximum.

Usage: scripts/placement_table.py [TETOPT]   (needs /usr/bin/python3 only)
Every run: tetopt improve MESH -o OUT --swap insphere,minmax --smooth opt:maxmin-sine --passes 6 --json -"""
import json, math, os, random, subprocess, sys, tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from medit_place import place  # noqa: E402

tetopt = sys.argv[1] if len(sys.argv) > 1 else "build/apps/tetopt"


def random_rotation(rng):
    q = [rng.gauss(0, 1) for _ in range(4)]
    n = math.sqrt(sum(x * x for x in q))
    w, x, y, z = (v / n for v in q)
    return [[1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
            [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
            [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]]


def improve(mesh, d):
    r = subprocess.run([tetopt, "improve", mesh, "-o", os.path.join(d, "out.mesh"), "--swap", "insphere,minmax",
                        "--smooth", "opt:maxmin-sine", "--passes", "6", "--json", "-"],
                       check=True, capture_output=True, text=True)
    return json.loads(r.stdout)


rng = random.Random(12345)
kinds = [("rot17", "5 rotations, 17 digits"), ("rot9", "5 rotations, 9 digits"), ("tr17", "translated, 17"),
         ("tr9", "translated, 9"), ("sc17", "scaled, 17"), ("sc9", "scaled, 9")]
print("| mesh | unmoved min / max | " + " | ".join(k[1] for k in kinds) + " | largest volume change (relative) |")
print("|---|---|" + "---|" * len(kinds) + "---|")
with tempfile.TemporaryDirectory() as d:
    for kind in ("rand1", "rand2"):
        for seed in (1, 2, 3):
            base = os.path.join(d, "base.mesh")
            subprocess.run([tetopt, "generate", kind, "--seed", str(seed), "-o", base], check=True, capture_output=True)
            ref = improve(base, d)["after"]
            cases = {k[0]: [] for k in kinds}
            for _ in range(5):
                rotation = random_rotation(rng)
                cases["rot17"].append(dict(rotations=[rotation], digits=17))
                cases["rot9"].append(dict(rotations=[rotation], digits=9))
            cases["tr17"].append(dict(shift=(1000, -2000, 500)))
            cases["tr9"].append(dict(shift=(1000, -2000, 500), digits=9))
            cases["sc17"].append(dict(scale=1e-3))
            cases["sc9"].append(dict(scale=1e-3, digits=9))
            cells, volume = [], 0.0
            for key, _ in kinds:
                ratio, rise = math.inf, -math.inf
                for kw in cases[key]:
                    m = os.path.join(d, "placed.mesh")
                    place(base, m, **kw)
                    j = improve(m, d)
                    a = j["after"]
                    ratio = min(ratio, a["min_dihedral"] / ref["min_dihedral"])
                    rise = max(rise, a["max_dihedral"] - ref["max_dihedral"])
                    volume = max(volume, abs(j["boundary"]["volume_change_relative"]))
                ok = ratio >= 0.9 and rise <= 2.0
                cells.append(f"{ratio:.3f} / {rise:+.2f}" + ("" if ok else " **x**"))
            print(f"| {kind} seed {seed} | {ref['min_dihedral']:.3f} / {ref['max_dihedral']:.2f} | " +
                  " | ".join(cells) + f" | {volume:.2g} |", flush=True)
