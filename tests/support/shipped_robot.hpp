#pragma once
// The shipped robot's model (models/ut-mu2, loaded once per binary: it is immutable). The robot
// layer's tests only.

#include <memory>

#include "core/robot/robot_model.hpp"
#include "tests/support/robot_settings.hpp"

namespace pedilab::test {

inline std::shared_ptr<const RobotModel> shipped_robot() {
  static const std::shared_ptr<const RobotModel> model = RobotModel::load(robot_yaml());
  return model;
}

}  // namespace pedilab::test
