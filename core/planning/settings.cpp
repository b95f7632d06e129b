// Validation of the planner settings every planner is configured with.
#include "core/planning/settings.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace {

void require_positive(double value, const char* name, const char* hint = "") {
  if (!(value > 0.0) || !std::isfinite(value)) {
    throw std::invalid_argument(
        fmt::format("planner setting {}: must be a positive number, got {}{}", name, value, hint));
  }
}

}  // namespace

double min_stance_width(double narrowest_stance, const SoleGeometry& sole) {
  return std::max(narrowest_stance, sole.width);
}

void check_planner_settings(const PlannerSettings& s) {
  require_positive(s.gravity, "gravity");
  if (!std::isfinite(s.ground_height)) {
    throw std::invalid_argument(fmt::format("planner setting ground_height: must be finite, got {}", s.ground_height));
  }
  constexpr const char* kRobotSole = " (the robot's sole: planner_settings_for(robot) sets it from robot.yaml)";
  require_positive(s.sole.length, "sole.length", kRobotSole);
  require_positive(s.sole.width, "sole.width", kRobotSole);
  if (!(s.fallback_lift_off_share > 0.0 && s.fallback_lift_off_share < 1.0)) {
    throw std::invalid_argument(fmt::format("planner setting fallback_lift_off_share: must be in (0, 1), got {}",
                                            s.fallback_lift_off_share));
  }
  if (!(s.leg_reach >= 0.0) || !std::isfinite(s.leg_reach)) {
    throw std::invalid_argument(
        fmt::format("planner setting leg_reach: must be >= 0 (0: the COM height), got {}", s.leg_reach));
  }
  if (!(s.narrowest_stance >= 0.0) || !std::isfinite(s.narrowest_stance)) {
    throw std::invalid_argument(fmt::format(
        "planner setting narrowest_stance: must be >= 0 (0: the sole's width), got {}", s.narrowest_stance));
  }
  require_positive(s.solver.tolerance, "solver.tolerance");
  if (s.solver.max_iterations < 1) {
    throw std::invalid_argument(
        fmt::format("planner setting solver.max_iterations: must be >= 1, got {}", s.solver.max_iterations));
  }
}

}  // namespace pedilab
