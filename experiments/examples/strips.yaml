# Snapshot strips in the report (cf. the paper's Fig. 8): bcr's forward walk rendered from the
# whole-body check's postures and from the simulated drive, every 0.4 s. Small on purpose: the
# lipm stage alone, one planner, one scenario.
#   build/pedilab run experiments/examples/strips.yaml --out results/strips
name: strips
description: bcr's forward walk as snapshot strips, planned (whole-body) and driven
planners: [bcr]
scenarios: [../scenarios/walk-forward.yaml]
stages: [lipm]
report:
  strips:
    - {planner: bcr, scenario: walk-forward, source: whole-body, every: 0.4}
    - {planner: bcr, scenario: walk-forward, source: drive, every: 0.4}
