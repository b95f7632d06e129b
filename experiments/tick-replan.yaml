# Replanning at control rate (docs/replanning.md "Replanning within intervals"): every non-cross-check planner
# driven online on the 10.2 s walk with the default stabiliser and capture-point stepping, each
# 1 ms tick timed without the simulator, replanning at the boundaries only against replanning the
# rest of the interval at every tick. Timing columns (tick.*): run it on a quiet machine.
name: tick-replan
description: the latency of every 1 ms control tick per planner on the long walk, replanned at the boundaries and at every tick, dcm-tracking and capture-point
planners: [bcr, bcr-adaptive, qp-box, nlp-ipopt, nlp-nlopt, nls-ceres, nlp-qp, preview, mpc, mpc-herdt, dcm]
scenarios:
  - scenarios/walk-long.yaml
stages: [lipm, tick]
stabilisers: [dcm-tracking]
stepping: [capture-point]
replan_every: [boundary, 0]
dt: 0.005
threads: 1  # one drive at a time: a second would share the cores it is timed on
