"""Shared fixtures of the Python module's tests: the CLI built beside the module, the source
tree, and the Python planners the tests register (once per process: the registry is global)."""

import csv
import json
import math
import os
import subprocess
import sys

import numpy as np
import pytest

import pedilab

SOURCE_DIR = os.environ.get("PEDILAB_SOURCE_DIR", os.path.abspath(os.path.join(os.path.dirname(__file__), "..", "..")))
sys.path.insert(0, os.path.join(SOURCE_DIR, "examples", "python"))


@pytest.fixture(scope="session")
def cli():
    """Runs the pedilab executable: cli(args, stdin="") -> CompletedProcess (text)."""
    exe = os.environ.get("PEDILAB_EXE")
    if not exe:
        pytest.skip("PEDILAB_EXE is not set (CTest sets it)")

    def run(args, stdin="", check=True):
        result = subprocess.run([exe, *args], input=stdin, capture_output=True, text=True, timeout=300)
        if check and result.returncode != 0:
            raise AssertionError(f"pedilab {' '.join(args)} exited {result.returncode}: {result.stderr}")
        return result

    return run


def read_csv(path):
    """A CSV file pedilab wrote, as {column: array} (numbers float64, the rest str)."""
    with open(path, newline="") as f:
        header, *rows = list(csv.reader(f))
    columns = {}
    for i, name in enumerate(header):
        cells = [r[i] for r in rows]
        try:  # empty cells (a stage that did not run) as NaN, as pedilab.run reads them
            columns[name] = np.array([float(c) if c else math.nan for c in cells])
        except ValueError:
            columns[name] = np.array(cells, dtype=object)
    return columns


def read_json(path):
    with open(path) as f:
        return json.load(f)


class BoundaryRamp(pedilab.Planner):
    """The ZMP a straight line from the desired kick ZMP to the desired end ZMP (eq. (25)-(26)),
    unrelaxed: the COM goal is whatever that ZMP leads to."""

    def plan(self, interval):
        return np.array([interval.dxZ0, interval.dxZT])


class SampledBcr(pedilab.Planner):
    """The paper's planner through pedilab.solve, its exponential ZMP (10) sampled at 41 knots:
    a Python planner close to bcr, so the robot walks with it."""

    def plan(self, interval):
        knots = np.linspace(0.0, interval.T, 41)
        zmp = np.empty((knots.size, 2))
        for a in range(2):
            s = pedilab.solve({"omega": interval.omega, "T": interval.T, "beta": interval.beta,
                               "x0": interval.x0[a], "v0": interval.v0[a], "dxZ0": interval.dxZ0[a],
                               "dxZT": interval.dxZT[a], "dxGT": interval.dxGT[a], "dvT": interval.dvT[a],
                               "q": list(interval.q[a])})
            zmp[:, a] = s["xZT"] + (s["xZ0"] - s["xZT"]) * np.exp(-interval.beta * interval.omega * knots)
        return pedilab.ZmpKnots(knots, zmp)


def register_once(name, description, factory, **kwargs):
    if name not in dict(pedilab.planners()):
        pedilab.register_planner(name, description, factory, **kwargs)
    return name


@pytest.fixture(scope="session")
def boundary_ramp():
    return register_once("test-boundary-ramp", "test: ZMP line from dxZ0 to dxZT", BoundaryRamp)


@pytest.fixture(scope="session")
def sampled_bcr():
    return register_once("test-sampled-bcr", "test: bcr's ZMP sampled", SampledBcr)
