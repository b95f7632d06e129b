#pragma once
// A joint-space trajectory (base pose + joints per sample) and its velocities and accelerations by
// finite differences in MuJoCo's tangent space, each smooth stretch on its own.

#include <vector>

#include <Eigen/Core>

#include "core/robot/robot_model.hpp"

namespace pedilab {

struct JointTrajectory {
  std::vector<double> t;     // [s]: strictly increasing within a stretch (uniform or not)
  std::vector<int> stretch;  // per sample: consecutive samples with the same value form a stretch;
                             // empty: the whole trajectory is one stretch
  Eigen::MatrixXd qpos;      // nq x N: base position, base quaternion (w, x, y, z), joints (MJCF order)
  Eigen::MatrixXd qvel;      // nv x N: base linear (world), base angular (trunk frame), joints
  Eigen::MatrixXd qacc;      // nv x N

  std::size_t size() const { return t.size(); }
};

// Fills qvel and qacc from qpos with three-point differences within each stretch: centred
// (second order for the velocity, first order on a non-uniform grid for the acceleration) inside;
// at both ends of a stretch the derivatives of the quadratic through its three end samples, so no
// difference ever spans two stretches (a seam's jump in acceleration stays a jump: both of its
// samples get their own side's one-sided value). Exact for motions quadratic in time within each
// stretch. Needs at least 3 samples per stretch and strictly increasing times within a stretch;
// throws std::invalid_argument otherwise.
void differentiate(const RobotModel& model, JointTrajectory& trajectory);

}  // namespace pedilab
