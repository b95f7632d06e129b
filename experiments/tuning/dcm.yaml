# The DCM family (Englsberger et al. 2015): the double-support share, the virtual VRP switch and the VRP offset.
# The same budget for every family (experiments/tuning/*.yaml): 64 Sobol candidates of the family's
# own options (plus the reference: its defaults, or the paper's weights), each evaluated on the same
# three training motions, the same objective (the inverse-dynamics ZMP's integrated violation in
# mm s, plus 10 x the COM goal gap in m, plus 10 per fall when the motion is played back on the
# simulated robot), then the best, the reference and the Pareto front on the two held-out motions.
name: tuning-dcm
description: "dcm: double-support share, VRP switch and offset, tuned on three motions, checked on two held out"
planners: [dcm]
scenarios:
  - ../scenarios/walk-forward.yaml
  - ../scenarios/step-variation.yaml
  - ../scenarios/side-step.yaml
  - ../scenarios/start-stop.yaml
  - ../scenarios/walk-long.yaml
stages: [lipm, whole-body, drive]
study:
  planner: dcm
  train: [walk-forward, step-variation, side-step]
  test: [start-stop, walk-long]
  variables:
    double_support_share: {bounds: [0.2, 0.6]}
    switch_share: {bounds: [0.2, 0.8]}
    vrp_offset_x: {bounds: [-0.01, 0.02]}
  method: sobol
  evaluations: 64
  seed: 1
  objective: {wb.zmp_violation_integral: 1.0, lipm.com_goal_gap_max: 10.0, drive.fell: 10.0}
  pareto: [wb.zmp_violation_integral, lipm.com_goal_gap_max]
