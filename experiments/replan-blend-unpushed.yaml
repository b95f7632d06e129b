# Bumpless replans (docs/stabilisers.md "Bumpless replans"): robustness-unpushed.yaml's online trials (the same
# seed: trial i is the same robot, sensors and tilted floor) with a feedback stabiliser, the IK
# target passing to each replanned plan over 0.2 s instead of at once. Compare with
# robustness-unpushed.yaml's online rows, trial by trial.
name: replan-blend-unpushed
description: unpushed online trials under model/sensor errors and a tilted floor with bumpless replans (0.2 s)
planners: [bcr, preview]
scenarios:
  - scenarios/walk-forward.yaml
stages: [lipm]
stabilisers: [dcm-tracking, com-zmp]
robustness:
  trials: 24
  seed: 11
  modes: [online]
  estimator: kinematic
  replan_blend: 0.2
  push:
    impulse: [0.0, 0.0]
    duration: 0.1
    direction_deg: [0, 360]
    time: [0.3, 0.9]
  perturb:
    mass_scale: 0.1
    trunk_com_offset: 0.005
    friction: [0.6, 1.0]
    servo_gain_scale: 0.2
    latency: [0.0, 0.002]
    com_noise: 0.001
    sensor_latency: [0.0, 0.005]
    ft_noise: {force: 1.0, torque: 0.02}
    imu_noise: {gyro: 0.002, accelerometer: 0.02}
    imu_bias: {gyro: 0.0087, accelerometer: 0.05}
    floor_tilt_deg: [0, 2]
  capacity:
    directions: 4
    tolerance: 0.1
    time: 0.6
    max_impulse: 8
