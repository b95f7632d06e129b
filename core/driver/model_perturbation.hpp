#pragma once
// A per-trial perturbation of the simulated robot: the values an experiment draws for one trial
// (from its seed; drawing them is the runner's business) and MujocoRobot::perturb applies to its
// own copy of the model, never to the shared RobotModel. Each field's default leaves the robot as
// the MJCF and robot.yaml describe it; a perturbation replaces the previous one, never adds to it.

#include <optional>
#include <vector>

#include <Eigen/Core>

#include "core/robot/robot_model.hpp"

namespace pedilab {

struct ModelPerturbation {
  // Factor of each link's mass and rotational inertia (alike: the link's density scaled):
  // mass_scale[b - 1] scales MJCF body b, b = 1 .. nbody - 1 (perturbed_link_count() entries; the
  // world body 0 is not the robot's). Empty: every link as modelled.
  std::vector<double> mass_scale;
  // Offset of the trunk's COM in the trunk frame's horizontal plane (x forward, y left) [m].
  Eigen::Vector2d trunk_com_offset = Eigen::Vector2d::Zero();
  // Sliding friction of the soles on the floor; empty: the robot's (MujocoRobotSettings::friction).
  std::optional<double> friction;
  // Factor of every joint servo's kp and kd.
  double servo_gain_scale = 1.0;
  // The servos track the joint references commanded this long before [s], at most
  // MujocoRobotSettings::max_latency.
  double latency = 0.0;
};

// The number of mass_scale entries for `model`: its links, the MJCF's bodies but the world.
inline int perturbed_link_count(const RobotModel& model) { return model.mj()->nbody - 1; }

}  // namespace pedilab
