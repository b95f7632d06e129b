#pragma once
// The shipped robot (models/ut-mu2, loaded once per binary: it is immutable) and the planner
// settings `pedilab plan` derives from it (its sole rectangle and gravity).

#include <memory>
#include <string>

#include "core/robot/planner_settings.hpp"
#include "core/robot/robot_model.hpp"

namespace pedilab::test {

inline std::string robot_yaml() { return std::string(PEDILAB_SOURCE_DIR) + "/models/ut-mu2/robot.yaml"; }

inline std::shared_ptr<const RobotModel> shipped_robot() {
  static const std::shared_ptr<const RobotModel> model = RobotModel::load(robot_yaml());
  return model;
}

inline const PlannerSettings& robot_planner_settings() {
  static const PlannerSettings settings = planner_settings_for(*shipped_robot());
  return settings;
}

}  // namespace pedilab::test
