"""The examples run (briefly) and say what they found."""

import os
import subprocess
import sys

import pytest

from conftest import SOURCE_DIR

EXAMPLES = os.path.join(SOURCE_DIR, "examples", "python")


def run_example(name, *args):
    # Run from the examples' folder, as their usage says, with the module this test imports.
    path = [os.path.abspath(p) for p in os.environ.get("PYTHONPATH", "").split(os.pathsep) if p]
    env = dict(os.environ, PYTHONPATH=os.pathsep.join(path))
    result = subprocess.run([sys.executable, os.path.join(EXAMPLES, name), *args], capture_output=True, text=True,
                            timeout=300, cwd=EXAMPLES, env=env)
    assert result.returncode == 0, result.stdout + result.stderr
    return result.stdout


def test_weight_study(tmp_path):
    out = run_example("weight_study.py", "--brief", "--out", str(tmp_path))
    assert "8 evaluations" in out and "best" in out
    assert (tmp_path / "weight_study.png").stat().st_size > 10_000


def test_compare_planners(tmp_path):
    out = run_example("compare_planners.py", "--brief", "--out", str(tmp_path / "run"))
    assert "capture-point" in out and "COM goal gap max" in out
    assert (tmp_path / "run" / "report.html").is_file()
