# The adaptive side of "do weights that adapt per step beat the best fixed ones?": bcr-adaptive's
# options (centred on each scenario's own weights, as the command gives them), 128 Latin-hypercube
# candidates on the training motions, the best and the defaults then on the held-out motions. The
# same budget, split, objective and seed as its twin, fixed-weights.yaml.
name: adaptive-options
description: bcr-adaptive's options tuned (LHS, 128) on three motions, checked on two held out
planners: [bcr, bcr-adaptive]
scenarios:
  - ../../../experiments/scenarios/walk-forward.yaml
  - ../../../experiments/scenarios/step-variation.yaml
  - ../../../experiments/scenarios/side-step.yaml
  - ../../../experiments/scenarios/start-stop.yaml
  - ../../../experiments/scenarios/walk-long.yaml
stages: [lipm, whole-body, drive]
study:
  planner: bcr-adaptive
  train: [walk-forward, step-variation, side-step]
  test: [start-stop, walk-long]
  variables:
    span_decades: {bounds: [0.25, 2.0]}
    candidates_each_side: {bounds: [1, 4]}
    required_margin: {bounds: [0.0, 0.02]}
    tradeoff: {bounds: [0.1, 100]}
    goal_slack: {bounds: [0.0002, 0.02], scale: log}
  method: lhs
  evaluations: 128
  seed: 1
  objective: {wb.time_outside_support: 1.0, lipm.x.com_goal_gap_max: 10.0, lipm.y.com_goal_gap_max: 10.0,
              wb.torque_ratio_max: 0.1, drive.fell: 1.0}
  pareto: [wb.time_outside_support, lipm.y.com_goal_gap_max]
