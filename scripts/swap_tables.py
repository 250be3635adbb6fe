#!/usr/bin/env python3
"""Regenerates the Tables 1 and 2 rows of docs/SWAPPING.md: our numbers
beside the paper's. Usage: scripts/swap_tables.py [TETOPT] [SEED]"""
import csv, json, os, subprocess, sys, tempfile

tetopt = sys.argv[1] if len(sys.argv) > 1 else "build/apps/tetopt"
seed = sys.argv[2] if len(sys.argv) > 2 else "1"
here = os.path.dirname(os.path.abspath(__file__))
ref = os.path.join(here, "..", "..", "shared", "reference", "paper-tables.csv")
paper = {}
with open(ref) as f:
    rows = [r for r in f if not r.startswith("#")]
for r in csv.DictReader(rows):
    if r["table"] in ("1", "2"):
        paper[(r["mesh"], r["swap"])] = r
keys = ["min_dihedral", "max_dihedral", "pct_below_6", "pct_below_12", "pct_below_18",
        "pct_above_162", "pct_above_168", "pct_above_174"]
pkeys = ["min_dihedral_deg", "max_dihedral_deg", "pct_below_6", "pct_below_12", "pct_below_18",
         "pct_above_162", "pct_above_168", "pct_above_174"]
cases = [("Initial", "none"), ("In-sphere", "insphere"), ("Minmax", "minmax"),
         ("In-sphere, minmax", "insphere+minmax"), ("Minmax, in-sphere", "minmax+insphere")]
fmt = lambda x: f"{x:.3g}"
with tempfile.TemporaryDirectory() as d:
    for mesh in ("rand1", "rand2"):
        path = os.path.join(d, mesh + ".mesh")
        subprocess.run([tetopt, "generate", mesh, "--seed", seed, "-o", path], check=True, capture_output=True)
        print(f"\n**{mesh}** (Table {1 if mesh == 'rand1' else 2}, seed {seed})\n")
        print("| Case | source | tets | min | max | <6 | <12 | <18 | >162 | >168 | >174 |")
        print("|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        swaps = []
        for label, swap in cases:
            p = paper[(mesh, swap)]
            print(f"| {label} | paper | | " + " | ".join(p[k] for k in pkeys) + " |")
            if swap == "none":
                q = json.loads(subprocess.run([tetopt, "quality", path, "--json"], check=True,
                                              capture_output=True, text=True).stdout)
            else:
                rep = json.loads(subprocess.run([tetopt, "improve", path, "-o", os.path.join(d, "o.mesh"),
                                                 "--swap", swap.replace("+", ","), "--allow-worse", "--json", "-"], check=True,
                                                capture_output=True, text=True).stdout)
                q = rep["after"]
                for st in rep["swap"]["stages"]:
                    s = st["swaps"]
                    swaps.append(f"{swap} / {st['criterion']}: {s['2-3']} / {s['3-2']} / {s['2-2']} / {s['4-4']}")
            vals = [f"{q[k]:.5g}" if k == "max_dihedral" else fmt(q[k]) for k in keys]
            print(f"| | ours | {q['tets']} | " + " | ".join(vals) + " |")
        print("\nSwaps (2-3 / 3-2 / 2-2 / 4-4): " + "; ".join(swaps) + ".")
