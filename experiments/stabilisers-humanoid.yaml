# The same for the life-size humanoid (models/mujoco-humanoid, 20 N m ankles) on its own shipped
# scenario: docs/stabilisers.md "Stabilisers".
name: stabilisers-humanoid
description: every non-cross-check planner driven on the life-size humanoid, open loop and with each stabiliser
robot: ../models/mujoco-humanoid/robot.yaml
planners: [bcr, bcr-adaptive, qp-box, nlp-ipopt, nlp-nlopt, nls-ceres, nlp-qp, preview, mpc, mpc-herdt, dcm]
scenarios:
  - scenarios/mujoco-humanoid/walk-forward.yaml
stages: [drive, drive-online]
stabilisers:
  - none
  - dcm-tracking   # with robot.yaml's options (ankle_limit_share 1.0, touchdown_dwell_ms 6)
  - {name: com-zmp, stabiliser: com-zmp, options: {ankle_limit_share: 1.0, touchdown_dwell_ms: 6}}   # the same
