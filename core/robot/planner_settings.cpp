#include "core/robot/planner_settings.hpp"

namespace pedilab {

PlannerSettings planner_settings_for(const RobotModel& robot) {
  PlannerSettings s = planner_settings_for(robot.settings());
  s.gravity = robot.gravity();
  return s;
}

}  // namespace pedilab
