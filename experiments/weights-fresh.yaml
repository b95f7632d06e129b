# The held-out study's answer checked on what neither its search nor its cross-validation saw:
# ten new generated motions (another seed) and 16 new trial draws (another ensemble seed: in the
# study every motion met the same 8 draws, so its folds hold motions out, not disturbances). bcr
# with the paper's weights, with the weights every fold of experiments/weights-heldout.yaml chose
# (s4 there), and bcr-adaptive, each driven online with the default stabiliser; the report's
# driven table tests the pairs (exact McNemar on the paired trials, Holm over the three pairs).
# docs/results.md states the outcome and the measured time of this run.
name: weights-fresh
description: "the cross-validated weights against the paper's and bcr-adaptive on new motions and new trial draws"
planners:
  - bcr
  - {name: bcr-cv, planner: bcr, options: {weights.x.q1: 1.778, weights.x.q2: 0.1778, weights.x.q3: 0.5623, weights.x.q4: 1.778,
                                           weights.y.q1: 1.778, weights.y.q2: 0.05623, weights.y.q3: 1.778, weights.y.q4: 17.78}}
  - bcr-adaptive
scenarios:
  - generate: {count: 10, seed: 6, steps: [4, 8], step_length: [0.0, 0.06], step_width: [0.09, 0.11],
               T: [0.5, 0.8], turn_deg: [-45, 45], side_kick: 0.2, stop: 0.5}
stages: [lipm, whole-body, drive-online]
stabilisers: [dcm-tracking]
ensemble:
  trials: 16
  seed: 12
  push: {impulse: [0.0, 3.0], duration: 0.1, direction_deg: [0, 360], time: [0.3, 0.8]}
  perturb: {mass_scale: 0.05, servo_gain_scale: 0.1, latency: [0.0, 0.002], ft_noise: {force: 1.0, torque: 0.02},
            imu_noise: {gyro: 0.002, accelerometer: 0.02}}
