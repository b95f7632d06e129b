#pragma once
// `pedilab plan SCENARIO.yaml --planner NAME --out DIR [--dt 0.005] [--whole-body] [--robot Y]`:
// plans a scenario and writes trajectory.csv, intervals.csv, metrics.json and plots/ into DIR,
// atomically; with --whole-body also joints.csv, dynamics.csv and the whole-body metrics/plots.

#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

#include "experiments/plan/planner_choice.hpp"
#include "experiments/render_request/render_request.hpp"

namespace pedilab {

struct PlanOptions {
  std::filesystem::path scenario;
  PlannerChoice planner;
  std::filesystem::path out;
  double dt = 0.005;
  bool plots = true;
  bool whole_body = false;          // also IK + inverse-dynamics check (joints.csv, dynamics.csv)
  std::filesystem::path robot;      // robot.yaml; empty: models/ut-mu2/robot.yaml
  std::vector<std::filesystem::path> package_path;  // --package-path: a URDF's package:// folders
  RenderOptions render;             // strip (and video): rendered only when a file is given
};

int run_plan_command(const PlanOptions& options, std::ostream& out, std::ostream& err);

}  // namespace pedilab
