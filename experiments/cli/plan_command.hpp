#pragma once
// `pedilab plan SCENARIO.yaml --planner NAME --out DIR [--dt 0.005]`: plans a scenario and writes
// trajectory.csv, intervals.csv, metrics.json and plots/ into DIR, atomically.

#include <filesystem>
#include <iosfwd>
#include <string>

namespace pedilab {

struct PlanOptions {
  std::filesystem::path scenario;
  std::string planner = "bcr";
  std::filesystem::path out;
  double dt = 0.005;
  bool plots = true;
};

int run_plan_command(const PlanOptions& options, std::ostream& out, std::ostream& err);

}  // namespace pedilab
