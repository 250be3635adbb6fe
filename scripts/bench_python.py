"""The Python module's overhead, measured (docs/PYTHON.md).

    PYTHONPATH=build/python /usr/bin/python3 scripts/bench_python.py [ROUNDS]

1. improve on rand1 seed 1 (in-sphere and minmax swaps, 6 passes of
   opt:maxmin-sine, 1 thread), ROUNDS times in alternation with the CLI:
   - the CLI's wall time (a process: start, read, improve, write);
   - tetopt.improve's wall time, and within it the C++ run's own time
     (report["limits"]["elapsed_seconds"]); their difference is the call
     overhead: flag parsing, the copy of the mesh, the report to a dict.
2. minimize_max on CB2: the time per call of fun or jac that the binding
   adds, against the same Python functions called in a plain loop.
Prints medians.
"""
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

import tetopt
from tetopt import minimax

ROUNDS = int(sys.argv[1]) if len(sys.argv) > 1 else 9
HERE = os.path.dirname(os.path.abspath(__file__))
CLI = os.environ.get("TETOPT_CLI", os.path.join(HERE, "..", "build", "apps", "tetopt"))
FLAGS = dict(swap="insphere,minmax", smooth="opt:maxmin-sine", passes=6, threads=1)
CLI_FLAGS = ["--swap", "insphere,minmax", "--smooth", "opt:maxmin-sine", "--passes", "6", "--threads", "1"]


def improve_overhead(work):
    mesh = os.path.join(work, "rand1.mesh")
    tetopt.write(tetopt.generate("rand1", seed=1), mesh)
    cli, wall, inner, overhead = [], [], [], []
    for _ in range(ROUNDS):
        start = time.perf_counter()
        subprocess.run([CLI, "improve", mesh, "-o", os.path.join(work, "cli.mesh"), *CLI_FLAGS], check=True,
                       capture_output=True)
        cli.append(time.perf_counter() - start)
        m = tetopt.read(mesh)
        start = time.perf_counter()
        report = tetopt.improve(m, **FLAGS)
        wall.append(time.perf_counter() - start)
        inner.append(report["limits"]["elapsed_seconds"])
        overhead.append(wall[-1] - inner[-1])
    med = statistics.median
    print(f"improve, rand1 seed 1, {ROUNDS} rounds (medians):")
    print(f"  CLI wall time                 {med(cli) * 1e3:9.2f} ms")
    print(f"  tetopt.improve wall time      {med(wall) * 1e3:9.2f} ms")
    print(f"  of which the C++ run          {med(inner) * 1e3:9.2f} ms")
    print(f"  Python call overhead          {med(overhead) * 1e3:9.3f} ms = "
          f"{100 * med(overhead) / med(cli):.2f} % of the CLI's time")


def cb2(x):
    a, b = x
    return np.array([a * a + b ** 4, (2 - a) ** 2 + (2 - b) ** 2, 2 * np.exp(b - a)])


def cb2_jac(x):
    a, b = x
    e = 2 * np.exp(b - a)
    return np.array([[2 * a, 4 * b ** 3], [-2 * (2 - a), -2 * (2 - b)], [-e, e]])


def minimax_overhead():
    per_call, plain = [], []
    for _ in range(ROUNDS):
        start = time.perf_counter()
        res = minimax.minimize_max(cb2, cb2_jac, [2.0, 2.0])
        solve = time.perf_counter() - start
        calls = res.nfev + res.njev
        x = np.array([1.1, 0.9])
        start = time.perf_counter()
        for _ in range(res.nfev):
            cb2(x)
        for _ in range(res.njev):
            cb2_jac(x)
        python = time.perf_counter() - start
        per_call.append(solve / calls)
        plain.append(python / calls)
    med = statistics.median
    print(f"minimize_max, CB2 ({res.nfev} fun and {res.njev} jac calls per solve), {ROUNDS} rounds (medians):")
    print(f"  per call, in the solver       {med(per_call) * 1e6:9.2f} us")
    print(f"  per call, plain Python loop   {med(plain) * 1e6:9.2f} us")
    print(f"  added by the binding          {(med(per_call) - med(plain)) * 1e6:9.2f} us per call")


if __name__ == "__main__":
    with tempfile.TemporaryDirectory() as work:
        improve_overhead(work)
    minimax_overhead()
