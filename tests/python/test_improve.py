"""tetopt.improve runs the CLI's improve: the same mesh bit for bit, the same
report, every option, the GIL released, and Ctrl-C as KeyboardInterrupt."""
import json
import os
import re
import subprocess
import sys
import textwrap
import threading
import time

import numpy as np
import pytest

import tetopt
from conftest import run_cli


def strip_times(report):
    """The report without wall times and file names, which differ between runs."""
    if isinstance(report, dict):
        return {k: strip_times(v) for k, v in report.items()
                if "seconds" not in k and not k.startswith("us_per") and k not in ("output", "peak_resident_mb")}
    if isinstance(report, list):
        return [strip_times(v) for v in report]
    return report


CASES = {
    "paper": (["--swap", "insphere,minmax", "--smooth", "opt:maxmin-sine", "--passes", "6"],
              dict(swap="insphere,minmax", smooth="opt:maxmin-sine", passes=6)),
    "aggressive": (["--preset", "aggressive", "--threads", "1"], dict(preset="aggressive", threads=1)),
    "slide": (["--preset", "aggressive", "--boundary", "slide", "--schedule-threshold", "0.3"],
              dict(preset="aggressive", boundary="slide", schedule_threshold=0.3)),
}


@pytest.mark.parametrize("case", sorted(CASES))
def test_improve_matches_the_cli_bit_for_bit(cli, rand1, tmp_path, case):
    flags, kwargs = CASES[case]
    out, js = str(tmp_path / "cli.mesh"), str(tmp_path / "cli.json")
    run_cli(cli, "improve", rand1, "-o", out, "--json", js, *flags)
    m = tetopt.read(rand1)
    report = tetopt.improve(m, **kwargs)
    mine = str(tmp_path / "py.mesh")
    tetopt.write(m, mine)
    assert open(mine, "rb").read() == open(out, "rb").read()
    expected = json.load(open(js))
    assert strip_times(report) == strip_times(expected)
    assert report["after"]["min_dihedral"] > report["before"]["min_dihedral"]


def test_hex_improve_matches_the_cli(cli, hexgrid, tmp_path):
    out = str(tmp_path / "cli.vtu")
    run_cli(cli, "improve", hexgrid, "-o", out, "--smooth", "opt:maxmin-scaled-jacobian", "--passes", "3")
    h = tetopt.read(hexgrid)
    report = tetopt.improve(h, smooth="opt:maxmin-scaled-jacobian", passes=3)
    mine = str(tmp_path / "py.vtu")
    tetopt.write(h, mine)
    assert open(mine, "rb").read() == open(out, "rb").read()
    assert report["element"] == "hex"
    assert report["after"]["min_scaled_jacobian"] >= report["before"]["min_scaled_jacobian"]


def test_every_cli_option_is_a_keyword(cli):
    help_text = subprocess.run([cli, "improve", "--help"], capture_output=True, text=True, check=True).stdout
    cli_options = set(re.findall(r"^\s+(?:-\w,)?--([a-z][a-z0-9-]*)", help_text, re.M))
    assert len(cli_options) > 25
    keywords = set(tetopt.improve_options())
    file_options = {"output", "json", "element", "help"}
    assert {o.replace("-", "_") for o in cli_options - file_options} == keywords
    for name in ("freeze_boundary", "allow_worse", "strict_volume"):
        assert tetopt.improve_options()[name][0], name  # switches
    assert "schedule_lookahead" in tetopt.improve.__doc__


def test_bad_options_raise_and_leave_the_mesh_untouched(rand1):
    m = tetopt.read(rand1)
    points, tets = m.points, m.tets
    for kwargs, error, match in (
        (dict(smooth="opt:nonsense"), ValueError, "unknown smoother 'opt:nonsense' in --smooth"),
        (dict(smooth="lap", passes=-1), ValueError, "--passes must be >= 0"),
        (dict(swap="sideways"), ValueError, "unknown swap criterion 'sideways'"),
        (dict(boundary="slide"), ValueError, "--boundary slide works with --preset aggressive only"),
        (dict(coplanar_tolerance=2.0), ValueError, "coplanar-tolerance"),
        (dict(passes="many", smooth="lap"), ValueError, "passes"),
        (dict(time_limit=-1.0), ValueError, "--time-limit must be >= 0"),
        (dict(bogus=1), TypeError, "unexpected keyword argument 'bogus'"),
        (dict(freeze_boundary=1), TypeError, "switch"),
    ):
        with pytest.raises(error, match=re.escape(match) if error is ValueError and "--" in match else match):
            tetopt.improve(m, **kwargs)
        assert np.array_equal(m.points, points) and np.array_equal(m.tets, tets), kwargs


def test_gil_is_released(rand1):
    m = tetopt.read(rand1)
    done = threading.Event()
    span = []

    def work():
        start = time.perf_counter()
        tetopt.improve(m, smooth="opt:maxmin-sine", passes=40, threads=1)
        span.append(time.perf_counter() - start)
        done.set()

    worker = threading.Thread(target=work)
    last, gap = time.perf_counter(), 0.0
    worker.start()
    while not done.is_set():
        now = time.perf_counter()
        gap, last = max(gap, now - last), now
    worker.join()
    assert span[0] > 0.1, "the run is too short to tell"
    # Holding the GIL, the run would stop this loop for its whole length.
    assert gap < 0.5 * span[0], (gap, span[0])


INTERRUPT_SCRIPT = textwrap.dedent("""
    import sys
    import numpy as np
    import tetopt
    m = tetopt.read(sys.argv[1])
    points, tets = m.points, m.tets
    print("ready", flush=True)
    try:
        tetopt.improve(m, smooth="opt:maxmin-sine", passes=1000000, threads=1, on_interrupt=sys.argv[2])
    except KeyboardInterrupt:
        same = np.array_equal(m.points, points) and np.array_equal(m.tets, tets)
        q = tetopt.quality(m)
        print("interrupted", "unchanged" if same else "changed", q["min_dihedral"] > 0, flush=True)
        sys.exit(0)
    print("finished", flush=True)
""")


@pytest.mark.parametrize("mode, expected", [("discard", "unchanged"), ("save", "changed")])
def test_ctrl_c_raises_keyboard_interrupt(rand1, tmp_path, mode, expected):
    script = tmp_path / "interrupt.py"
    script.write_text(INTERRUPT_SCRIPT)
    child = subprocess.Popen([sys.executable, str(script), rand1, mode], stdout=subprocess.PIPE, text=True,
                             env=dict(os.environ))
    assert child.stdout.readline().strip() == "ready"
    time.sleep(0.5)  # into the smoothing passes
    child.send_signal(2)
    try:
        out, _ = child.communicate(timeout=60)
    except subprocess.TimeoutExpired:
        child.kill()
        pytest.fail("Ctrl-C did not stop improve")
    assert child.returncode == 0
    assert out.split() == ["interrupted", expected, "True"]
