#!/usr/bin/env python3
"""Whole-pipeline scaling figures of docs/PERFORMANCE.md (issue 8).

Runs `tetopt improve MESH --swap insphere,minmax --smooth opt:maxmin-sine
--passes 6 --threads T --json REPORT` under /usr/bin/time for each mesh and
thread count, RUNS times, and prints Markdown tables: the median wall time
per thread count and the speed-up, swaps per second and smoothing
microseconds per call from the JSON report, the maximum resident set size in
bytes per input tet, and the load average before each mesh (the machine is
shared; a load above 2 - threads disturbs the 2-thread figures). Runs with
OMP_WAIT_POLICY=passive unless the environment sets it.

Usage: scripts/bench_scale.py [--tetopt build/apps/tetopt] [--runs 5] [--preset aggressive]
           [--threads 1,2] [--meshes rand1,rand2,100k,1M] [--curve [--interleave]]
  --curve: the per-tet time curve instead (10k, 30k, 100k, 300k, 1M tets),
      with the least-squares line and the power law's exponent through the
      meshes of 100k tets and more.
  --interleave: with --curve, run the meshes in turn, RUNS rounds of one
      run each, so that a slow spell of a shared machine falls on every
      size alike rather than on one; the table adds each size's fastest
      and slowest run.
Meshes: rand1 and rand2 are the paper's (seed 1); NNNk are `tetopt generate
uniform` meshes with about NNN thousand tets (6 tets per point)."""
import argparse, json, math, os, statistics, subprocess, sys, tempfile

# libgomp's threads spin at every barrier by default; on a shared machine a
# preempted thread then costs its partner a whole time slice. Passive
# waiting costs about 10 µs per colour on an idle machine.
ENV = dict(os.environ, OMP_WAIT_POLICY=os.environ.get("OMP_WAIT_POLICY", "passive"))
POINTS = {"10k": 1700, "30k": 5000, "100k": 17000, "300k": 50000, "1M": 167000}


def generate(tetopt, name, path):
    if name in ("rand1", "rand2"):
        cmd = [tetopt, "generate", name, "-o", path]
    else:
        cmd = [tetopt, "generate", "uniform", "--points", str(POINTS[name]), "-o", path]
    subprocess.run(cmd, check=True, capture_output=True)


def run(tetopt, mesh, threads, d, preset="paper"):
    report, timing = os.path.join(d, "report.json"), os.path.join(d, "time.txt")
    stages = (["--preset", "aggressive"] if preset == "aggressive" else
              ["--swap", "insphere,minmax", "--smooth", "opt:maxmin-sine", "--passes", "6"])
    cmd = ["/usr/bin/time", "-f", "%e %M", "-o", timing, tetopt, "improve", mesh, "-o",
           os.path.join(d, "out.mesh")] + stages + ["--threads", str(threads), "--json", report]
    subprocess.run(cmd, check=True, capture_output=True, env=ENV)
    wall, rss_kb = open(timing).read().split()[-2:]
    rep = json.load(open(report))
    swaps = sum(st["total_swaps"] for st in rep["swap"]["stages"])
    if preset == "aggressive":
        sch = rep["schedule"]
        return {"wall": float(wall), "rss": int(rss_kb) * 1024, "tets": rep["before"]["tets"],
                "swap_s": rep["swap"]["seconds"], "swaps": swaps, "smooth_s": sch["seconds"],
                "us_per_call": 0.0, "colours": 0, "min": rep["after"]["min_dihedral"],
                "max": rep["after"]["max_dihedral"]}
    sm = rep["smooth"]
    calls = sum(p["calls"] for p in sm["passes"])
    move_s = sum(p["seconds"] for p in sm["passes"])
    return {"wall": float(wall), "rss": int(rss_kb) * 1024, "tets": rep["before"]["tets"],
            "swap_s": rep["swap"]["seconds"], "swaps": swaps, "smooth_s": sm["seconds"],
            "us_per_call": 1e6 * move_s / calls, "colours": sm["colours"]}


def median(runs, key):
    return statistics.median(r[key] for r in runs)


def fit(points):
    """Least-squares line t = a + b n and power law t = c n^e through (n, t)."""
    k = len(points)
    mn = sum(n for n, _ in points) / k
    mt = sum(t for _, t in points) / k
    b = sum((n - mn) * (t - mt) for n, t in points) / sum((n - mn) ** 2 for n, _ in points)
    a = mt - b * mn
    lx = [math.log(n) for n, _ in points]
    ly = [math.log(t) for _, t in points]
    mx, my = sum(lx) / k, sum(ly) / k
    e = sum((x - mx) * (y - my) for x, y in zip(lx, ly)) / sum((x - mx) ** 2 for x in lx)
    return a, b, e


def print_fit(points):
    big = [(n, t) for n, t in points if n >= 90000]
    if len(big) < 2:
        return
    a, b, e = fit(big)
    resid = ", ".join(f"{t - (a + b * n):+.2f} s" for n, t in big)
    print(f"\nThrough {len(big)} meshes of 90,000 tets or more: {a:+.2f} s + {1e6 * b:.1f} µs x tets "
          f"(residuals {resid}: at most {100 * max(abs(t - (a + b * n)) for n, t in big) / big[0][1]:.1f} % "
          f"of the smallest mesh's time); power law exponent {e:.3f}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tetopt", default="build/apps/tetopt")
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--threads", default="1,2")
    ap.add_argument("--meshes", default="rand1,rand2,100k,1M")
    ap.add_argument("--curve", action="store_true")
    ap.add_argument("--interleave", action="store_true")
    ap.add_argument("--preset", default="paper", choices=["paper", "aggressive"],
                    help="aggressive: `--preset aggressive` instead of the paper's pipeline (smooth s is the schedule's)")
    a = ap.parse_args()
    threads = [int(t) for t in a.threads.split(",")]
    meshes = list(POINTS) if a.curve else a.meshes.split(",")
    with tempfile.TemporaryDirectory() as d:
        if a.curve and a.interleave:
            interleaved(a, threads[0], meshes, d)
            return
        if a.curve:
            print("| mesh | tets | threads | median s | µs per tet | swap s | smooth s | MB max RSS | bytes/tet | load |")
            print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        else:
            print("| mesh | tets | threads | median s | speed-up | swaps/s | smoothing µs/call | swap s | smooth s | colours | bytes/tet (max RSS) | load |")
            print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
        points = []
        for name in meshes:
            path = os.path.join(d, name + ".mesh")
            generate(a.tetopt, name, path)
            base = None
            for t in threads:
                load = os.getloadavg()[0]
                runs = [run(a.tetopt, path, t, d, a.preset) for _ in range(a.runs)]
                wall = median(runs, "wall")
                base = base or wall
                r0 = runs[0]
                if a.curve:
                    if t == threads[0]:
                        points.append((r0["tets"], wall))
                    print(f"| {name} | {r0['tets']} | {t} | {wall:.3f} | {1e6 * wall / r0['tets']:.1f} | "
                          f"{median(runs, 'swap_s'):.3f} | {median(runs, 'smooth_s'):.3f} | "
                          f"{max(r['rss'] for r in runs) / 1e6:.1f} | {max(r['rss'] for r in runs) / r0['tets']:.0f} | {load:.2f} |")
                else:
                    print(f"| {name} | {r0['tets']} | {t} | {wall:.3f} | {base / wall:.2f} | "
                          f"{r0['swaps'] / median(runs, 'swap_s'):.3g} | {median(runs, 'us_per_call'):.1f} | "
                          f"{median(runs, 'swap_s'):.3f} | {median(runs, 'smooth_s'):.3f} | {r0['colours']} | "
                          f"{max(r['rss'] for r in runs) / r0['tets']:.0f} | {load:.2f} |")
                sys.stdout.flush()
        if a.curve:
            print_fit(points)


def interleaved(a, t, meshes, d):
    paths = {}
    for name in meshes:
        paths[name] = os.path.join(d, name + ".mesh")
        generate(a.tetopt, name, paths[name])
    runs = {name: [] for name in meshes}
    load_start = os.getloadavg()[0]
    for _ in range(a.runs):
        for name in meshes:
            runs[name].append(run(a.tetopt, paths[name], t, d, a.preset))
    print(f"| mesh | tets | threads | median s | fastest / slowest s | µs per tet | swap s | smooth s | MB max RSS | bytes/tet |")
    print("|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|")
    points = []
    for name in meshes:
        rs = runs[name]
        wall, tets = median(rs, "wall"), rs[0]["tets"]
        rss = max(r["rss"] for r in rs)
        points.append((tets, wall))
        print(f"| {name} | {tets} | {t} | {wall:.3f} | {min(r['wall'] for r in rs):.2f} / {max(r['wall'] for r in rs):.2f} | "
              f"{1e6 * wall / tets:.1f} | {median(rs, 'swap_s'):.3f} | {median(rs, 'smooth_s'):.3f} | "
              f"{rss / 1e6:.1f} | {rss / tets:.0f} |")
    print_fit(points)
    print(f"\nload average at the start: {load_start:.2f}; at the end: {os.getloadavg()[0]:.2f}")


if __name__ == "__main__":
    main()
