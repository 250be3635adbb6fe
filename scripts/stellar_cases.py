#!/usr/bin/env python3
"""The 14 cases of docs/RECONNECT.md, "Against Stellar": the aggressive
preset on r1, r1rot, r2, r2rot, boiler, tire and wing, boundary fixed and
sliding, beside Stellar's figures (docs/reference/anchors-stellar-mesquite.csv).

Each run is `tetopt improve MESH -o OUT --preset aggressive --threads 1
[--boundary slide] --json REPORT`, timed from start to exit (reading and
writing included); the table gives the median wall time of RUNS runs, the
min / max dihedral angle of the first (every run of one build gives the same
mesh; the script checks that), the acceptance of issue 17 (min >= Stellar's
- 0.5, max <= Stellar's + 1, time <= a tenth of Stellar's), and a digest of
the output mesh, to compare two builds' decisions.

r1 and r2 are `tetopt generate rand1|rand2 --seed 1`; *rot is every vertex
rotated by Rz(0.3) then Rx(0.7), written with 17 digits; boiler, tire and
wing are read from GEO_DIR (scripts/make_geo_meshes.sh GEO_DIR).

Usage: scripts/stellar_cases.py GEO_DIR [--tetopt build/apps/tetopt] [--runs 3]
           [--cases r1,r2,...] [--modes fixed,slide]
Hold the build lock around it: flock /tmp/tetopt-build.lock /usr/bin/python3 scripts/stellar_cases.py ..."""
import argparse, csv, hashlib, json, math, os, statistics, subprocess, sys, tempfile, time

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
from medit_place import place  # noqa: E402
CASES = ["r1", "r1rot", "r2", "r2rot", "boiler", "tire", "wing"]


def rotate(src, dst):
    """Rz(0.3), then Rx(0.7), every vertex of a Medit file, 17 digits."""
    cz, sz, cx, sx = math.cos(0.3), math.sin(0.3), math.cos(0.7), math.sin(0.7)
    place(src, dst, rotations=([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]], [[1, 0, 0], [0, cx, -sx], [0, sx, cx]]))


def stellar():
    rows = {}
    for line in open(os.path.join(HERE, "..", "docs", "reference", "anchors-stellar-mesquite.csv")):
        if line.startswith("#") or line.startswith("mesh,"):
            continue
        r = next(csv.reader([line]))
        if r[1] == "stellar":
            rows[(r[0], "slide" if r[2] == "sliding" else "fixed")] = (float(r[5]), float(r[6]), float(r[7]))
    return rows


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("geo_dir")
    ap.add_argument("--tetopt", default="build/apps/tetopt")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--cases", default=",".join(CASES))
    ap.add_argument("--modes", default="fixed,slide")
    a = ap.parse_args()
    ref = stellar()
    load = os.getloadavg()[0]
    with tempfile.TemporaryDirectory() as d:
        meshes = {}
        for kind in ("rand1", "rand2"):
            name = "r" + kind[-1]
            meshes[name] = os.path.join(d, name + ".mesh")
            subprocess.run([a.tetopt, "generate", kind, "--seed", "1", "-o", meshes[name]], check=True,
                           capture_output=True)
            meshes[name + "rot"] = os.path.join(d, name + "rot.mesh")
            rotate(meshes[name], meshes[name + "rot"])
        for name in ("boiler", "tire", "wing"):
            meshes[name] = os.path.join(a.geo_dir, name + ".msh")
        print("| mesh | mode | Stellar min / max, s | tetopt min / max | median s (runs) | speed-up | "
              "min - Stellar's | acceptance | output digest |")
        print("|---|---|---|---|---|---:|---:|---|---|")
        failed = 0
        for case in a.cases.split(","):
            for mode in a.modes.split(","):
                out, report = os.path.join(d, "out.mesh"), os.path.join(d, "report.json")
                cmd = [a.tetopt, "improve", meshes[case], "-o", out, "--preset", "aggressive", "--threads", "1",
                       "--json", report] + (["--boundary", "slide"] if mode == "slide" else [])
                walls, digests, first = [], set(), None
                for _ in range(a.runs):
                    t0 = time.perf_counter()
                    subprocess.run(cmd, check=True, capture_output=True)
                    walls.append(time.perf_counter() - t0)
                    digests.add(hashlib.sha1(open(out, "rb").read()).hexdigest()[:12])
                    if first is None:
                        first = json.load(open(report))["after"]
                lo, hi = first["min_dihedral"], first["max_dihedral"]
                s_lo, s_hi, s_t = ref[(case, mode)]
                wall = statistics.median(walls)
                ok = lo >= s_lo - 0.5 and hi <= s_hi + 1.0 and wall <= s_t / 10
                failed += not ok
                print(f"| {case} | {mode} | {s_lo:.2f} / {s_hi:.2f}, {s_t} s | {lo:.2f} / {hi:.2f} | "
                      f"{wall:.2f} ({', '.join(f'{w:.2f}' for w in walls)}) | {s_t / wall:.1f}x | {lo - s_lo:+.2f} | "
                      f"{'met' if ok else 'NOT MET'} | {','.join(sorted(digests))} |", flush=True)
        print(f"\nload average at the start: {load:.2f}; now: {os.getloadavg()[0]:.2f}")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
