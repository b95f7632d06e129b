# The stepping layers against each other (docs/stepping.md "Stepping"): bcr replanned online with the
# default stabiliser, the commanded footsteps against capture-point (at the boundary, and with the step
# in flight retargeted every tick: capture-point-swing) and step-timing (at the boundary, and solved
# every tick of the swing, landing sooner: step-timing-swing), on robustness.yaml's push and
# model-error distribution (paired trials) and by push capacity in 8 directions.
name: stepping
description: push recovery online with the commanded footsteps, capture-point and step-timing stepping, each at the boundary and in the swing (bcr, dcm-tracking)
planners: [bcr]
scenarios:
  - scenarios/walk-forward.yaml
  - scenarios/side-step.yaml
stages: [lipm]
stabilisers: [dcm-tracking]
stepping:
  - none
  - capture-point
  - step-timing
  - {name: capture-point-swing, stepping: capture-point, options: {in_swing: true}}
  - {name: step-timing-swing, stepping: step-timing, options: {in_swing: true}}
robustness:
  trials: 96
  seed: 7
  modes: [online]
  estimator: kinematic
  push:
    impulse: [0.0, 5.0]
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
  capacity:
    directions: 8
    tolerance: 0.1
    time: 0.6
    max_impulse: 8
