# The default comparison (README command (1)): every registered planner on the shipped scenarios, every stage, the paper's figures and a small weight study.
name: default
description: every planner, at its defaults and tuned, on the shipped scenarios (played back and replanned online, open loop and stabilised), with the paper's figures and a Latin-hypercube study of the lateral weights
planners:
  # Every registered planner at its registered defaults ...
  - bcr
  - qp-ldlt
  - ipopt
  - nlopt
  - ceres
  - bcr-adaptive
  - qp-box
  - nlp-ipopt
  - nlp-nlopt
  - nls-ceres
  - nlp-qp
  - preview
  - mpc
  - mpc-herdt
  - dcm
  # ... and beside them each family's tuned instance: the best of the same budget (64 Sobol
  # candidates on walk-forward, step-variation and side-step, values rounded to 4 digits). qp-box's
  # tuning kept its defaults (no candidate beat them), so it has no tuned variant. The spline family
  # was tuned on nlp-qp (its options are the same problem's for every spline planner) and retuned on
  # the driven objective experiments/tuning/spline.yaml now holds (2026-12-25; held out it is worse
  # than the defaults: docs/results.md "Tuning every family"); the other families' values are from
  # the plan-level objective the tuning files had before (git show dab9200:experiments/tuning/),
  # not yet rerun on the driven one.
  - {name: bcr-tuned, planner: bcr, options: {weights.x.q1: 56.23, weights.x.q2: 0.5623, weights.x.q3: 0.1778, weights.x.q4: 5.623,
                                               weights.y.q1: 56.23, weights.y.q2: 0.1778, weights.y.q3: 5.623, weights.y.q4: 5.623, beta: 0.7}}
  - {name: bcr-adaptive-tuned, planner: bcr-adaptive, options: {span_decades: 0.7148, candidates_each_side: 1, required_margin: 0.01219, tradeoff: 12.86, goal_slack: 0.003309}}
  - {name: nlp-ipopt-tuned, planner: nlp-ipopt, options: &spline_tuned {support_margin: 0.01594, centring: 0.001133, smoothness: 6.494e-03, single_support_share: 0.5289}}
  - {name: nlp-nlopt-tuned, planner: nlp-nlopt, options: *spline_tuned}
  - {name: nls-ceres-tuned, planner: nls-ceres, options: *spline_tuned}
  - {name: nlp-qp-tuned, planner: nlp-qp, options: *spline_tuned}
  - {name: preview-tuned, planner: preview, options: {weights.r: 2.371e-04, preview_time: 2.2, double_support_share: 0.15}}
  - {name: mpc-tuned, planner: mpc, options: {weights.jerk: 2.288e-05, horizon_steps: 14, double_support_share: 0.3312, margin: 0.002062}}
  - {name: dcm-tuned, planner: dcm, options: {double_support_share: 0.4125, switch_share: 0.2188, vrp_offset_x: 0.002188}}
scenarios:
  - scenarios/walk-forward.yaml
  - scenarios/step-variation.yaml
  - scenarios/start-stop.yaml
  - scenarios/side-step.yaml
  - scenarios/walk-long.yaml
stages: [lipm, whole-body, drive, drive-online]
# Every drive twice: open loop (joint servos tracking the plan: the paper's experiment) and with the
# DCM-tracking balance stabiliser between the plan and the whole-body IK.
stabilisers: [none, dcm-tracking]
# Every drive as a small ensemble of paired trials (trial i the same disturbance for every planner
# and stabiliser): enough to show the intervals, not to decide between close planners
# (experiments/comparison.yaml runs 48). Light pushes at any time and direction, the model and
# sensor errors of a real robot.
ensemble:
  trials: 3
  seed: 1
  push: {impulse: [0.0, 1.5], duration: 0.1, direction_deg: [0, 360], time: [0.3, 0.8]}
  perturb: {mass_scale: 0.05, servo_gain_scale: 0.1, latency: [0.0, 0.002], ft_noise: {force: 1.0, torque: 0.02},
            imu_noise: {gyro: 0.002, accelerometer: 0.02}}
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
  # What the robot did (the share of trials that did not end standing online, the task error in m)
  # beside the inverse-dynamics check; the paper's COM goal gap is a diagnostic, not an objective.
  objective: {drive_online.fall_rate: 1.0, drive_online.touchdown_error_mean: 10.0, wb.zmp_violation_integral: 0.1}
  pareto: [wb.zmp_violation_integral, drive_online.touchdown_error_mean]
