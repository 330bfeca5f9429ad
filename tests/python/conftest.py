"""Shared by the tests of the arcverify Python module (CTest runs them with pytest: test
python_module). The environment says where the build is: PYTHONPATH=build/python (the package),
ARCVERIFY_EXE (the command, whose output is the module's truth) and ARCVERIFY_SOURCE_DIR."""
import os
import subprocess
import sys

import pytest

EXE = os.environ.get("ARCVERIFY_EXE", "build/arcverify")
SOURCE = os.environ.get("ARCVERIFY_SOURCE_DIR", ".")

# 12 cases over both regimes; closed_form and certified only: a run of a few seconds.
SMALL_GRID = """
[grid]
n = [3, 4, 7]
kappa = [0.5, 1e4]
tf = [1.0, 5.0]
c = [1.0]
[run]
methods = ["closed_form", "certified"]
"""


def run_cli(*args, check=True):
    """The command with ARGS: (returncode, stdout, stderr)."""
    done = subprocess.run([EXE, *args], capture_output=True, text=True, timeout=600)
    if check and done.returncode != 0:
        raise AssertionError(f"arcverify {' '.join(args)}: exit {done.returncode}\n{done.stderr}")
    return done.returncode, done.stdout, done.stderr


def python_candidate(script):
    """--candidate's COMMAND for a Python script, with this interpreter (its site packages)."""
    return f"{sys.executable} {script}"


@pytest.fixture(scope="session")
def small_run(tmp_path_factory):
    """A finished run (sweep and report) of SMALL_GRID: its directory."""
    base = tmp_path_factory.mktemp("small_run")
    grid = base / "grid.toml"
    grid.write_text(SMALL_GRID)
    run_cli("run", "--grid", str(grid), "--out", str(base / "run"), "--jobs", "1", "--quiet",
            check=False)
    assert (base / "run" / "summary.json").exists()
    return base / "run"
