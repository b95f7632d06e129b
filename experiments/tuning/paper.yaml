# The paper's family (bcr): the relaxation weights q1..q4 of both axes and beta.
# The same budget for every family (experiments/tuning/*.yaml): 64 Sobol candidates of the family's
# own options (plus the reference: its defaults, or the paper's weights), each evaluated on the same
# three training motions, the same objective (the inverse-dynamics ZMP's integrated violation in
# mm s, plus 10 x the COM goal gap in m, plus 10 per fall when the motion is played back on the
# simulated robot), then the best, the reference and the Pareto front on the two held-out motions.
name: tuning-paper
description: "bcr: q1..q4 per axis and beta, tuned on three motions, checked on two held out"
planners: [bcr]
scenarios:
  - ../scenarios/walk-forward.yaml
  - ../scenarios/step-variation.yaml
  - ../scenarios/side-step.yaml
  - ../scenarios/start-stop.yaml
  - ../scenarios/walk-long.yaml
stages: [lipm, whole-body, drive]
study:
  planner: bcr
  train: [walk-forward, step-variation, side-step]
  test: [start-stop, walk-long]
  variables:
    weights.x: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
    weights.y: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
    beta: {bounds: [0.4, 1.2], scale: linear}
  method: sobol
  evaluations: 64
  seed: 1
  objective: {wb.zmp_violation_integral: 1.0, lipm.com_goal_gap_max: 10.0, drive.fell: 10.0}
  pareto: [wb.zmp_violation_integral, lipm.com_goal_gap_max]
