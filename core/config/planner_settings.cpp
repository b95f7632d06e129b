#include "core/config/planner_settings.hpp"

namespace pedilab {

PlannerSettings planner_settings_for(const RobotSettings& robot) {
  PlannerSettings s;  // gravity: standard gravity, the PlannerSettings default
  s.sole = robot.sole_geometry();
  return s;
}

}  // namespace pedilab
