# The 10^4-point weight sweep of weights-10k.yaml with the whole-body stage too (IK and inverse
# dynamics of every point): the runner's whole-body throughput figure in docs/commands.md.
name: weights-10k-whole-body
description: 10^4 Latin-hypercube samples of the lateral weights, bcr on the forward walk, lipm and whole-body stages
planners: [bcr]
scenarios: [../scenarios/walk-forward.yaml]
stages: [lipm, whole-body]
study:
  planner: bcr
  scenario: walk-forward
  axis: y
  method: lhs
  bounds: {q1: [1, 100], q2: [0.01, 1], q3: [0.1, 10], q4: [1, 100]}
  count: 10000
  seed: 1
  objective: {wb.zmp_violation_integral: 1.0, lipm.y.com_goal_gap_max: 10.0}
  pareto: [wb.zmp_violation_integral, lipm.y.com_goal_gap_max]
