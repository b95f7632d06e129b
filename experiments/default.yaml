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
  # ... and beside them each family's tuned instance: the tuner's choice from the same budget (64
  # Sobol candidates on walk-forward, step-variation and side-step, each driven online as 8 paired
  # pushed trials; experiments/tuning/<family>.yaml, rerun on 2026-12-25; values rounded to 4
  # digits). qp-box's tuning kept its defaults (no candidate beat them), so it has no tuned variant.
  # The spline family was tuned on nlp-qp (its options are the same problem's for every spline
  # planner). Held out, some tuned instances are worse than their defaults (docs/results.md
  # "Tuning every family"); they are shipped as chosen, so the comparison shows what tuning did.
  - {name: bcr-tuned, planner: bcr, options: {weights.x.q1: 9.306, weights.x.q2: 0.4532, weights.x.q3: 1.075, weights.x.q4: 2.943,
                                               weights.y.q1: 80.58, weights.y.q2: 0.9306, weights.y.q3: 0.9306, weights.y.q4: 1.655, beta: 0.6375}}
  - {name: bcr-adaptive-tuned, planner: bcr-adaptive, options: {span_decades: 0.3594, candidates_each_side: 4, required_margin: 0.01125, tradeoff: 0.866, goal_slack: 0.004743}}
  - {name: nlp-ipopt-tuned, planner: nlp-ipopt, options: &spline_tuned {support_margin: 0.01594, centring: 0.001133, smoothness: 6.494e-03, single_support_share: 0.5289}}
  - {name: nlp-nlopt-tuned, planner: nlp-nlopt, options: *spline_tuned}
  - {name: nls-ceres-tuned, planner: nls-ceres, options: *spline_tuned}
  - {name: nlp-qp-tuned, planner: nlp-qp, options: *spline_tuned}
  - {name: preview-tuned, planner: preview, options: {weights.r: 1.486e-07, preview_time: 0.925, double_support_share: 0.2063}}
  - {name: mpc-tuned, planner: mpc, options: {weights.jerk: 3.278e-05, horizon_steps: 10, double_support_share: 0.2687, margin: 0.006188}}
  - {name: dcm-tuned, planner: dcm, options: {double_support_share: 0.3125, switch_share: 0.3688, vrp_offset_x: -0.005313}}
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
