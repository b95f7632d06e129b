#pragma once
// Planner settings for a robot from its settings file alone (robot.yaml; no model needed): the
// sole rectangle, the narrowest stance, standard gravity, and no leg reach (the COM height bounds
// the COM instead). The robot layer's overload (core/robot/model_planner_settings.hpp) takes the gravity
// of the compiled model instead, and the legs' reach from its kinematics; for a model stating
// standard gravity (UT-mu2) the two gravities agree exactly.

#include "core/config/robot_settings.hpp"
#include "core/planning/settings.hpp"

namespace pedilab {

PlannerSettings planner_settings_for(const RobotSettings& robot);

}  // namespace pedilab
