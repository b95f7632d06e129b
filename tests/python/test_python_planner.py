"""Planners written in Python: the contract (ZMP in, exact LIPM COM out), the conformance checks
(passed by a correct planner, failed by broken ones), errors as clear exceptions, options."""

import math

import numpy as np
import pytest

import pedilab
from capture_point_stepper import CapturePointStepper
from conftest import BoundaryRamp, register_once


def test_a_python_planner_passes_the_conformance_checks(sampled_bcr):
    report = pedilab.check_planner(sampled_bcr)
    report.assert_passed()
    assert report.checks == ["finite", "initial_state", "lipm", "deterministic", "bad_commands", "landing",
                             "settings"]
    assert len(report.scenarios) == len(pedilab.shipped_scenarios())


def test_the_example_stepper_passes_the_conformance_checks():
    name = register_once("test-capture-point", "the example stepper", CapturePointStepper)
    pedilab.check_planner(name).assert_passed()


def test_the_cxx_planners_pass_the_same_checks_from_python():
    assert pedilab.check_planner("bcr").passed
    assert pedilab.check_planner("qp-box").checks[-2:] == ["zmp_support", "settings"]


def test_the_com_is_the_exact_lipm_response_to_the_returned_zmp(boundary_ramp):
    result = pedilab.plan(pedilab.scenario("walk-forward"), planner=boundary_ramp, dt=0.001)
    first = result.intervals[0]
    w, T = first["omega"], first["T"]
    # The ZMP is the straight line from dxZ0 to dxZT, and x(t) = p(t) + C1 e^{wt} + C2 e^{-wt}
    # with C1, C2 from the initial state (the ramp's p'' = 0).
    inside = (result.interval == 0) & (result.t < T)
    t = result.t[inside]
    for a, axis in enumerate("xy"):
        z0, zT = first[f"{axis}.dxZ0"], first[f"{axis}.dxZT"]
        slope = (zT - z0) / T
        assert np.allclose(result.zmp[inside, a], z0 + slope * t, atol=1e-12)
        x0, v0 = first[f"{axis}.xG0"], first[f"{axis}.vG0"]
        c1 = 0.5 * ((x0 - z0) + (v0 - slope) / w)
        c2 = 0.5 * ((x0 - z0) - (v0 - slope) / w)
        expected = z0 + slope * t + c1 * np.exp(w * t) + c2 * np.exp(-w * t)
        assert np.allclose(result.com[inside, a], expected, atol=1e-12)
    # The relaxed values it reports are the trajectory's own: its ZMP ends and the COM goal reached.
    assert first["x.xZ0"] == first["x.dxZ0"] and first["x.xZT"] == pytest.approx(first["x.dxZT"], abs=1e-15)


class Knots(pedilab.Planner):
    def plan(self, interval):
        return pedilab.ZmpKnots(np.array([0.0, 0.25 * interval.T, interval.T]),
                                np.array([interval.dxZ0, 0.5 * (interval.dxZ0 + interval.dxZT), interval.dxZT]))


class Cubics(pedilab.Planner):
    def plan(self, interval):
        T = interval.T
        c = np.zeros((2, 2, 4))
        mid = 0.5 * (interval.dxZ0 + interval.dxZT)
        c[0, :, 0], c[0, :, 1] = interval.dxZ0, (mid - interval.dxZ0) / (0.25 * T)
        c[1, :, 0], c[1, :, 1] = mid, (interval.dxZT - mid) / (0.75 * T)
        return pedilab.ZmpCubics(np.array([0.0, 0.25 * T]), c)


def test_knots_and_cubics_describe_the_same_trajectory():
    a = pedilab.plan(pedilab.scenario("side-step"), planner=register_once("test-knots", "knots", Knots))
    b = pedilab.plan(pedilab.scenario("side-step"), planner=register_once("test-cubics", "cubics", Cubics))
    assert np.allclose(a.zmp, b.zmp, atol=1e-15) and np.allclose(a.com, b.com, atol=1e-13)
    # Both pass every check but one: an open-loop ZMP line steers nothing, its COM runs beyond the
    # leg's reach from the second interval on, and the shared divergence check says so for both.
    knots = pedilab.check_planner("test-knots", [pedilab.scenario("side-step")])
    cubics = pedilab.check_planner("test-cubics", [pedilab.scenario("side-step")])
    assert [f["message"] for f in knots.failures] == [f["message"] for f in cubics.failures]
    assert knots.failures and all(f["check"] == "finite" and "diverged: the COM " in f["message"]
                                  for f in knots.failures)
    assert a.metrics["all_solved"] is False and "diverged" in {row["status"] for row in a.intervals}


class Raising(pedilab.Planner):
    def plan(self, interval):
        raise KeyError("no footstep table")


class ReturnsNan(pedilab.Planner):
    def plan(self, interval):
        return np.array([interval.dxZ0, [math.nan, 0.0]])


class ReturnsOneKnot(pedilab.Planner):
    def plan(self, interval):
        return np.array([interval.dxZ0])


class ReturnsText(pedilab.Planner):
    def plan(self, interval):
        return "centre"


class KnotsPastT(pedilab.Planner):
    def plan(self, interval):
        return pedilab.ZmpKnots(np.array([0.0, 2 * interval.T]), np.array([interval.dxZ0, interval.dxZT]))


@pytest.mark.parametrize("planner, message", [
    (Raising, r"python planner 'test-raising': plan\(\) raised KeyError: 'no footstep table'"),
    (ReturnsNan, r"python planner 'test-returnsnan': the ZMP is not finite: zmp\[1, 0\] = nan"),
    (ReturnsOneKnot, r"python planner 'test-returnsoneknot': the ZMP must be an array \(m\+1, 2\).*got shape \(1, 2\)"),
    (ReturnsText, r"python planner 'test-returnstext': the ZMP is not an array of numbers"),
    (KnotsPastT, r"python planner 'test-knotspastt': the knot times must run from 0 to T"),
])
def test_a_failing_python_planner_raises_a_clear_runtime_error(planner, message):
    name = register_once("test-" + planner.__name__.lower(), "broken", planner)
    with pytest.raises(RuntimeError, match=message):
        pedilab.plan(pedilab.scenario("walk-forward"), planner=name)
    report = pedilab.check_planner(name, [pedilab.scenario("walk-forward")])
    assert not report.passed and "planning failed" in report.failures[-1]["message"]


class Noisy(CapturePointStepper):
    """Not deterministic: the example stepper (which passes every check), but each call moves the
    end ZMP of the scenario's last interval by another micrometre (there only, where the unstable
    LIPM cannot amplify it into a divergence that other checks would report too); the conformance
    checks must say so."""

    def __init__(self):
        self.calls = 0

    def plan(self, interval):
        self.calls += 1
        zmp = super().plan(interval)
        if len(interval.commands) == 1:
            zmp[-1] += 1e-6 * self.calls
        return zmp


def test_the_checks_catch_a_nondeterministic_planner_and_a_false_zmp_claim():
    report = pedilab.check_planner(register_once("test-noisy", "random", Noisy), [pedilab.scenario("walk-forward")])
    assert {f["check"] for f in report.failures} == {"deterministic"}
    with pytest.raises(AssertionError, match="deterministic"):
        report.assert_passed()
    # The boundary ramp ends at the support sole's centre, 34.6 mm from its side edges: a claimed
    # 50 mm margin is refuted.
    name = register_once("test-claims-margin", "claims a margin", BoundaryRamp, zmp_constraint_margin=0.05)
    report = pedilab.check_planner(name, [pedilab.scenario("walk-forward")])
    assert "zmp_support" in {f["check"] for f in report.failures}


class Gain(pedilab.Planner):
    def __init__(self, share=0.5, flat=False):
        self.share, self.flat = share, flat

    def plan(self, interval):
        end = interval.dxZ0 + self.share * (interval.dxZT - interval.dxZ0)
        return np.array([end, end] if self.flat else [interval.dxZ0, end])


def test_declared_options_reach_the_planner_and_are_checked():
    name = register_once("test-gain", "a share of the way", Gain, options={
        "share": {"default": 0.5, "lower": 0.0, "upper": 1.0, "doc": "how far the ZMP moves"},
        "flat": {"default": 0, "kind": "flag"}})
    half = pedilab.plan(pedilab.scenario("walk-forward"), planner=name)
    full = pedilab.plan(pedilab.scenario("walk-forward"), planner=name, options={"share": 1.0})
    ramp = pedilab.plan(pedilab.scenario("walk-forward"), planner=register_once(
        "test-boundary-ramp", "test: ZMP line from dxZ0 to dxZT", BoundaryRamp))
    assert np.allclose(full.zmp, ramp.zmp, atol=1e-15) and not np.allclose(half.zmp, ramp.zmp, atol=1e-3)
    assert half.metrics["planner_options"] == {"share": 0.5, "flat": False}
    with pytest.raises(ValueError, match="share"):
        pedilab.plan(pedilab.scenario("walk-forward"), planner=name, options={"share": 2.0})
    info = pedilab.planner_info(name)
    assert info["traits"]["family"] == "external" and info["options"][0]["doc"] == "how far the ZMP moves"


def test_registration_refuses_what_it_cannot_use():
    with pytest.raises(ValueError, match="registered twice"):
        pedilab.register_planner("bcr", "again", BoundaryRamp)
    with pytest.raises(ValueError, match="no plan"):
        pedilab.register_planner("test-no-plan", "not a planner", object)
    with pytest.raises(ValueError, match="options.share.default"):
        pedilab.register_planner("test-bad-default", "bad", Gain, options={"share": {"default": 2.0, "upper": 1.0}})
    assert "test-no-plan" not in dict(pedilab.planners())


def test_a_python_planner_close_to_bcr_plans_and_drives_like_it(sampled_bcr):
    ours = pedilab.plan(pedilab.scenario("walk-forward"), planner=sampled_bcr)
    theirs = pedilab.plan(pedilab.scenario("walk-forward"))
    assert np.abs(ours.com - theirs.com).max() < 1e-4  # the sampled ZMP is within 0.1 mm of (10)
    # Online: replanned from the measured state at every interval boundary, in the drive's own loop.
    result = pedilab.drive(pedilab.scenario("walk-forward"), planner=sampled_bcr, mode="online")
    assert result.metrics["mode"] == "online" and not result.fell and result.metrics["end"] == "completed"
    assert [row["k"] for row in result.intervals] == list(range(7))
