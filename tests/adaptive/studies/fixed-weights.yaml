# The fixed-weights side of "do weights that adapt per step beat the best fixed ones?": bcr's q1..q4
# of both axes (one weight vector per axis for every interval), 128 Latin-hypercube candidates on
# the training motions, the best and the paper's (10, 0.1, 1, 20) then on the held-out motions.
# Its twin, adaptive-options.yaml, spends the same budget on bcr-adaptive's options, with the same
# split, objective and seed.
name: fixed-weights
description: bcr's weights of both axes tuned (LHS, 128) on three motions, checked on two held out
planners: [bcr, bcr-adaptive]
scenarios:
  - ../../../experiments/scenarios/walk-forward.yaml
  - ../../../experiments/scenarios/step-variation.yaml
  - ../../../experiments/scenarios/side-step.yaml
  - ../../../experiments/scenarios/start-stop.yaml
  - ../../../experiments/scenarios/walk-long.yaml
stages: [lipm, whole-body, drive]
study:
  planner: bcr
  train: [walk-forward, step-variation, side-step]
  test: [start-stop, walk-long]
  variables:
    weights.x: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
    weights.y: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
  method: lhs
  evaluations: 128
  seed: 1
  # The default study's terms on both axes (inverse-dynamics time outside the support plus 10 x the
  # COM goal gaps), the peak torque against the rating, and a fall on the simulated robot.
  objective: {wb.time_outside_support: 1.0, lipm.x.com_goal_gap_max: 10.0, lipm.y.com_goal_gap_max: 10.0,
              wb.torque_ratio_max: 0.1, drive.fell: 1.0}
  pareto: [wb.time_outside_support, lipm.y.com_goal_gap_max]
