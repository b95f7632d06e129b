# The example plugin's planner beside the paper's. Build the plugin first (docs/extending.md, "Adding a
# planner"), into build/ beside this file:
#   cmake -S examples/out-of-tree-planner -B examples/out-of-tree-planner/build -DCMAKE_PREFIX_PATH=<prefix>
#   cmake --build examples/out-of-tree-planner/build
#   pedilab run examples/out-of-tree-planner/compare.yaml --out results/ramp-zmp
name: ramp-zmp-vs-bcr
description: the out-of-tree example planner (a ZMP ramp meeting the goal state) against bcr
plugins: [build/libramp_zmp_planner.so]
planners: [bcr, ramp-zmp]
scenarios:
  - ../../experiments/scenarios/walk-forward.yaml
  - ../../experiments/scenarios/side-step.yaml
stages: [lipm, whole-body, drive]
