#!/usr/bin/env python3
"""Regenerates Tables 5 to 9 of docs/SWAPPING.md: swapping then smoothing,
our numbers beside the paper's, and checks the paper's two claims.

Usage: scripts/swap_smooth_tables.py [TETOPT] [SEED]
       scripts/swap_smooth_tables.py [TETOPT] --seeds 1-5   (claims only, one line per mesh and seed)

Every run is `tetopt improve MESH -o OUT --swap S --smooth SPEC --passes P --allow-worse --json -`
(--allow-worse: the methods as published, each stage's own result)
on a mesh from `tetopt generate rand1|rand2 --seed SEED`."""
import json, os, subprocess, sys, tempfile

args = [a for a in sys.argv[1:]]
seeds_mode = "--seeds" in args
seed_range = None
if seeds_mode:
    i = args.index("--seeds")
    lo, hi = args[i + 1].split("-")
    seed_range = range(int(lo), int(hi) + 1)
    del args[i:i + 2]
tetopt = args[0] if args else "build/apps/tetopt"
seed = args[1] if len(args) > 1 else "1"
here = os.path.dirname(os.path.abspath(__file__))
ref = os.path.join(here, "..", "..", "shared", "reference", "paper-tables.csv")

CRITERIA = ["maxmin-angle", "minmax-angle", "maxmin-cosine", "minmax-cosine", "maxmin-sine", "maxmin-aspect"]
SMOOTHERS = ["lap", "smartlap:maxmin-angle", "smartlap:minmax-angle"] + ["opt:" + c for c in CRITERIA]
KEYS = ["min_dihedral", "max_dihedral", "pct_below_6", "pct_below_12", "pct_below_18",
        "pct_above_162", "pct_above_168", "pct_above_174"]
PKEYS = ["min_dihedral_deg", "max_dihedral_deg"] + KEYS[2:]
HEADER = ("| swap | smoothing | passes | source | min | max | <6 | <12 | <18 | >162 | >168 | >174 |\n"
          "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|---:|")
BEST = ("insphere+minmax", "opt:maxmin-sine")
PASS_TABLE = {"rand1": ("8", "opt:maxmin-sine"), "rand2": ("9", "opt:maxmin-angle")}


def load_paper():
    import csv
    with open(ref) as f:
        rows = [r for r in f if not r.startswith("#")]
    paper = {}
    for r in csv.DictReader(rows):
        paper.setdefault((r["table"], r["mesh"], r["swap"], r["smooth"]), []).append(r)
    return paper


class Runner:
    """Runs tetopt improve once per (mesh, swap, smooth, passes) and caches the report."""

    def __init__(self, workdir, seed):
        self.dir, self.seed, self.cache, self.meshes = workdir, seed, {}, {}

    def mesh(self, kind):
        if kind not in self.meshes:
            path = os.path.join(self.dir, f"{kind}-{self.seed}.mesh")
            subprocess.run([tetopt, "generate", kind, "--seed", str(self.seed), "-o", path],
                           check=True, capture_output=True)
            self.meshes[kind] = path
        return self.meshes[kind]

    def run(self, kind, swap, smooth, passes):
        if passes == 0:
            smooth = "none"
        key = (kind, swap, smooth, passes)
        if key not in self.cache:
            cmd = [tetopt, "improve", self.mesh(kind), "-o", os.path.join(self.dir, "out.mesh"),
                   "--swap", swap.replace("+", ","), "--allow-worse", "--json", "-"]
            if smooth != "none":
                cmd += ["--smooth", smooth, "--passes", str(passes)]
            self.cache[key] = json.loads(subprocess.run(cmd, check=True, capture_output=True, text=True).stdout)
        return self.cache[key]

    def quality(self, kind, swap, smooth, passes):
        return self.run(kind, swap, smooth, passes)["after"]


def fmt(k, x):
    return f"{x:.5g}" if k == "max_dihedral" else f"{x:.3g}"


def our_row(q):
    return " | ".join(fmt(k, q[k]) for k in KEYS)


def paper_row(p):
    return " | ".join(p[k] for k in PKEYS)


def pipelines(kind):
    """Every swap-then-smooth pipeline of Tables 5 to 7 (6 passes)."""
    out = [(s, m) for s in ("minmax", "insphere+minmax") for m in ("opt:maxmin-angle", "opt:maxmin-sine")]
    out += [("insphere+minmax", m) for m in SMOOTHERS if ("insphere+minmax", m) not in out]
    return out


def claim_a(r, kind):
    """(a) BEST pipeline has the highest min and the lowest max of all pipelines."""
    q = {p: r.quality(kind, p[0], p[1], 6) for p in pipelines(kind)}
    best = q[BEST]
    best_min = max(q.values(), key=lambda x: x["min_dihedral"])
    best_max = min(q.values(), key=lambda x: x["max_dihedral"])
    arg_min = [p for p in q if q[p] is best_min][0]
    arg_max = [p for p in q if q[p] is best_max][0]
    dominated_by = [p for p in q if q[p]["min_dihedral"] > best["min_dihedral"] and
                    q[p]["max_dihedral"] < best["max_dihedral"]]
    return (best["min_dihedral"] >= best_min["min_dihedral"], best["max_dihedral"] <= best_max["max_dihedral"],
            best, arg_min, best_min, arg_max, best_max, dominated_by)


TABLE5 = [(s, m) for s in ("minmax", "insphere+minmax") for m in ("opt:maxmin-angle", "opt:maxmin-sine")]


def claim_a_table5(r, kind):
    """(a) restricted to the paper's Table 5: BEST against its three other pipelines."""
    q = {p: r.quality(kind, p[0], p[1], 6) for p in TABLE5}
    best = q[BEST]
    return (all(best["min_dihedral"] >= x["min_dihedral"] for x in q.values()),
            all(best["max_dihedral"] <= x["max_dihedral"] for x in q.values()))


def worst_end(q):
    """The worst dihedral angle counted from either end: min(min angle, 180 - max angle), degrees."""
    return min(q["min_dihedral"], 180.0 - q["max_dihedral"])


def claim_a_ends(r, kind):
    """(a) read as the paper's conclusion (both extremes at once): BEST has the largest worst_end of the 12."""
    q = {p: r.quality(kind, p[0], p[1], 6) for p in pipelines(kind)}
    others = [p for p in q if p != BEST]
    rival = max(others, key=lambda p: worst_end(q[p]))
    return worst_end(q[BEST]) >= worst_end(q[rival]), worst_end(q[BEST]), rival, worst_end(q[rival])


def pass_series(r, kind):
    smooth = PASS_TABLE[kind][1]
    return [r.quality(kind, "insphere+minmax", smooth, k) for k in range(7)]


def flattening(series):
    """Share of the six-pass change that passes 1-4 achieve, for the min and the max angle."""
    def share(key):
        total = series[6][key] - series[0][key]
        return (series[4][key] - series[0][key]) / total if total != 0 else float("nan")
    return share("min_dihedral"), share("max_dihedral")


def tables(r, paper):
    s = r.seed
    print(f"Seed {s}. Six smoothing passes unless stated. Angles in degrees, shares in percent of all dihedral angles.")
    print(f"\n### Table 5: swap option, then optimization-based smoothing (seed {s})\n")
    for kind in ("rand1", "rand2"):
        print(f"**{kind}**\n")
        print(HEADER)
        for swap in ("minmax", "insphere+minmax"):
            for sm in ("opt:maxmin-angle", "opt:maxmin-sine"):
                for p in paper.get(("5", kind, swap, sm), []):
                    print(f"| {swap} | {sm} | {p['passes']} | paper | {paper_row(p)} |")
                print(f"| {swap} | {sm} | 6 | **ours** | {our_row(r.quality(kind, swap, sm, 6))} |")
        print()
    for kind, table in (("rand1", "6"), ("rand2", "7")):
        print(f"### Table {table}: in-sphere then minmax, then each smoother ({kind}, seed {s})\n")
        print(HEADER)
        q0 = r.quality(kind, "insphere+minmax", "none", 0)
        print(f"| insphere+minmax | none | 0 | **ours** | {our_row(q0)} |")
        for sm in SMOOTHERS:
            for p in paper.get((table, kind, "insphere+minmax", sm), []):
                print(f"| insphere+minmax | {sm} | {p['passes'] or '?'} | paper | {paper_row(p)} |")
            print(f"| insphere+minmax | {sm} | 6 | **ours** | {our_row(r.quality(kind, 'insphere+minmax', sm, 6))} |")
        print()
    for kind in ("rand1", "rand2"):
        table, sm = PASS_TABLE[kind]
        print(f"### Table {table}: pass by pass, in-sphere then minmax, then {sm} ({kind}, seed {s})\n")
        print(HEADER)
        papers = {p["passes"]: p for p in paper.get((table, kind, "insphere+minmax", sm), [])}
        for k, q in enumerate(pass_series(r, kind)):
            if str(k) in papers:
                print(f"| insphere+minmax | {sm} | {k} | paper | {paper_row(papers[str(k)])} |")
            print(f"| insphere+minmax | {sm} | {k} | **ours** | {our_row(q)} |")
        print()
    print("### The two claims\n")
    for kind in ("rand1", "rand2"):
        ok_min, ok_max, best, am, bm, ax, bx, dom = claim_a(r, kind)
        print(f"- {kind} (a): {'+'.join(BEST)} gives min {best['min_dihedral']:.3g} / max "
              f"{best['max_dihedral']:.5g}; best min of all pipelines {bm['min_dihedral']:.3g} ({am[0]} then {am[1]}), "
              f"best max {bx['max_dihedral']:.5g} ({ax[0]} then {ax[1]}): min {'holds' if ok_min else 'does not hold'}, "
              f"max {'holds' if ok_max else 'does not hold'}; better in both: "
              f"{', '.join(p[0] + ' then ' + p[1] for p in dom) or 'none'}.")
        series = pass_series(r, kind)
        smin, smax = flattening(series)
        mins = " / ".join(f"{q['min_dihedral']:.3g}" for q in series)
        maxs = " / ".join(f"{q['max_dihedral']:.4g}" for q in series)
        print(f"- {kind} (b): min by pass 0..6: {mins}; max: {maxs}; passes 1-4 give {100 * smin:.0f}% of the "
              f"six-pass rise of the min and {100 * smax:.0f}% of the fall of the max.")


def seeds(paper):
    print("| mesh | seed | (a) min | (a) max | (a) within Table 5: min / max | (a) worst end of all 12: ours / best other | best pipeline min / max | best min of all 12 | best max of all 12 | better in both | (b) pass-4 share min / max |")
    print("|---|---:|---|---|---|---|---|---|---|---|---|")
    for s in seed_range:
        with tempfile.TemporaryDirectory() as d:
            r = Runner(d, s)
            for kind in ("rand1", "rand2"):
                ok_min, ok_max, best, am, bm, ax, bx, dom = claim_a(r, kind)
                t5_min, t5_max = claim_a_table5(r, kind)
                ends_ok, ends_best, rival, ends_rival = claim_a_ends(r, kind)
                smin, smax = flattening(pass_series(r, kind))
                print(f"| {kind} | {s} | {'holds' if ok_min else 'no'} | {'holds' if ok_max else 'no'} | "
                      f"{'holds' if t5_min else 'no'} / {'holds' if t5_max else 'no'} | "
                      f"{'holds' if ends_ok else 'no'}: {ends_best:.3g} / {ends_rival:.3g} ({rival[0]}, {rival[1]}) | "
                      f"{best['min_dihedral']:.3g} / {best['max_dihedral']:.5g} | "
                      f"{bm['min_dihedral']:.3g} ({am[0]}, {am[1]}) | {bx['max_dihedral']:.5g} ({ax[0]}, {ax[1]}) | "
                      f"{', '.join(p[0] + ' ' + p[1] for p in dom) or 'none'} | {100 * smin:.0f}% / {100 * smax:.0f}% |", flush=True)


paper = load_paper()
if seeds_mode:
    seeds(paper)
else:
    with tempfile.TemporaryDirectory() as d:
        tables(Runner(d, seed), paper)
