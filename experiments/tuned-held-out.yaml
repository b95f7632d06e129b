# Each family's tuned instance against its defaults on the two motions its tuning held out
# (start-stop, walk-long: experiments/tuning/<family>.yaml's test scenarios), under disturbances the
# tuner never drew: experiments/comparison.yaml's ensemble (seed 7; the tuning drew seed 1), so
# these drives are exactly that run's rows of the two motions. The report's "Each variant against
# its defaults" table tests each pair (exact McNemar on the same trials, Holm over the six).
# qp-box has no tuned instance (its tuning kept the defaults); nlp-qp stands for the four spline
# solvers (the same problem, the same options). docs/results.md "Tuning every family" states the
# outcome and the measured time.
name: tuned-held-out
description: "each family's tuned instance against its defaults on the motions its tuning held out, 48 paired trials per drive under fresh disturbances"
planners:
  - bcr
  - bcr-adaptive
  - nlp-qp
  - preview
  - mpc
  - dcm
  # As in default.yaml and comparison.yaml.
  - {name: bcr-tuned, planner: bcr, options: {weights.x.q1: 9.306, weights.x.q2: 0.4532, weights.x.q3: 1.075, weights.x.q4: 2.943,
                                               weights.y.q1: 80.58, weights.y.q2: 0.9306, weights.y.q3: 0.9306, weights.y.q4: 1.655, beta: 0.6375}}
  - {name: bcr-adaptive-tuned, planner: bcr-adaptive, options: {span_decades: 0.3594, candidates_each_side: 4, required_margin: 0.01125, tradeoff: 0.866, goal_slack: 0.004743}}
  - {name: nlp-qp-tuned, planner: nlp-qp, options: {support_margin: 0.01594, centring: 0.001133, smoothness: 6.494e-03, single_support_share: 0.5289}}
  - {name: preview-tuned, planner: preview, options: {weights.r: 1.486e-07, preview_time: 0.925, double_support_share: 0.2063}}
  - {name: mpc-tuned, planner: mpc, options: {weights.jerk: 3.278e-05, horizon_steps: 10, double_support_share: 0.2687, margin: 0.006188}}
  - {name: dcm-tuned, planner: dcm, options: {double_support_share: 0.3125, switch_share: 0.3688, vrp_offset_x: -0.005313}}
scenarios:
  - scenarios/start-stop.yaml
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
