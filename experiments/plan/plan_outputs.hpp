#pragma once
// What `pedilab plan` computes from a planned scenario before it writes anything, shared with the
// Python module (which returns it as arrays): the trajectory sampled every dt, the LIPM metrics,
// and metrics.json without its whole-body part.

#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/metrics/plan_metrics.hpp"
#include "core/planning/trajectory_sampling.hpp"
#include "experiments/plan/scenario_plan.hpp"

namespace pedilab {

struct PlanOutputs {
  std::vector<TimedSample> samples;  // trajectory.csv's rows
  PlanMetrics metrics;
  nlohmann::json document;  // metrics.json (the caller adds "whole_body")
};

// dt > 0 (the caller checks it: its message names its own flag or argument).
PlanOutputs plan_outputs(const ScenarioPlan& planned, const std::string& planner_name, double dt);

}  // namespace pedilab
