#pragma once
// 3-D COM state and foot placements shared by every planner, the robot driver and the runner.

#include <numbers>
#include <optional>

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace pedilab {

struct ComState {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world frame, x forward, z up [m]
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  // [m/s]
};

enum class StepFoot { Left, Right, Stay };

const char* to_string(StepFoot foot);  // "L", "R", "S"

// Sole centres of both feet, world frame [m], and their headings: the yaw about z [rad], 0 facing
// +x (soles stay level; a turn rotates a foot as it lands).
struct Feet {
  Eigen::Vector3d left = Eigen::Vector3d::Zero();
  Eigen::Vector3d right = Eigen::Vector3d::Zero();
  double left_yaw = 0.0;
  double right_yaw = 0.0;

  const Eigen::Vector3d& of(StepFoot foot) const { return foot == StepFoot::Left ? left : right; }
  Eigen::Vector3d& of(StepFoot foot) { return foot == StepFoot::Left ? left : right; }
  double yaw_of(StepFoot foot) const { return foot == StepFoot::Left ? left_yaw : right_yaw; }
  double& yaw_of(StepFoot foot) { return foot == StepFoot::Left ? left_yaw : right_yaw; }
  // The heading halfway between the feet's (the shorter way round): the trunk's and the walk's.
  double heading() const;
};

// Headings are radians inside, degrees in files and messages.
inline constexpr double kDegreesPerRadian = 180.0 / std::numbers::pi;

// The angle a - b wrapped into (-pi, pi] [rad].
double yaw_difference(double a, double b);

// The rotation about z by `yaw` [rad] (identity, exactly, for 0).
Eigen::Quaterniond heading_rotation(double yaw);

// The foot that supports while `kicking` steps.
inline StepFoot other_foot(StepFoot kicking) {
  return kicking == StepFoot::Left ? StepFoot::Right : StepFoot::Left;
}

// What a planner starts an interval from: the reached (or measured) COM state and the feet.
struct PlannerState {
  ComState com;
  Feet feet;
  // Horizontal COM acceleration at t = 0 as the previous interval ended it: planners whose state
  // includes it (preview control, MPC) carry it across the seam. Empty for the first interval.
  std::optional<Eigen::Vector2d> com_acceleration;
};

}  // namespace pedilab
