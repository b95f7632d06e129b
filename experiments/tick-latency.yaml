# The control loop's real-time evidence (docs/real-time.md "Real time"): every registered planner driven
# online on the 10.2 s walk, each 1 ms tick timed without the simulator, planning at the boundary
# and planning ahead. Timing columns only (tick.*): run it on a quiet machine.
name: tick-latency
description: the latency of every 1 ms control tick per planner on the long walk, planning at the boundary and 50 ms ahead, against the 1 ms deadline
planners:
  - bcr
  - qp-ldlt
  - ipopt
  - nlopt
  - ceres
  - bcr-adaptive
  - qp-box
  - nlp-ipopt
  - nlp-nlopt
  - nls-ceres
  - nlp-qp
  - preview
  - mpc
  - dcm
scenarios:
  - scenarios/walk-long.yaml
stages: [lipm, tick]
dt: 0.005
threads: 1  # one drive at a time: a second would share the cores it is timed on
