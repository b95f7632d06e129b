# The adaptive family (bcr-adaptive): its options around each scenario's own weights.
# The same budget for every family (experiments/tuning/*.yaml): 64 Sobol candidates of the family's
# own options (plus the reference: its defaults, or the paper's weights), each evaluated on the same
# three training motions, the same objective (the inverse-dynamics ZMP's integrated violation in
# mm s, plus 10 x the COM goal gap in m, plus 10 per fall when the motion is played back on the
# simulated robot), then the best, the reference and the Pareto front on the two held-out motions.
name: tuning-adaptive
description: "bcr-adaptive: the weight family and the trade-off, tuned on three motions, checked on two held out"
planners: [bcr-adaptive]
scenarios:
  - ../scenarios/walk-forward.yaml
  - ../scenarios/step-variation.yaml
  - ../scenarios/side-step.yaml
  - ../scenarios/start-stop.yaml
  - ../scenarios/walk-long.yaml
stages: [lipm, whole-body, drive]
study:
  planner: bcr-adaptive
  train: [walk-forward, step-variation, side-step]
  test: [start-stop, walk-long]
  variables:
    span_decades: {bounds: [0.25, 2.0]}
    candidates_each_side: {bounds: [1, 4]}
    required_margin: {bounds: [0.0, 0.02]}
    tradeoff: {bounds: [0.1, 100], scale: log}
    goal_slack: {bounds: [0.0002, 0.02], scale: log}
  method: sobol
  evaluations: 64
  seed: 1
  objective: {wb.zmp_violation_integral: 1.0, lipm.com_goal_gap_max: 10.0, drive.fell: 10.0}
  pareto: [wb.zmp_violation_integral, lipm.com_goal_gap_max]
