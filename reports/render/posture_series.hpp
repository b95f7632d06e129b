#pragma once
// Postures over time to render: a whole-body check's (joints.csv) or a drive's measured ones.

#include <vector>

#include <Eigen/Core>

#include "core/driver/drive_result.hpp"
#include "core/robot/robot_model.hpp"
#include "core/whole_body/joint_trajectory.hpp"

namespace pedilab {

struct PostureSeries {
  std::vector<double> t;  // [s], non-decreasing (a seam may repeat a time)
  Eigen::MatrixXd qpos;   // nq x t.size(): base position, quaternion (w, x, y, z), joints
};

PostureSeries postures_of(const JointTrajectory& joints);
// The drive's recorded samples: measured base pose and joint angles.
PostureSeries postures_of(const RobotModel& model, const DriveResult& drive);

// The samples nearest to t0, t0 + every, t0 + 2 every, ... up to the last time (t0 the first
// sample's); the first of equal times. Throws std::invalid_argument for every <= 0 or an empty
// series.
std::vector<std::size_t> samples_every(const std::vector<double>& t, double every);

}  // namespace pedilab
