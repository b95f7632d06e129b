# The 90 degree turn under chance: bcr through scenarios/turn-walk.yaml, unpushed, under the model
# errors, sensor noise and tilted floor of robustness-unpushed.yaml, 24 seeded trials per cell,
# played back and online, open loop and with dcm-tracking (paired: the same draws in every cell).
# docs/turning.md "Turning" states the fall rates with their intervals and the time on 2 cores.
name: turning-robustness
description: the 90 degree turn unpushed under model errors, sensor noise and a tilted floor, open loop and with dcm-tracking
planners: [bcr]
scenarios:
  - scenarios/turn-walk.yaml
stages: [lipm]
stabilisers: [none, dcm-tracking]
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
