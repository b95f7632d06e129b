# The default comparison (README command (1)): every registered planner on the shipped scenarios, every stage, the paper's figures and a small weight study.
name: default
description: every planner on the shipped scenarios, with the paper's figures and a Latin-hypercube study of the lateral weights
planners: all
scenarios:
  - scenarios/walk-forward.yaml
  - scenarios/step-variation.yaml
  - scenarios/start-stop.yaml
  - scenarios/side-step.yaml
  - scenarios/walk-long.yaml
stages: [lipm, whole-body, drive]
dt: 0.005
figures:
  fig6: {planner: bcr, scenario: walk-forward}
  fig7: {planner: bcr, scenario: walk-forward}
  fig10: {planner: bcr, scenario: walk-forward, T: [0.6, 0.7, 0.8, 0.9]}
  fig12: {planner: bcr, scenario: step-variation}
  fig14: {planner: bcr, scenario: walk-forward}
  fig15: {planner: bcr, scenario: step-variation}
  fig16: {planner: bcr, scenario: walk-forward, beta: [0.5, 0.6, 0.7, 0.8, 0.9, 1.0, 1.1, 1.2, 1.3, 1.4, 1.5]}
study:
  planner: bcr
  scenario: walk-forward
  axis: y
  method: lhs
  bounds: {q1: [1, 100], q2: [0.01, 1], q3: [0.1, 10], q4: [1, 100]}
  count: 64
  seed: 1
  objective: {wb.zmp_violation_integral: 1.0, lipm.y.com_goal_gap_max: 10.0}
  pareto: [wb.zmp_violation_integral, lipm.y.com_goal_gap_max]
