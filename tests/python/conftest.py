"""Fixtures of the Python suite. CTest sets PYTHONPATH to build/python and
TETOPT_CLI to the tetopt executable (tests/CMakeLists.txt)."""
import os
import subprocess

import pytest


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("TETOPT_CLI")
    if not path or not os.path.exists(path):
        pytest.fail("TETOPT_CLI must name the tetopt executable (CTest sets it)")
    return path


def run_cli(cli, *args):
    return subprocess.run([cli, *args], check=True, capture_output=True, text=True)


@pytest.fixture(scope="session")
def rand1(cli, tmp_path_factory):
    path = tmp_path_factory.mktemp("meshes") / "rand1.mesh"
    run_cli(cli, "generate", "rand1", "--seed", "1", "-o", str(path))
    return str(path)


@pytest.fixture(scope="session")
def hexgrid(cli, tmp_path_factory):
    path = tmp_path_factory.mktemp("meshes") / "grid.vtu"
    run_cli(cli, "generate", "hexgrid", "-o", str(path))
    return str(path)
