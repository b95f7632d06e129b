# Replanning at control rate against replanning at the boundaries (docs/replanning.md "Replanning within
# intervals"): the paper's planner (bcr) with the commanded footsteps, with capture-point and with
# step-timing stepping, and Herdt's MPC (footsteps as QP variables), online with the default stabiliser, on
# stepping.yaml's push and model-error distribution (paired trials) and by push capacity in 8
# directions. mpc-herdt replanned within intervals re-chooses its landing while the swing keeps
# the boundary's target: its every-tick rows say what that does.
name: replanning
description: push recovery online, replanned at the boundaries and at every tick (bcr with the commanded footsteps, capture-point and step-timing stepping, mpc-herdt; dcm-tracking)
planners: [bcr, mpc-herdt]
scenarios:
  - scenarios/walk-forward.yaml
  - scenarios/side-step.yaml
stages: [lipm]
stabilisers: [dcm-tracking]
stepping: [none, capture-point, step-timing]
robustness:
  trials: 96
  seed: 7
  modes: [online]
  estimator: kinematic
  replan_every: [boundary, 0]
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
