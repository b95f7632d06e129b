# Do weights found by pedilab beat the paper's (10, 0.1, 1, 20) on motions the tuner never saw?
# bcr's q1..q4 of both axes (one weight vector per axis for every interval), 160 Sobol candidates
# evaluated on three training motions; the best, the paper's weights and the Pareto front are then
# evaluated on the two held-out motions (start-stop, walk-long), never seen during the search.
# Objective: the inverse-dynamics ZMP's integrated support violation [mm s] + 10 x the COM goal
# gap [m] + 10 per fall on the simulated robot, averaged over the scenarios of each set.
# docs/results.md states the outcome against the research goal and the measured time of this run.
name: weights-heldout
description: "bcr's weights of both axes tuned on three motions, reported on two held out"
planners: [bcr]
scenarios:
  - scenarios/walk-forward.yaml
  - scenarios/step-variation.yaml
  - scenarios/side-step.yaml
  - scenarios/start-stop.yaml
  - scenarios/walk-long.yaml
stages: [lipm, whole-body, drive]
study:
  planner: bcr
  train: [walk-forward, step-variation, side-step]
  test: [start-stop, walk-long]
  variables:
    weights.x: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
    weights.y: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
  method: sobol
  evaluations: 160
  seed: 3
  objective: {wb.zmp_violation_integral: 1.0, lipm.com_goal_gap_max: 10.0, drive.fell: 10.0}
  pareto: [wb.zmp_violation_integral, lipm.com_goal_gap_max]
