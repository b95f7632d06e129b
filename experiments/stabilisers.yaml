# Which stabiliser keeps every planner's motion up: the eleven planners that are not cross-checks, at
# their defaults, drive UT-mu2 through its five shipped scenarios, played back and replanned online,
# open loop (`none`: the paper's experiment) and with each feedback stabiliser. Deterministic (no
# pushes, no model errors); docs/stabilisers.md "Stabilisers" states the outcome and its time on 2 cores.
name: stabilisers
description: every non-cross-check planner driven on every UT-mu2 scenario, open loop and with each stabiliser
planners: [bcr, bcr-adaptive, qp-box, nlp-ipopt, nlp-nlopt, nls-ceres, nlp-qp, preview, mpc, mpc-herdt, dcm]
scenarios:
  - scenarios/walk-forward.yaml
  - scenarios/step-variation.yaml
  - scenarios/start-stop.yaml
  - scenarios/side-step.yaml
  - scenarios/walk-long.yaml
stages: [drive, drive-online]
stabilisers: [none, dcm-tracking, com-zmp]
