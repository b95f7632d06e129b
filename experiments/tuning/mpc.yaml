# The MPC family (Wieber 2006, Herdt et al. 2010): the jerk weight (the ZMP weight fixed at 1), the horizon, the double-support share and the margin.
# The same budget for every family (experiments/tuning/*.yaml): 64 Sobol candidates of the family's
# own options (plus the reference: its defaults, or the paper's weights), each evaluated on the same
# three training motions, the same objective (the inverse-dynamics ZMP's integrated violation in
# mm s, plus 10 x the COM goal gap in m, plus 10 per fall when the motion is played back on the
# simulated robot), then the best, the reference and the Pareto front on the two held-out motions.
name: tuning-mpc
description: "mpc: jerk weight, horizon, double-support share and margin, tuned on three motions, checked on two held out"
planners: [mpc]
scenarios:
  - ../scenarios/walk-forward.yaml
  - ../scenarios/step-variation.yaml
  - ../scenarios/side-step.yaml
  - ../scenarios/start-stop.yaml
  - ../scenarios/walk-long.yaml
stages: [lipm, whole-body, drive]
study:
  planner: mpc
  train: [walk-forward, step-variation, side-step]
  test: [start-stop, walk-long]
  variables:
    weights.jerk: {bounds: [1.0e-8, 1.0e-3], scale: log}
    horizon_steps: {bounds: [8, 24]}
    double_support_share: {bounds: [0.2, 0.6]}
    margin: {bounds: [0.0, 0.012]}
  method: sobol
  evaluations: 64
  seed: 1
  objective: {wb.zmp_violation_integral: 1.0, lipm.com_goal_gap_max: 10.0, drive.fell: 10.0}
  pareto: [wb.zmp_violation_integral, lipm.com_goal_gap_max]
