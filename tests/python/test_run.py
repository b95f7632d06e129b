"""pedilab.run: the runner's results.csv as a table, equal to `pedilab run`'s (with the stabiliser
column of a driven experiment); Python planners in the runner's worker threads (the GIL taken in
turn, no deadlock)."""

import subprocess
import sys
import textwrap

import numpy as np
import pytest

import pedilab
from conftest import read_csv


def experiment(folder, planners, stages="[lipm]", scenarios=("walk-forward", "side-step")):
    path = folder / "experiment.yaml"
    path.write_text(textwrap.dedent(f"""\
        name: python-test
        planners: [{', '.join(planners)}]
        scenarios: [{', '.join(pedilab.scenario(s) for s in scenarios)}]
        stages: {stages}
        variations:
          T: [0.5, 0.6]
        """))
    return path


def test_run_equals_the_cli(cli, tmp_path):
    exp = experiment(tmp_path, ["bcr", "dcm"], stages="[lipm, whole-body]")
    table = pedilab.run(exp, tmp_path / "module", threads=2)
    cli(["run", str(exp), "--out", str(tmp_path / "cli"), "--threads", "2"])
    csv = read_csv(tmp_path / "cli" / "results.csv")
    assert list(table.columns) == list(csv)
    assert len(table) == 8  # 2 planners x 2 scenarios x 2 values of T
    for column in csv:
        if column.endswith("_us"):
            continue  # timings
        ours = np.asarray(table[column])
        if ours.dtype == object:
            assert list(ours) == list(csv[column]), column
        else:
            assert np.array_equal(ours, csv[column], equal_nan=True), column
    assert (tmp_path / "module" / "report.html").is_file()


def test_numbers_are_float64_and_text_objects(tmp_path):
    columns, _ = pedilab._pedilab.run(experiment(tmp_path, ["bcr"]), tmp_path / "out", 1, False)
    assert columns["lipm.com_goal_gap_max"].dtype == np.float64
    assert columns["planner"].dtype == object and set(columns["planner"]) == {"bcr"}


def test_a_python_planner_runs_in_the_worker_threads(tmp_path, sampled_bcr):
    table = pedilab.run(experiment(tmp_path, ["bcr", sampled_bcr], stages="[lipm, whole-body]"), tmp_path / "out",
                        threads=2)
    ramp = table[table["planner"] == sampled_bcr]
    assert len(ramp) == 4 and (ramp["lipm.unsolved_intervals"] == 0).all()
    assert (ramp["family"] == "external").all()
    # Its plans are bcr's to within the sampling of the exponential ZMP.
    bcr = table[table["planner"] == "bcr"]
    assert np.allclose(ramp["lipm.com_goal_gap_max"].to_numpy(), bcr["lipm.com_goal_gap_max"].to_numpy(), atol=2e-4)
    assert (ramp["wb.ik_failures"] == 0).all()


DEADLOCK_PROBE = """
import threading, numpy as np, pedilab
class Ramp(pedilab.Planner):
    def plan(self, interval):
        return np.array([interval.dxZ0, interval.dxZT])
pedilab.register_planner("probe", "probe", Ramp)
exp = {experiment!r}
# A Python thread planning while the runner's two workers call the same Python planner.
done = []
def plan_meanwhile():
    for _ in range(5):
        pedilab.plan(pedilab.scenario("walk-forward"), "probe")
    done.append(True)
other = threading.Thread(target=plan_meanwhile)
other.start()
table = pedilab.run(exp, {out!r}, threads=2)
other.join()
print(len(table["planner"]), len(done))
"""


def test_no_deadlock_between_the_runners_threads_and_python_threads(tmp_path):
    exp = experiment(tmp_path, ["probe", "bcr"], scenarios=("walk-forward", "side-step", "start-stop"))
    code = DEADLOCK_PROBE.format(experiment=str(exp), out=str(tmp_path / "out"))
    result = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, timeout=120)
    assert result.returncode == 0, result.stderr
    assert result.stdout.split() == ["12", "1"]


def test_the_stabilisers_are_a_factor_of_the_driven_points(cli, tmp_path):
    exp = tmp_path / "stabilisers.yaml"
    exp.write_text(textwrap.dedent(f"""\
        name: python-stabilisers
        planners: [bcr]
        scenarios: [{pedilab.scenario("walk-forward")}]
        stages: [lipm, drive]
        stabilisers: [none, {{name: dcm-3, stabiliser: dcm-tracking, options: {{dcm_gain: 3}}}}]
        """))
    table = pedilab.run(exp, tmp_path / "module", threads=2)
    assert list(table["stabiliser"]) == ["none", "dcm-3"]
    assert list(table["stabiliser_options"]) == ["", "dcm_gain=3"]
    cli(["run", str(exp), "--out", str(tmp_path / "cli"), "--threads", "2"])
    csv = read_csv(tmp_path / "cli" / "results.csv")
    for column in csv:
        if column.endswith("_us"):
            continue
        ours = np.asarray(table[column])
        if ours.dtype == object:
            assert list(ours) == list(csv[column]), column
        else:
            assert np.array_equal(ours, csv[column], equal_nan=True), column


def test_bad_experiments_raise_value_error(tmp_path):
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: bad\nplanners: [nope]\nscenarios: [x.yaml]\nstages: [lipm]\n")
    with pytest.raises(ValueError, match="nope|x.yaml"):
        pedilab.run(bad, tmp_path / "out")
    with pytest.raises(ValueError, match="no-such.yaml"):
        pedilab.run(tmp_path / "no-such.yaml", tmp_path / "out")
