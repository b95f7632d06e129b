#include "core/config/planner_settings.hpp"

namespace pedilab {

PlannerSettings planner_settings_for(const RobotSettings& robot) {
  PlannerSettings s;  // gravity: standard gravity, the PlannerSettings default
  s.sole = robot.sole_geometry();
  s.narrowest_stance = robot.narrowest_stance.value_or(0.0);
  // leg_reach stays 0: without the model the leg is unknown, and the COM's height bounds it instead.
  return s;
}

}  // namespace pedilab
