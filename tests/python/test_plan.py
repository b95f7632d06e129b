"""pedilab.plan against `pedilab plan`: the same trajectory, intervals, metrics and whole-body
check, to the last digit; scenarios as dicts read like files; bad input named."""

import math

import numpy as np
import pytest
import yaml

import pedilab
from conftest import read_csv, read_json

TRAJECTORY = {  # trajectory.csv's columns in the result's arrays
    "com_x": ("com", 0), "com_y": ("com", 1), "com_z": ("com", 2),
    "com_vx": ("com_velocity", 0), "com_vy": ("com_velocity", 1), "com_vz": ("com_velocity", 2),
    "com_ax": ("com_acceleration", 0), "com_ay": ("com_acceleration", 1),
    "zmp_x": ("zmp", 0), "zmp_y": ("zmp", 1),
    "lfoot_x": ("left_foot", 0), "lfoot_y": ("left_foot", 1), "lfoot_z": ("left_foot", 2),
    "rfoot_x": ("right_foot", 0), "rfoot_y": ("right_foot", 1), "rfoot_z": ("right_foot", 2),
    "lfoot_yaw": ("foot_yaw", 0), "rfoot_yaw": ("foot_yaw", 1),
}


def without_timing(metrics):
    return {k: v for k, v in metrics.items() if k != "plan_time_us"}


@pytest.fixture(scope="module")
def walk(cli, tmp_path_factory):
    """walk-forward planned by bcr with the whole-body check, by the CLI and by the module."""
    out = tmp_path_factory.mktemp("plan") / "walk"
    cli(["plan", pedilab.scenario("walk-forward"), "--whole-body", "--no-plots", "--out", str(out), "--dt", "0.004"])
    return out, pedilab.plan(pedilab.scenario("walk-forward"), dt=0.004, whole_body=True)


def test_the_trajectory_equals_the_clis(walk):
    out, result = walk
    csv = read_csv(out / "trajectory.csv")
    n = len(csv["t"])
    assert result.t.shape == (n,) and result.com.shape == (n, 3) and result.zmp.shape == (n, 2)
    assert np.array_equal(result.t, csv["t"])
    assert np.array_equal(result.interval, csv["interval"])
    for column, (name, axis) in TRAJECTORY.items():
        assert np.array_equal(getattr(result, name)[:, axis], csv[column]), column
    assert np.array_equal(result.zmp_margin, csv["zmp_margin"])
    assert list(result.support) == list(csv["support"])


def test_intervals_and_metrics_equal_the_clis(walk):
    out, result = walk
    csv = read_csv(out / "intervals.csv")
    assert len(result.intervals) == len(csv["k"])
    for k, row in enumerate(result.intervals):
        assert list(row) == list(csv)
        for key, value in row.items():
            if key == "plan_us":
                continue  # wall time
            expected = csv[key][k]
            assert (value == expected) if isinstance(value, str) else (float(value) == expected), key
    metrics = read_json(out / "metrics.json")
    assert without_timing(result.metrics) == without_timing(metrics)


def test_the_whole_body_check_equals_the_clis(walk):
    out, result = walk
    joints = read_csv(out / "joints.csv")
    dynamics = read_csv(out / "dynamics.csv")
    names = [c for c in joints if c not in ("t", "stretch")]
    assert result.q_columns == names
    assert result.joint_names == names[7:]
    assert np.array_equal(result.whole_body_t, joints["t"])
    assert np.array_equal(result.stretch, joints["stretch"])
    assert result.q.shape == (len(joints["t"]), len(names))
    for i, name in enumerate(names):
        assert np.array_equal(result.q[:, i], joints[name]), name
    assert np.array_equal(result.dynamics_zmp[:, 0], dynamics["zmp_x"], equal_nan=True)
    assert np.array_equal(result.dynamics_zmp[:, 1], dynamics["zmp_y"], equal_nan=True)
    assert np.array_equal(result.fz, dynamics["fz"])
    for j, name in enumerate(result.joint_names):
        assert np.array_equal(result.torques[:, j], dynamics["tau_" + name]), name


def test_the_plan_is_physical(walk):
    _, result = walk
    # Every sample: the LIPM's acceleration w^2 (x - zmp) with its interval's omega; the walk starts
    # at rest; the LIPM ZMP stays in the support; the IK reaches every posture; the torques peak
    # near the rating.
    omega = np.array([row["omega"] for row in result.intervals])[result.interval]
    assert np.allclose(result.com_acceleration, omega[:, None] ** 2 * (result.com[:, :2] - result.zmp), atol=1e-9)
    assert np.array_equal(result.com_velocity[0], [0.0, 0.0, 0.0])  # the walk starts at rest
    assert result.metrics["lipm_zmp_margin_min"] >= 0.0 and result.metrics["lipm_zmp_violation_time"] == 0.0
    assert result.metrics["whole_body"]["ik"]["ok"]
    assert 4.0 < np.abs(result.torques).max() < 4.8  # docs/results.md's 4.65 N m peak, within the rating


def test_arrays_are_not_copies(walk):
    _, result = walk
    for name in ("t", "com", "zmp", "q", "torques", "dynamics_zmp"):
        array = getattr(result, name)
        assert not array.flags.owndata and array.base is not None, name  # a view of the C++ buffer


def test_a_scenario_dict_plans_like_its_file():
    path = pedilab.scenario("side-step")
    with open(path) as f:
        as_dict = yaml.safe_load(f)
    a, b = pedilab.plan(path), pedilab.plan(as_dict)
    assert np.array_equal(a.com, b.com) and np.array_equal(a.zmp, b.zmp)
    assert as_dict["steps"][1]["foot"] in ("L", "R")


def test_options_change_the_plan():
    base = pedilab.plan(pedilab.scenario("walk-forward"))
    tuned = pedilab.plan(pedilab.scenario("walk-forward"), options={"weights.y.q3": 5.0, "beta": 0.7})
    assert tuned.intervals[0]["y.q3"] == 5.0 and tuned.intervals[0]["beta"] == 0.7
    assert not np.array_equal(base.zmp, tuned.zmp)


def test_an_unsolved_plan_is_returned_but_never_checked_whole_body():
    # mpc tracking its ZMP reference 3e11 times harder than the jerk: its COM runs away.
    options = {"weights.zmp": 3e5}
    r = pedilab.plan(pedilab.scenario("walk-forward"), planner="mpc", options=options)
    assert r.metrics["all_solved"] is False and r.metrics["unsolved_intervals"][0] == 2
    assert r.intervals[2]["status"] == "diverged" and "beyond the reach" in r.intervals[2]["detail"]
    with pytest.raises(RuntimeError, match=r"unsolved: steps\[2\] \(diverged: the COM .*\): no whole-body check"):
        pedilab.plan(pedilab.scenario("walk-forward"), planner="mpc", options=options, whole_body=True)


def scenario_dict():
    with open(pedilab.scenario("walk-forward")) as f:
        return yaml.safe_load(f)


@pytest.mark.parametrize("change, key", [
    (lambda s: s["steps"][2].update(target=[0.1, math.nan, 0.0]), r"steps\[2\]\.target"),
    (lambda s: s["defaults"].update(T=-1.0), r"defaults\.T"),
    (lambda s: s["initial"].update(com=[0.0, 0.0]), r"initial\.com"),
    (lambda s: s.update(speed=1.0), "speed"),
    (lambda s: s["steps"][0].update(foot="X"), r"steps\[0\]\.foot"),
])
def test_a_bad_scenario_dict_raises_value_error_naming_the_key(change, key):
    scenario = scenario_dict()
    change(scenario)
    with pytest.raises(ValueError, match=key):
        pedilab.plan(scenario)


def test_bad_arguments_raise_value_error_naming_them(tmp_path):
    walk = pedilab.scenario("walk-forward")
    with pytest.raises(ValueError, match="dt: must be > 0"):
        pedilab.plan(walk, dt=0.0)
    with pytest.raises(ValueError, match="dt: must be > 0"):
        pedilab.plan(walk, dt=math.nan)
    with pytest.raises(ValueError, match="unknown planner 'nope'"):
        pedilab.plan(walk, planner="nope")
    with pytest.raises(ValueError, match="weights.y.q9"):
        pedilab.plan(walk, options={"weights.y.q9": 1.0})
    with pytest.raises(ValueError, match="beta"):
        pedilab.plan(walk, options={"beta": 99.0})
    with pytest.raises(ValueError, match="beta"):
        pedilab.plan(walk, options={"beta": math.nan})
    with pytest.raises(ValueError, match="no-such.yaml"):
        pedilab.plan(str(tmp_path / "no-such.yaml"))
    with pytest.raises(ValueError, match="robot"):
        pedilab.plan(walk, robot=tmp_path / "no-robot.yaml")


def test_registry_lists():
    names = dict(pedilab.planners())
    assert "bcr" in names and "dcm" in names
    assert "bcr" in dict(pedilab.interval_solvers())
    assert pedilab.planner_info("bcr")["traits"]["family"] == "paper"
    with pytest.raises(ValueError, match="unknown planner"):
        pedilab.planner_info("nope")
