# Does a stabiliser keep the robot up when nothing pushes it, but the robot is not the model and the
# floor is not flat: model errors (as experiments/robustness.yaml), sensor latency, noise and bias,
# the floor tilted by up to 2 degrees about any horizontal axis. The issue's goal: 0 falls with
# dcm-tracking. Paired trials (trial i is the same robot and floor for every stabiliser), then the
# push capacity per direction of the unperturbed robot, set against the ankle-strategy bound in the
# docs/stabilisers.md ("Stabilisers").
name: robustness-unpushed
description: unpushed trials under model errors, sensor noise and a tilted floor, open loop and with each stabiliser; push capacity per direction
planners: [bcr, preview]
scenarios:
  - scenarios/walk-forward.yaml
stages: [lipm]
stabilisers: [none, dcm-tracking, com-zmp]
robustness:
  trials: 24
  seed: 11
  modes: [playback, online]
  estimator: kinematic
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
