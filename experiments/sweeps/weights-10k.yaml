# A 10^4-point weight sweep at the lipm stage (the runner's throughput figure in docs/commands.md):
# bcr on the forward walk, the lateral weights by Latin hypercube, no figures.
name: weights-10k
description: 10^4 Latin-hypercube samples of the lateral weights, bcr on the forward walk, lipm stage only
planners: [bcr]
scenarios: [../scenarios/walk-forward.yaml]
stages: [lipm]
study:
  planner: bcr
  scenario: walk-forward
  axis: y
  method: lhs
  bounds: {q1: [1, 100], q2: [0.01, 1], q3: [0.1, 10], q4: [1, 100]}
  count: 10000
  seed: 1
  objective: {lipm.zmp_violation_integral: 1.0, lipm.y.com_goal_gap_max: 10.0}
  pareto: [lipm.zmp_violation_integral, lipm.y.com_goal_gap_max]
