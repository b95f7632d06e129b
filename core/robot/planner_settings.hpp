#pragma once
// Planner settings for a robot: what the planners need of it (the sole, gravity).

#include "core/planning/settings.hpp"
#include "core/robot/robot_model.hpp"

namespace pedilab {

PlannerSettings planner_settings_for(const RobotModel& robot);

}  // namespace pedilab
