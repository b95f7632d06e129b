#include "core/robot/planner_settings.hpp"

namespace pedilab {

PlannerSettings planner_settings_for(const RobotModel& robot) {
  PlannerSettings s;
  s.sole = robot.sole_geometry();
  s.gravity = robot.gravity();
  return s;
}

}  // namespace pedilab
