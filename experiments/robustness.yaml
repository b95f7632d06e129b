# Which planner keeps the robot up, and by how much: every planner that is not a cross-check drives
# the simulated UT-mu2 through two shipped motions, played back and replanned online, under the
# same randomised pushes and model errors (paired trials: trial i is the same disturbance for every
# planner and stabiliser). 96 trials per planner x stabiliser x scenario x mode bound every fall
# rate's Wilson 95 % interval to at most +-10 %; the push capacity (largest survived impulse, by
# bisection) per direction follows. Full run: see docs/results.md for its measured time on 2 cores
# (twice the trials of the open-loop-only run, which took 11.3 min).
name: robustness
description: fall rates under random pushes and model errors, and push capacity, for every planner, open loop and stabilised
planners: all
scenarios:
  - scenarios/walk-forward.yaml
  - scenarios/side-step.yaml
stages: [lipm]
# Every trial open loop and with the DCM-tracking stabiliser (the same disturbances: paired), so
# paired.csv has McNemar's test of none against dcm-tracking per planner.
stabilisers: [none, dcm-tracking]
robustness:
  trials: 96
  seed: 7
  modes: [playback, online]
  # Online replanning from what a real robot measures: the COM by forward kinematics of the nominal
  # model from the joint encoders and the trunk IMU. Fed the perturbed simulator's true COM instead,
  # the planner starts each interval from a COM that the IK (nominal model) does not realise, and
  # the difference builds up seam by seam: with mass errors alone 6 of 24 unpushed online trials
  # stopped (IK) against 0 of 24 with this estimator (docs/results.md, "Which planner keeps the robot up?").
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
    directions: 4
    tolerance: 0.25
    time: 0.6
    max_impulse: 8
