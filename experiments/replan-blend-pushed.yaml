# Bumpless replans (docs/stabilisers.md "Bumpless replans"): stepping.yaml's pushed, model-error trials (the same
# seed: trial i is the same push and robot) of bcr online with dcm-tracking and the commanded
# footsteps, the IK target passing to each replanned plan over 0.2 s instead of at once. Compare
# with stepping.yaml's `none` rows, trial by trial.
name: replan-blend-pushed
description: pushed online trials with bumpless replans (replan_blend 0.2 s), paired with stepping.yaml's
planners: [bcr]
scenarios:
  - scenarios/walk-forward.yaml
  - scenarios/side-step.yaml
stages: [lipm]
stabilisers: [dcm-tracking]
robustness:
  trials: 96
  seed: 7
  modes: [online]
  estimator: kinematic
  replan_blend: 0.2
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
