# The driven comparison (README "The comparison", "Which planner keeps the robot up?"): every planner
# but the cross-check solvers, at its defaults and tuned, on the shipped scenarios, every drive as 48
# paired trials under light pushes and a real robot's model and sensor errors, with the default
# stabiliser. Measured on 2 cores: see README.
name: comparison
description: every planner family at its defaults and tuned, driven on the shipped scenarios as 48 paired trials each (pushes up to 2.5 N s, model and sensor errors), played back and replanned online with the dcm-tracking stabiliser
planners:
  - bcr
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
  # Each family's tuned instance, as in default.yaml (every family tuned on the driven objective,
  # experiments/tuning/, 2026-12-25).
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
stabilisers: [dcm-tracking]
ensemble:
  trials: 48
  seed: 7
  push: {impulse: [0.0, 2.5], duration: 0.1, direction_deg: [0, 360], time: [0.3, 0.8]}
  perturb: {mass_scale: 0.05, servo_gain_scale: 0.1, latency: [0.0, 0.002], ft_noise: {force: 1.0, torque: 0.02},
            imu_noise: {gyro: 0.002, accelerometer: 0.02}}
dt: 0.005
