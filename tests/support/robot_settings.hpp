#pragma once
// The shipped robot's settings file (models/ut-mu2/robot.yaml) and the planner settings it gives
// (its sole rectangle; standard gravity, which its MJCF states too): the config layer only, so
// the planner tests run in a build without the robot layer.

#include <string>

#include "core/config/planner_settings.hpp"

namespace pedilab::test {

inline std::string robot_yaml() { return std::string(PEDILAB_SOURCE_DIR) + "/models/ut-mu2/robot.yaml"; }

inline const PlannerSettings& robot_planner_settings() {
  static const PlannerSettings settings = planner_settings_for(load_robot_settings(robot_yaml()));
  return settings;
}

}  // namespace pedilab::test
