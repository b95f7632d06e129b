# The estimator check behind experiments/robustness.yaml (docs/results.md, "Which planner keeps the robot
# up?"): bcr on the forward walk, no push, link-mass errors alone, replanned online from the COM
# the simulator estimator gives. With the simulator's true COM 6 of 24 trials stopped (IK), with the
# kinematic estimator (encoders + IMU through the nominal model) none did.
name: estimator-simulator
description: "online replanning under link-mass errors, COM from the simulator estimator"
planners: [bcr]
scenarios: [../scenarios/walk-forward.yaml]
stages: [lipm]
robustness:
  trials: 24
  seed: 7
  modes: [playback, online]
  estimator: simulator
  push: {impulse: [0.0, 0.0], duration: 0.1}
  perturb: {mass_scale: 0.1}
