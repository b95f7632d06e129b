# Do weights tuned by pedilab, or bcr-adaptive's per-interval choice, make the driven robot fall less
# than the paper's (10, 0.1, 1, 20) on motions the tuner never saw, and is the paper's claim that its
# weights are "applicable to most motions" true within a stated margin?
# Ten generated motions (4-8 steps, strides up to 6 cm, turns up to 45 deg, side steps, stops),
# each driven online with the default stabiliser as 8 paired trials under pushes up to 3 N s and
# a real robot's model and sensor errors. bcr's q1..q4 of both axes: 32 Sobol candidates, 5-fold
# cross-validated (each fold's weights chosen on the other eight motions, scored on its two). The
# objective is what the robot did: the share of trials that did not end standing, plus 10 x the
# mean touchdown error against the commanded footholds in m; the capture margin's 5th percentile
# rides along with weight 0 so the report tests it too. bcr-adaptive at its defaults drives the
# same motions and trials beside bcr (the report's driven table, paired tests with Holm).
# docs/results.md states the outcome and the measured time of this run.
name: weights-heldout
description: "bcr's weights cross-validated on ten generated motions, driven online with pushes; bcr-adaptive beside"
planners: [bcr, bcr-adaptive]
scenarios:
  - generate: {count: 10, seed: 5, steps: [4, 8], step_length: [0.0, 0.06], step_width: [0.09, 0.11],
               T: [0.5, 0.8], turn_deg: [-45, 45], side_kick: 0.2, stop: 0.5}
stages: [lipm, whole-body, drive-online]
stabilisers: [dcm-tracking]
ensemble:
  trials: 8
  seed: 11
  push: {impulse: [0.0, 3.0], duration: 0.1, direction_deg: [0, 360], time: [0.3, 0.8]}
  perturb: {mass_scale: 0.05, servo_gain_scale: 0.1, latency: [0.0, 0.002], ft_noise: {force: 1.0, torque: 0.02},
            imu_noise: {gyro: 0.002, accelerometer: 0.02}}
study:
  planner: bcr
  folds: 5
  # 5 points of fall rate (or 5 mm of touchdown error): closer than that, the paper's weights are
  # as good as tuning for a user of this robot.
  equivalence_margin: 0.05
  variables:
    weights.x: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
    weights.y: {bounds: [[1, 100], [0.01, 1], [0.1, 10], [1, 100]]}
  method: sobol
  evaluations: 32
  seed: 3
  objective: {drive_online.fall_rate: 1.0, drive_online.touchdown_error_mean: 10.0, drive_online.capture_margin_p5: 0.0}
  pareto: [drive_online.fall_rate, drive_online.touchdown_error_mean]
