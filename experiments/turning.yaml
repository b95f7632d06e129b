# The paper's sudden start, turn and stop on the robot: the eleven planners that are not
# cross-checks, at their defaults, plan the shipped turn (scenarios/turn-walk.yaml: 0.05 m/s, a
# 90 degree left turn in ten steps, a stop), check it whole-body, and drive UT-mu2 through it played
# back and replanned online, open loop and with each feedback stabiliser. Deterministic; mpc-herdt
# refuses the turn (its reach boxes are world-aligned: traits.turns false). docs/turning.md "Turning" states
# the outcome and its time on 2 cores.
name: turning
description: every non-cross-check planner through a 90 degree turn, whole-body checked and driven (open loop and stabilised)
planners: [bcr, bcr-adaptive, qp-box, nlp-ipopt, nlp-nlopt, nls-ceres, nlp-qp, preview, mpc, mpc-herdt, dcm]
scenarios:
  - scenarios/turn-walk.yaml
stages: [whole-body, drive, drive-online]
stabilisers: [none, dcm-tracking, com-zmp]
