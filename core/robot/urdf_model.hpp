#pragma once
// The URDF route of robot.yaml's `model:`: urdfdom reads the URDF, this writes the MJCF pedilab
// needs from it (a free joint on the trunk, a level floor, robot.yaml's sole boxes, one torque motor
// per joint) and MuJoCo compiles that text from memory: nothing is written to disk.

#include <filesystem>
#include <string>

#include <mujoco/mujoco.h>

#include "core/config/robot_settings.hpp"

namespace pedilab {

// A robot.yaml `model:` naming a URDF (by its extension, .urdf).
bool is_urdf(const std::filesystem::path& model);

// The MJCF made from the URDF settings.model names. Throws ConfigError naming the URDF and the
// element (malformed XML, a revolute joint without <limit>, a trunk or foot that is no link, ...).
std::string mjcf_from_urdf(const RobotSettings& settings);

// Compiles mjcf_from_urdf(settings); the caller owns the model. Throws ConfigError.
mjModel* load_urdf_model(const RobotSettings& settings);

}  // namespace pedilab
