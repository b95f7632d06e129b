#pragma once
// A joint-space trajectory (base pose + joints per sample) and its velocities and accelerations by
// finite differences in MuJoCo's tangent space.

#include <vector>

#include <Eigen/Core>

#include "core/robot/robot_model.hpp"

namespace pedilab {

struct JointTrajectory {
  std::vector<double> t;  // [s], strictly increasing (uniform or not)
  Eigen::MatrixXd qpos;   // nq x N: base position, base quaternion (w, x, y, z), joints (MJCF order)
  Eigen::MatrixXd qvel;   // nv x N: base linear (world), base angular (trunk frame), joints
  Eigen::MatrixXd qacc;   // nv x N

  std::size_t size() const { return t.size(); }
};

// Fills qvel and qacc from qpos with three-point differences: centred (second order for the
// velocity, first order on a non-uniform grid for the acceleration) inside; at both ends the
// derivatives of the quadratic through the three end samples. Needs at least 3 samples and
// strictly increasing times; throws std::invalid_argument otherwise.
void differentiate(const RobotModel& model, JointTrajectory& trajectory);

}  // namespace pedilab
