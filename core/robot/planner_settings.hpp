#pragma once
// Planner settings for a loaded robot: its robot.yaml's (core/config/planner_settings.hpp) with the
// gravity of its compiled model.

#include "core/config/planner_settings.hpp"
#include "core/robot/robot_model.hpp"

namespace pedilab {

PlannerSettings planner_settings_for(const RobotModel& robot);

}  // namespace pedilab
