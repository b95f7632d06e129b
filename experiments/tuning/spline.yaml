# The spline-ZMP family, tuned on nlp-qp: the dense-QP solver of the problem nlp-ipopt, nlp-nlopt and nls-ceres solve (the same optimum, 1e-7 m apart), so its tuned options are theirs.
# The same budget for every family (experiments/tuning/*.yaml): 64 Sobol candidates of the family's
# own options (plus the reference: its defaults, or the paper's weights), each evaluated on the same
# three training motions, the same objective (the inverse-dynamics ZMP's integrated violation in
# mm s, plus 10 x the COM goal gap in m, plus 10 per fall when the motion is played back on the
# simulated robot), then the best, the reference and the Pareto front on the two held-out motions.
name: tuning-spline
description: "spline ZMP (nlp-qp): margin, centring, smoothness and the single-support share, tuned on three motions, checked on two held out"
planners: [nlp-qp]
scenarios:
  - ../scenarios/walk-forward.yaml
  - ../scenarios/step-variation.yaml
  - ../scenarios/side-step.yaml
  - ../scenarios/start-stop.yaml
  - ../scenarios/walk-long.yaml
stages: [lipm, whole-body, drive]
study:
  planner: nlp-qp
  train: [walk-forward, step-variation, side-step]
  test: [start-stop, walk-long]
  variables:
    support_margin: {bounds: [0.0, 0.02]}
    centring: {bounds: [0.001, 3.0], scale: log}
    smoothness: {bounds: [1.0e-6, 1.0e-2], scale: log}
    single_support_share: {bounds: [0.25, 0.6]}
  method: sobol
  evaluations: 64
  seed: 1
  objective: {wb.zmp_violation_integral: 1.0, lipm.com_goal_gap_max: 10.0, drive.fell: 10.0}
  pareto: [wb.zmp_violation_integral, lipm.com_goal_gap_max]
