# The study throughput figure in docs/commands.md: 1000 Sobol evaluations of bcr's weights (both axes)
# over four training motions at the whole-body stage (IK and inverse dynamics of every sample),
# 4000 points; the best and the paper's weights then on the held-out walk-long.
name: study-1000-whole-body
description: 1000 evaluations x 4 training motions, bcr's weights of both axes, lipm and whole-body stages
planners: [bcr]
scenarios:
  - ../scenarios/walk-forward.yaml
  - ../scenarios/step-variation.yaml
  - ../scenarios/side-step.yaml
  - ../scenarios/start-stop.yaml
  - ../scenarios/walk-long.yaml
stages: [lipm, whole-body]
study:
  planner: bcr
  train: [walk-forward, step-variation, side-step, start-stop]
  test: [walk-long]
  variables:
    weights.x: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
    weights.y: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
  method: sobol
  evaluations: 1000
  seed: 5
  objective: {wb.zmp_violation_integral: 1.0, lipm.com_goal_gap_max: 10.0}
  pareto: [wb.zmp_violation_integral, lipm.com_goal_gap_max]
