#pragma once
// A robot's stepping settings: its planner settings' gravity, ground, sole and leg reach (the leg
// reach is set only when a robot model is loaded: planner_settings_for(RobotModel)).

#include "core/planning/settings.hpp"
#include "core/stepping/stepping_layer.hpp"

namespace pedilab {

SteppingSettings stepping_settings_for(const PlannerSettings& planner);

}  // namespace pedilab
