"""pedilab.drive against `pedilab drive`: the same simulated samples and metrics, open loop and
with a stabiliser (its signals too); the stabiliser the robot's unless named; a stepping layer
online; replanning within intervals as `--replan-every`; bad input named."""

import numpy as np
import pytest

import pedilab
from conftest import read_csv, read_json


@pytest.fixture(scope="module")
def online(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("drive") / "walk"
    push = (1.2, 8.0, -4.0, 0.1)
    cli(["drive", pedilab.scenario("walk-forward"), "--mode", "online", "--push", ",".join(map(str, push)),
         "--no-plots", "--out", str(out)])
    return out, pedilab.drive(pedilab.scenario("walk-forward"), mode="online", pushes=[push])


@pytest.fixture(scope="module")
def closed_loop(cli, tmp_path_factory):
    out = tmp_path_factory.mktemp("drive") / "stabilised"
    cli(["drive", pedilab.scenario("walk-forward"), "--stabiliser", "dcm-tracking", "--stabiliser-option",
         "dcm_gain=3", "--no-plots", "--out", str(out)])
    return out, pedilab.drive(pedilab.scenario("walk-forward"), stabiliser="dcm-tracking",
                              stabiliser_options={"dcm_gain": 3})


def assert_samples_equal(out, result):
    sim = read_csv(out / "sim.csv")
    n = len(sim["t"])
    assert result.com.shape == (n, 3) and result.torques.shape == (n, len(result.joint_names))
    assert np.array_equal(result.t, sim["t"])
    assert np.array_equal(result.interval, sim["interval"]) and np.array_equal(result.holding, sim["holding"])
    for i, axis in enumerate("xyz"):
        assert np.array_equal(result.com[:, i], sim["com_" + axis])
        assert np.array_equal(result.com_velocity[:, i], sim["com_v" + axis])
        assert np.array_equal(result.planned_com[:, i], sim["planned_com_" + axis])
        assert np.array_equal(result.base_position[:, i], sim["base_" + axis])
    for i, q in enumerate(("qw", "qx", "qy", "qz")):
        assert np.array_equal(result.base_orientation[:, i], sim["base_" + q])
    for i, axis in enumerate("xy"):
        assert np.array_equal(result.zmp[:, i], sim["zmp_" + axis], equal_nan=True)
        assert np.array_equal(result.planned_zmp[:, i], sim["planned_zmp_" + axis])
        assert np.array_equal(result.push[:, i], sim["push_" + axis])
    assert np.array_equal(result.fz_left, sim["fz_left"]) and np.array_equal(result.fz_right, sim["fz_right"])
    for i, axis in enumerate("xy"):
        assert np.array_equal(result.zmp_sensed[:, i], sim["zmp_sensed_" + axis], equal_nan=True)
    for i, side in enumerate(("left", "right")):
        assert np.array_equal(getattr(result, "fz_sensed_" + side), sim["fz_sensed_" + side])
        assert np.array_equal(result.contact[:, i], sim["contact_" + side])
    for j, name in enumerate(result.joint_names):
        assert np.array_equal(result.torques[:, j], sim["tau_" + name]), name
    # The stabiliser's signals.
    for i, axis in enumerate("xy"):
        assert np.array_equal(result.desired_zmp[:, i], sim["desired_zmp_" + axis])
        assert np.array_equal(result.dcm_error[:, i], sim["dcm_error_" + axis])
        assert np.array_equal(result.com_offset[:, i], sim["com_offset_" + axis])
    for i, angle in enumerate(("roll", "pitch")):
        assert np.array_equal(result.tilt_left[:, i], sim["tilt_left_" + angle])
        assert np.array_equal(result.tilt_right[:, i], sim["tilt_right_" + angle])
    assert np.array_equal(result.foot_height_difference, sim["foot_height_difference"])
    assert np.array_equal(result.zmp_saturated, sim["zmp_saturated"])
    assert np.array_equal(result.contact[:, 0], sim["contact_left"])
    assert np.array_equal(result.contact[:, 1], sim["contact_right"])


def assert_metrics_equal(out, result):
    metrics = read_json(out / "metrics.json")
    timing = {"timing", "wall_us", "tick", "plan_time_us"}

    def strip(d):
        return {k: strip(v) if isinstance(v, dict) else v for k, v in d.items()
                if k not in timing and not k.endswith("_us") and "seconds" not in k}

    assert strip(result.metrics) == strip(metrics)
    assert len(result.intervals) == len(read_csv(out / "intervals.csv")["k"])
    footsteps = read_csv(out / "footsteps.csv")
    assert [f["measured_time"] for f in result.footsteps] == list(footsteps["measured_time"])


@pytest.mark.parametrize("drive", ["online", "closed_loop"])
def test_the_samples_and_metrics_equal_the_clis(drive, request):
    out, result = request.getfixturevalue(drive)
    assert_samples_equal(out, result)
    assert_metrics_equal(out, result)


def test_the_stabiliser_is_the_robots_unless_named(online, closed_loop):
    # The shipped robot names none: open loop, every stabiliser signal zero (the contact state is the
    # sensors', recorded either way).
    _, open_loop = online
    assert open_loop.metrics["stabiliser"] == "none" and open_loop.metrics["stabiliser_options"] == {}
    assert not open_loop.desired_zmp.any() and not open_loop.dcm_error.any() and not open_loop.zmp_saturated.any()
    assert open_loop.contact.any(axis=0).all(), "each sole is loaded at some time"
    _, stabilised = closed_loop
    assert stabilised.metrics["stabiliser"] == "dcm-tracking"
    assert stabilised.metrics["stabiliser_options"]["dcm_gain"] == 3
    assert stabilised.contact.any(axis=0).all(), "each sole is loaded at some time"


def test_the_stabilisers_are_listed_with_their_traits():
    names = dict(pedilab.stabilisers())
    assert {"none", "dcm-tracking", "com-zmp"} <= set(names)
    assert pedilab.stabiliser_info("dcm-tracking")["traits"]["feedback"] is True
    assert pedilab.stabiliser_info("none")["traits"]["feedback"] is False
    assert any(o["key"] == "dcm_gain" for o in pedilab.stabiliser_info("dcm-tracking")["options"])
    with pytest.raises(ValueError, match="nope"):
        pedilab.stabiliser_info("nope")


def test_the_stepping_layer_moves_the_online_footsteps():
    result = pedilab.drive(pedilab.scenario("walk-forward"), mode="online", stabiliser="dcm-tracking",
                           stepping="capture-point", stepping_options={"gain": 0.5})
    assert result.metrics["stepping"] == "capture-point" and result.metrics["stepping_options"]["gain"] == 0.5
    assert result.metrics["stepping_active"] is True and not result.fell
    assert [f["moved_by"] for f in result.footsteps] == ["capture-point"] * 4
    for f in result.footsteps:
        assert f["realised_x"] - f["commanded_x"] == pytest.approx(0.5 * f["capture_point_offset_x"], abs=1e-12)
    assert {"none", "capture-point"} <= set(dict(pedilab.stepping_layers()))
    assert pedilab.stepping_info("capture-point")["traits"]["feedback"] is True
    with pytest.raises(ValueError, match="nope"):
        pedilab.stepping_info("nope")


def test_replanning_within_intervals_equals_the_clis(cli, tmp_path):
    out = tmp_path / "replanned"
    cli(["drive", pedilab.scenario("walk-forward"), "--mode", "online", "--stabiliser", "dcm-tracking",
         "--replan-every", "0.05", "--no-plots", "--out", str(out)])
    result = pedilab.drive(pedilab.scenario("walk-forward"), mode="online", stabiliser="dcm-tracking", replan_every=0.05)
    assert result.metrics["replan_every"] == "0.05" and not result.fell
    assert result.metrics["replans"]["made"] == read_json(out / "metrics.json")["replans"]["made"] > 0
    sim = read_csv(out / "sim.csv")
    np.testing.assert_array_equal(result.com[:, 0], sim["com_x"])
    for bad, key in [(-0.01, "replan_every"), ("often", "replan_every")]:
        with pytest.raises(ValueError, match=key):
            pedilab.drive(pedilab.scenario("walk-forward"), mode="online", replan_every=bad)
    with pytest.raises(ValueError, match="playback"):
        pedilab.drive(pedilab.scenario("walk-forward"), replan_every=0)


def test_the_drive_is_physical(online):
    _, result = online
    # The push acts when asked; the robot walks on (no fall), carried by the floor: the soles'
    # vertical forces add up to its weight (6.712 kg) on average over the motion.
    active = np.abs(result.push[:, 0] - 8.0) < 1e-12
    assert np.allclose(result.t[active].min(), 1.2, atol=2e-3) and np.allclose(result.t[active].max(), 1.3, atol=2e-3)
    assert not result.fell and result.metrics["end"] == "completed"
    weight = 6.712 * 9.80665
    assert np.mean(result.fz_left + result.fz_right) == pytest.approx(weight, rel=0.05)
    assert np.abs(result.com - result.planned_com).max() < 0.03


def test_torques_are_a_view_of_the_drive():
    result = pedilab.drive(pedilab.scenario("walk-forward"))
    assert not result.torques.flags.owndata and result.torques.base is not None
    torques = result.torques
    del result  # the view keeps the drive alive
    assert np.isfinite(torques).all() and np.abs(torques).max() <= 4.8 + 1e-9  # saturated at the rating


@pytest.mark.parametrize("kwargs, key", [
    ({"mode": "replay"}, "mode"),
    ({"estimator": "oracle"}, "estimator"),
    ({"pushes": [(1.0, 10.0, 0.0)]}, r"pushes\[0\]"),
    ({"pushes": [(1.0, float("nan"), 0.0, 0.1)]}, r"pushes\[0\]"),
    ({"pushes": [(1.0, 10.0, 0.0, -0.1)]}, r"pushes\[0\]"),
    ({"pushes": ["strong"]}, r"pushes\[0\]"),
    ({"planner": "nope"}, "nope"),
    ({"stabiliser": "nope"}, "--stabiliser: unknown stabiliser 'nope'"),
    ({"stabiliser": "dcm-tracking", "stabiliser_options": {"nope": 1}}, "nope"),
    ({"stabiliser": "dcm-tracking", "stabiliser_options": {"dcm_gain": 0.5}}, "dcm_gain"),
    ({"stabiliser": "dcm-tracking", "stabiliser_options": {"dcm_gain": "high"}}, "stabiliser_options: dcm_gain"),
    ({"stabiliser_options": [1]}, "stabiliser_options"),
    ({"stabiliser": 3}, "stabiliser"),
    ({"mode": "online", "stepping": "nope"}, "--stepping: unknown stepping layer 'nope'"),
    ({"mode": "online", "stepping": "capture-point", "stepping_options": {"gain": 9}}, "gain"),
    ({"mode": "online", "stepping": 3}, "stepping"),
    ({"stepping": "capture-point"}, "playback drives plans made beforehand"),
])
def test_bad_input_raises_value_error_naming_the_key(kwargs, key):
    with pytest.raises(ValueError, match=key):
        pedilab.drive(pedilab.scenario("walk-forward"), **kwargs)


def test_bumpless_replans_equal_the_clis(cli, tmp_path):
    out = tmp_path / "blended"
    cli(["drive", pedilab.scenario("walk-forward"), "--mode", "online", "--stabiliser", "dcm-tracking",
         "--replan-blend", "0.2", "--no-plots", "--out", str(out)])
    result = pedilab.drive(pedilab.scenario("walk-forward"), mode="online", stabiliser="dcm-tracking", replan_blend=0.2)
    assert result.metrics["replan_blend"] == 0.2 and not result.fell
    sim = read_csv(out / "sim.csv")
    np.testing.assert_array_equal(result.com[:, 0], sim["com_x"])
    for bad in [-0.1, 2.5]:
        with pytest.raises(ValueError, match="replan_blend"):
            pedilab.drive(pedilab.scenario("walk-forward"), mode="online", replan_blend=bad)
    with pytest.raises(ValueError, match="playback"):
        pedilab.drive(pedilab.scenario("walk-forward"), replan_blend=0.2)
