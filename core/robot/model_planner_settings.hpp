#pragma once
// Planner settings for a loaded robot: its robot.yaml's (core/config/planner_settings.hpp) with the
// gravity of its compiled model and the reach of its legs.

#include "core/config/planner_settings.hpp"
#include "core/robot/robot_model.hpp"

namespace pedilab {

PlannerSettings planner_settings_for(const RobotModel& robot);

// The longer leg's reach [m]: the distance from its hip to its sole centre at the model's reference
// pose (qpos0, every joint at 0), where the legs of both shipped models are straight (their nominal
// postures bend the knees from it). The hip is the anchor of the leg's first own joint: the first on
// the path from the trunk to the foot that is not on the path to the other foot (a waist the legs
// share, as the MuJoCo humanoid's abdomen, is not part of either). A COM that far from the support
// region would need the leg horizontal: no plan a robot walks comes near it.
double leg_reach(const RobotModel& robot);

}  // namespace pedilab
