# The spline-ZMP family, tuned on nlp-qp: the dense-QP solver of the problem nlp-ipopt, nlp-nlopt and nls-ceres solve (the same optimum, 1e-7 m apart), so its tuned options are theirs.
# The same budget for every family (experiments/tuning/*.yaml): 64 Sobol candidates of the family's
# own options (plus the reference: its defaults, or the paper's weights), each evaluated on the same
# three training motions, the same objective, on what the robot does: each candidate's motions
# driven online with the default stabiliser as an ensemble of 8 paired trials (pushes up to 3 N s,
# model and sensor errors: weights-heldout.yaml's distribution; under default.yaml's lighter pushes
# and 4 trials 159 of the spline study's 195 search rows had no fall, too few to rank candidates):
# the share of trials that did not end standing, plus 10 x the mean touchdown error against the commanded footholds in m, plus 0.1 x the
# inverse-dynamics ZMP's integrated violation in mm s (default.yaml's study objective; the paper's
# COM goal gap is no objective: most families do not aim at it), then the best, the reference and
# the Pareto front on the two held-out motions.
name: tuning-spline
description: "spline ZMP (nlp-qp): margin, centring, smoothness and the single-support share, tuned on three motions, checked on two held out"
planners: [nlp-qp]
scenarios:
  - ../scenarios/walk-forward.yaml
  - ../scenarios/step-variation.yaml
  - ../scenarios/side-step.yaml
  - ../scenarios/start-stop.yaml
  - ../scenarios/walk-long.yaml
stages: [lipm, whole-body, drive-online]
stabilisers: [dcm-tracking]
ensemble:
  trials: 8
  seed: 1
  push: {impulse: [0.0, 3.0], duration: 0.1, direction_deg: [0, 360], time: [0.3, 0.8]}
  perturb: {mass_scale: 0.05, servo_gain_scale: 0.1, latency: [0.0, 0.002], ft_noise: {force: 1.0, torque: 0.02},
            imu_noise: {gyro: 0.002, accelerometer: 0.02}}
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
  objective: {drive_online.fall_rate: 1.0, drive_online.touchdown_error_mean: 10.0, wb.zmp_violation_integral: 0.1}
  pareto: [wb.zmp_violation_integral, drive_online.touchdown_error_mean]
