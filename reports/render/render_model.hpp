#pragma once
// The render copy of a robot's MJCF: the shipped model gains, for the renderer only, a light
// background (gradient sky), a checker floor with grid lines, a directional light that casts
// shadows and a soft headlight, geom colours read from the geom names (`*_blue`, `*_white`,
// `*_black`: the ZTK converter keeps the source model's colour names) and the offscreen buffer
// size. Joints, bodies and qpos layout are the robot model's, so its postures render as they are.
// A URDF robot's copy is its URDF converted again with the <visual> geometry (urdf_model.hpp:
// UrdfConversionOptions::visuals), with the package path and refused meshes of its model.

#include <memory>

#include <mujoco/mujoco.h>

#include "core/robot/robot_model.hpp"

namespace pedilab {

struct MjModelDeleter {
  void operator()(mjModel* m) const { mj_deleteModel(m); }
};
using MjModelPtr = std::unique_ptr<mjModel, MjModelDeleter>;

// Throws std::runtime_error naming the model file when the copy does not load, or when its qpos
// layout differs from the robot model's.
MjModelPtr load_render_model(const RobotModel& robot, int width, int height);

}  // namespace pedilab
