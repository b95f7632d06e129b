# The spline family retuned on the driven objective (experiments/tuning/spline.yaml, 2026-12-25)
# against its plan-level tuning (the options it replaced) and its defaults, driven on
# experiments/comparison.yaml's scenarios and 48 paired trials (the same seed and distribution, so
# trial i is the same draw as there and these rows are those a full comparison run gives). nlp-qp
# stands for the four spline solvers (the same problem, the same plans to 1e-9).
# docs/results.md ("Tuning every family") states the outcome and the measured time of this run.
name: spline-retuned
description: "the spline family at its defaults, tuned on the plan-level objective and retuned on the driven one, 48 paired trials per drive"
planners:
  - nlp-qp
  - {name: nlp-qp-plan-tuned, planner: nlp-qp, options: {support_margin: 0.002812, centring: 0.0293, smoothness: 8.660e-06, single_support_share: 0.3648}}
  - {name: nlp-qp-tuned, planner: nlp-qp, options: {support_margin: 0.01594, centring: 0.001133, smoothness: 6.494e-03, single_support_share: 0.5289}}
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
