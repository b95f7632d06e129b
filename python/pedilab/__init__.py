"""pedilab from Python: biped walking pattern planning after Sugihara & Nakamura (T-RO 2009).

The C++ core does the work (planning, the whole-body check, the simulated drive, the experiment
runner); these functions are its front ends, like the `pedilab` command's:

  solve(problem, solver="bcr")                   one interval: `pedilab solve`'s keys in and out
  plan(scenario, planner="bcr", ...)             `pedilab plan` as numpy arrays
  drive(scenario, planner="bcr", stabiliser=None, stepping=None, ...)   `pedilab drive` as numpy arrays
  run(experiment, out, threads=0)                `pedilab run`; returns results.csv as a table
  register_planner(name, description, factory)   a planner written in Python (pedilab.Planner)
  check_planner(name, scenarios=None)            the conformance checks on a registered planner
  planners(), interval_solvers(), stabilisers(), stepping_layers(), planner_info(name),
  stabiliser_info(name), stepping_info(name), scenario(name), default_robot()

Bad input raises ValueError naming the key; a failed run raises RuntimeError. Every long call
releases the GIL while C++ works.
"""

import os as _os

from . import _paths
from . import _pedilab
from ._pedilab import Interval, interval_solvers, planners, solve, stabilisers, stepping_layers
from ._results import ConformanceReport, DriveResult, PlanResult, table as _table
from .planner import Planner, ZmpCubics, ZmpKnots

__version__ = _pedilab.version()
__commit__ = _pedilab.commit()

_here = _os.path.dirname(_os.path.abspath(__file__))
_SCENARIOS = _os.path.normpath(_os.path.join(_here, _paths.SCENARIOS))
# The default robot of every call, as `pedilab` finds its own beside its executable.
_pedilab.set_default_robot(_os.path.normpath(_os.path.join(_here, _paths.ROBOT)))


def default_robot():
    """The robot.yaml used when a call is given none (UT-mu2)."""
    return _pedilab.default_robot()


def scenario(name):
    """The path of a shipped scenario, e.g. scenario("walk-forward")."""
    path = _os.path.join(_SCENARIOS, name + ".yaml")
    if not _os.path.isfile(path):
        known = sorted(f[:-5] for f in _os.listdir(_SCENARIOS) if f.endswith(".yaml"))
        raise ValueError(f"scenario: no shipped scenario '{name}' (known: {', '.join(known)})")
    return path


def shipped_scenarios():
    """The paths of the shipped scenarios, sorted."""
    return sorted(_os.path.join(_SCENARIOS, f) for f in _os.listdir(_SCENARIOS) if f.endswith(".yaml"))


def planner_info(name):
    """A registered planner's description, traits and options (as `pedilab list --json`)."""
    for entry in _pedilab.registry()["planners"]:
        if entry["name"] == name:
            return entry
    raise ValueError(f"planner: unknown planner '{name}' (known: {', '.join(n for n, _ in planners())})")


def stabiliser_info(name):
    """A registered stabiliser's description, traits (reference, feedback) and options (as
    `pedilab list --json`)."""
    for entry in _pedilab.registry()["stabilisers"]:
        if entry["name"] == name:
            return entry
    raise ValueError(f"stabiliser: unknown stabiliser '{name}' (known: {', '.join(n for n, _ in stabilisers())})")


def stepping_info(name):
    """A registered stepping layer's description, traits (reference, feedback, moves_timing) and
    options (as `pedilab list --json`)."""
    for entry in _pedilab.registry()["stepping"]:
        if entry["name"] == name:
            return entry
    raise ValueError(f"stepping: unknown stepping layer '{name}' (known: {', '.join(n for n, _ in stepping_layers())})")


def plan(scenario, planner="bcr", dt=0.005, whole_body=False, robot=None, options=None):
    """Plans a scenario (a path, or a dict with the scenario file's structure) as `pedilab plan`
    does and returns a PlanResult: the trajectory sampled every dt as arrays, the intervals, the
    metrics and, with whole_body, the IK postures, inverse-dynamics ZMP and torques. options: the
    planner's options, {key: value}. A whole-body check whose IK fails raises RuntimeError."""
    return PlanResult(_pedilab.plan(scenario, planner, dt, whole_body, robot, options))


def drive(scenario, planner="bcr", mode="playback", pushes=(), robot=None, options=None, estimator="simulator",
          stabiliser=None, stabiliser_options=None, stepping=None, stepping_options=None, replan_every=None,
          replan_blend=0.0):
    """Drives a scenario on the simulated robot as `pedilab drive` does (mode "playback" or
    "online"; pushes: (t, fx, fy, duration) each) and returns a DriveResult. A fall is a result
    (result.fell), not an error. stabiliser: the balance stabiliser (see stabilisers()); None: the
    robot's default (robot.yaml stabiliser.kind, else "none": open loop). stabiliser_options:
    {key: value}, over robot.yaml's options when it names the same stabiliser. stepping: the
    stepping layer of an online drive (see stepping_layers()); None: "none", the commanded
    footsteps; a layer that moves them is refused in playback (ValueError). stepping_options:
    {key: value}. replan_every: online, also replan the rest of each interval every this many
    seconds (0: every control tick; None or "boundary": at the boundaries only; refused in
    playback, ValueError). replan_blend: online with a feedback stabiliser, the time constant [s]
    over which the IK target passes to a replanned plan (0: at once; refused in playback)."""
    return DriveResult(_pedilab.drive(scenario, planner, mode, pushes, robot, options, estimator, stabiliser,
                                      stabiliser_options, stepping, stepping_options, replan_every,
                                      float(replan_blend)))


def run(experiment, out, threads=0, restart=False):
    """Runs an experiment file as `pedilab run` does (writing its report into out) and returns
    results.csv (one row per point: planner, stabiliser, scenario, variation, every stage's
    columns): a pandas DataFrame when pandas is installed, else a dict of numpy arrays (numbers
    float64, text object). threads 0: the file's, or all cores. Python planners run in
    the runner's threads too, one at a time (they take the GIL in turn)."""
    import sys

    columns, said = _pedilab.run(experiment, out, threads, restart)
    if said:
        sys.stderr.write(said)
    return _table(columns)


def register_planner(name, description, factory, options=None, zmp_constraint_margin=None, reference=""):
    """Registers a planner written in Python under `name`, for plan, drive, run and check_planner.

    factory(**options) returns the planner (a pedilab.Planner: an object with plan(interval)); a
    class does. options declares the planner's options, {key: default} or {key: {"default": d,
    "lower": l, "upper": u, "unit": "m", "doc": "...", "kind": "real" | "integer" | "flag"}}, so
    that options= of plan and drive, experiment files and tuning studies can set them.
    zmp_constraint_margin: declare that the planner holds the LIPM ZMP this far inside the support
    region (the conformance checks then test it). A name registered twice raises ValueError.
    Register before plan, drive or run calls run in other threads."""
    _pedilab.register_planner(name, description, factory, options, zmp_constraint_margin, reference)


def check_planner(name, scenarios=None, robot=None):
    """Runs the conformance checks on a registered planner over the shipped scenarios (or the given
    scenario files) and returns a ConformanceReport: report.passed, report.failures; it does not
    raise on failures (report.assert_passed() does)."""
    files = shipped_scenarios() if scenarios is None else list(scenarios)
    return ConformanceReport(_pedilab.check_planner(name, files, robot))
