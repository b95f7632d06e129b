"""pedilab.solve against `pedilab solve`: the same keys, the same numbers to the last digit."""

import json
import math

import numpy as np
import pytest

import pedilab

KEYS = ["xZ0", "xZT", "xGT", "vT", "C1", "C2"]


def random_problem(rng):
    # Around the paper's walking: omega of a 0.2-0.4 m COM height, T 0.3-1 s, beta 0.3-1.7 with
    # some at and next to 1 (the beta = 1 form and its neighbourhood), weights over two decades.
    beta = rng.choice([rng.uniform(0.3, 1.7), 1.0, 1.0 + rng.uniform(-1e-6, 1e-6)])
    return {
        "omega": float(np.sqrt(9.80665 / rng.uniform(0.2, 0.4))),
        "T": float(rng.uniform(0.3, 1.0)),
        "beta": float(beta),
        "x0": float(rng.uniform(-0.05, 0.05)),
        "v0": float(rng.uniform(-0.3, 0.3)),
        "dxZ0": float(rng.uniform(-0.06, 0.06)),
        "dxZT": float(rng.uniform(-0.06, 0.06)),
        "dxGT": float(rng.uniform(-0.05, 0.05)),
        "dvT": float(rng.uniform(-0.2, 0.2)),
        "q": [float(10 ** rng.uniform(-1, 1)) * s for s in (10, 0.1, 1, 20)],
    }


@pytest.mark.parametrize("solver, count", [("bcr", 40), ("qp-ldlt", 10)])
def test_solve_equals_the_cli_to_the_last_digit(cli, solver, count):
    rng = np.random.default_rng(17)
    for _ in range(count):
        problem = random_problem(rng)
        ours = pedilab.solve(problem, solver)
        theirs = json.loads(cli(["solve", "--planner", solver], json.dumps(problem)).stdout)
        assert set(ours) == set(theirs)
        for key in KEYS:
            assert ours[key] == theirs[key], (key, problem)  # 17 significant digits: exact doubles
        for key in ("form", "solver", "status", "detail", "iterations", "constraint_violation"):
            assert ours[key] == theirs[key], key


def test_solution_meets_the_initial_state():
    # x(0) = C1 + C2 + (ZMP particular part): with the general form x(t) = C1 e^{wt} + C2 e^{-wt}
    # + xZT + (xZ0 - xZT)/(1 - beta^2) e^{-beta w t}.
    p = {"omega": 5.815, "T": 0.7, "beta": 0.5, "x0": 0.01, "v0": 0.1, "dxZ0": 0.047, "dxZT": -0.047,
         "dxGT": 0.0, "dvT": 0.0, "q": [10, 0.1, 1, 20]}
    s = pedilab.solve(p)
    assert s["form"] == "general" and s["status"] == "solved"
    w, b = p["omega"], p["beta"]
    a = (s["xZ0"] - s["xZT"]) / (1 - b * b)
    assert s["C1"] + s["C2"] + s["xZT"] + a == pytest.approx(p["x0"], abs=1e-14)
    assert w * (s["C1"] - s["C2"]) - b * w * a == pytest.approx(p["v0"], abs=1e-13)
    T = p["T"]
    xT = s["C1"] * math.exp(w * T) + s["C2"] * math.exp(-w * T) + s["xZT"] + a * math.exp(-b * w * T)
    assert xT == pytest.approx(s["xGT"], abs=1e-12)


def valid():
    return {"omega": 5.815, "T": 0.7, "beta": 0.5, "x0": 0.0, "v0": 0.1, "dxZ0": 0.047, "dxZT": -0.047,
            "dxGT": 0.0, "dvT": 0.0, "q": [10, 0.1, 1, 20]}


@pytest.mark.parametrize("change, key", [
    ({"omega": float("nan")}, "omega"),
    ({"T": -0.7}, "T"),
    ({"beta": 0.0}, "beta"),
    ({"v0": float("inf")}, "v0"),
    ({"dxGT": "zero"}, "dxGT"),
    ({"q": [10, 0.1, 1]}, "q"),
    ({"q": [10, 0.0, 1, 20]}, "q"),
    ({"speed": 1.0}, "speed"),
])
def test_bad_input_raises_value_error_naming_the_key(change, key):
    problem = valid() | change
    with pytest.raises(ValueError, match=rf"^{key}"):
        pedilab.solve(problem)


def test_a_missing_key_and_an_unknown_solver_are_named():
    problem = valid()
    del problem["dvT"]
    with pytest.raises(ValueError, match="dvT: missing key"):
        pedilab.solve(problem)
    with pytest.raises(ValueError, match="unknown interval solver 'nope'"):
        pedilab.solve(valid(), "nope")


def test_numpy_values_are_accepted():
    problem = valid() | {"x0": np.float64(0.0), "q": np.array([10, 0.1, 1, 20])}
    assert pedilab.solve(problem) == pedilab.solve(valid())
