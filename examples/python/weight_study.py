#!/usr/bin/env python3
"""A weight study in a few lines of Python: bcr's lateral relaxation weights q1..q4 tuned by
scipy.optimize (Nelder-Mead in log space) on the forward walk, each candidate planned by
pedilab.plan with the whole-body check (IK and inverse dynamics of every 2.5 ms sample), against
the objective of the default experiment's study: the inverse-dynamics ZMP's integrated violation
of the support region [mm s] + 10 x the COM goal gap [m]. Plots (matplotlib) the search and the
inverse-dynamics ZMP of the paper's weights and of the best ones into OUT.

    PYTHONPATH=build/python /usr/bin/python3 examples/python/weight_study.py --out results/weight-study [--brief]
"""

import argparse
import os
import sys
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt
import numpy as np
from scipy.optimize import minimize

import pedilab

PAPER = np.array([10.0, 0.1, 1.0, 20.0])  # the paper's weights (the scenario's)


def options_for(q):
    return {f"weights.y.q{i + 1}": float(v) for i, v in enumerate(q)}


def evaluate(scenario, q):
    """The objective of one weight set, and its plan (None if the IK cannot follow it)."""
    try:
        result = pedilab.plan(scenario, "bcr", whole_body=True, options=options_for(q))
    except RuntimeError:  # a posture out of reach: the worst candidate
        return 1e3, None
    m = result.metrics
    return m["whole_body"]["zmp_violation_integral"] + 10.0 * m["com_goal_gap_max"], result


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="results/weight-study")
    parser.add_argument("--scenario", default="walk-forward")
    parser.add_argument("--evaluations", type=int, default=150)
    parser.add_argument("--brief", action="store_true", help="8 evaluations (CI)")
    args = parser.parse_args()
    evaluations = 8 if args.brief else args.evaluations
    scenario = pedilab.scenario(args.scenario)
    os.makedirs(args.out, exist_ok=True)

    start = time.perf_counter()
    history = []

    def objective(log_q):
        value, _ = evaluate(scenario, np.exp(log_q))
        history.append(value)
        return value

    found = minimize(objective, np.log(PAPER), method="Nelder-Mead",
                     options={"maxfev": evaluations, "xatol": 1e-3, "fatol": 1e-6})
    best_q = np.exp(found.x)
    elapsed = time.perf_counter() - start

    paper_value, paper = evaluate(scenario, PAPER)
    best_value, best = evaluate(scenario, best_q)
    print(f"{len(history)} evaluations in {elapsed:.1f} s ({1e3 * elapsed / len(history):.0f} ms each)")
    for label, q, value, r in (("paper", PAPER, paper_value, paper), ("best", best_q, best_value, best)):
        wb = r.metrics["whole_body"]
        print(f"{label:6} q = ({', '.join(f'{v:.4g}' for v in q)}): objective {value:.4f}, "
              f"ID ZMP violation {wb['zmp_violation_integral']:.4f} mm s, "
              f"COM goal gap {1e3 * r.metrics['com_goal_gap_max']:.2f} mm")

    fig, (search, zmp) = plt.subplots(2, 1, figsize=(8, 7))
    search.plot(history, ".", label="candidate")
    search.plot(np.minimum.accumulate(history), "-", label="best so far")
    search.set(xlabel="evaluation", ylabel="objective", yscale="log", title="Nelder-Mead over log q (lateral weights)")
    search.legend()
    for label, r in (("paper's weights", paper), ("best weights", best)):
        zmp.plot(r.whole_body_t, 1e3 * r.dynamics_zmp[:, 1], label=f"inverse-dynamics ZMP y, {label}")
    zmp.plot(best.t, 1e3 * best.zmp[:, 1], "k--", lw=0.8, label="planned ZMP y (best)")
    zmp.set(xlabel="t [s]", ylabel="y [mm]", title=args.scenario)
    zmp.legend(fontsize="small")
    fig.tight_layout()
    figure = os.path.join(args.out, "weight_study.png")
    fig.savefig(figure, dpi=110)
    print(f"figure: {figure}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
