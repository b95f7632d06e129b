#!/usr/bin/env python3
"""The Python capture-point stepper against bcr, by pedilab.run: both planners on the shipped
walks through the LIPM stage, the whole-body check and (not with --brief) the simulated drive,
played back and replanned online; the runner's report in OUT and a summary table here.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/compare_planners.py --out results/cp-vs-bcr [--brief]
"""

import argparse
import os
import sys
import tempfile
import time

import pedilab
from capture_point_stepper import register

COLUMNS = [  # (results.csv column, label, scale)
    ("lipm.com_goal_gap_max", "COM goal gap max [mm]", 1e3),
    ("lipm.zmp_margin_min", "least LIPM ZMP margin [mm]", 1e3),
    ("wb.zmp_violation_integral", "ID ZMP violation [mm s]", 1.0),
    ("wb.zmp_error_rms", "ID ZMP error RMS [mm]", 1e3),
    ("wb.torque_ratio_max", "peak torque / joint limit", 1.0),
    ("drive.unfinished", "drive: fell or stopped", 1.0),
    ("drive_online.unfinished", "online: fell or stopped", 1.0),
]


def experiment_file(folder, planner, brief):
    scenarios = ["walk-forward", "side-step"] if brief else ["walk-forward", "side-step", "start-stop", "step-variation", "walk-long"]
    stages = "[lipm, whole-body]" if brief else "[lipm, whole-body, drive, drive-online]"
    path = os.path.join(folder, "cp-vs-bcr.yaml")
    with open(path, "w") as f:
        f.write("name: cp-vs-bcr\n")
        f.write("description: the Python capture-point stepper against the paper's planner\n")
        f.write(f"planners: [bcr, {planner}]\n")
        f.write("scenarios:\n" + "".join(f"  - {pedilab.scenario(s)}\n" for s in scenarios))
        f.write(f"stages: {stages}\n")
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="results/cp-vs-bcr", help="the run's folder (report.html, results.csv)")
    parser.add_argument("--threads", type=int, default=2)
    parser.add_argument("--brief", action="store_true", help="two scenarios, no drive (CI)")
    args = parser.parse_args()

    planner = register()
    pedilab.check_planner(planner).assert_passed()  # the contract first
    start = time.perf_counter()
    with tempfile.TemporaryDirectory() as folder:
        results = pedilab.run(experiment_file(folder, planner, args.brief), args.out, threads=args.threads, restart=True)
    elapsed = time.perf_counter() - start

    # A DataFrame with pandas, a dict of arrays without: the same indexing works on both.
    masks = {name: results["planner"] == name for name in ("bcr", planner)}
    print(f"{'':28}" + "".join(f"{name:>16}" for name in masks))
    for column, label, scale in COLUMNS:
        if column in results:
            print(f"{label:28}" + "".join(f"{scale * results[column][m].mean():16.4g}" for m in masks.values()))
    points = len(results["planner"])
    print(f"(means over {int(sum(masks['bcr']))} scenarios; {points} points in {elapsed:.1f} s; report: {args.out}/report.html)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
