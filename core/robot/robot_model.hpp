#pragma once
// The robot model: an immutable MuJoCo model (MJCF, or converted from a URDF) plus its robot.yaml settings, checked once at
// load. Shared read-only between threads; each thread computes in its own RobotData.

#include <filesystem>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/geometry/support_region.hpp"
#include "core/planning/state.hpp"
#include "core/config/robot_settings.hpp"
#include "core/robot/robot_sensors.hpp"

namespace pedilab {

// One actuated one-degree-of-freedom joint (hinge or slide), in the MJCF's order.
struct RobotJoint {
  std::string name;
  int id = -1;              // MuJoCo joint id
  int qpos = -1;            // index into qpos
  int dof = -1;             // index into qvel / qacc / generalized forces
  bool limited = false;
  Range range;              // [rad] (or [m] for a slide), meaningful when limited
  double nominal = 0.0;     // the nominal posture
  double rated_torque = 0.0;
  bool held = false;        // kept at the nominal posture by the walking IK
};

class RobotModel {
 public:
  // Reads robot.yaml, then the MJCF or URDF it names (path relative to the yaml). Throws
  // ConfigError naming the file, the key and the value on any mismatch.
  static std::shared_ptr<const RobotModel> load(const std::filesystem::path& robot_yaml);

  explicit RobotModel(RobotSettings settings);
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const mjModel* mj() const { return model_; }
  const RobotSettings& settings() const { return settings_; }

  int nq() const { return model_->nq; }
  int nv() const { return model_->nv; }
  int base_qpos() const { return base_qpos_; }  // the free joint: position (3) then quaternion w,x,y,z
  int base_dof() const { return base_dof_; }    // linear velocity (world) then angular (trunk frame)

  std::span<const RobotJoint> joints() const { return joints_; }
  int joint_index(std::string_view name) const;  // index into joints(), -1 if none
  // Joints on the path from the trunk to that foot, trunk side first (indices into joints()).
  std::span<const int> leg_joints(StepFoot foot) const;

  int trunk_body() const { return trunk_body_; }
  int foot_body(StepFoot foot) const { return foot == StepFoot::Left ? left_foot_body_ : right_foot_body_; }
  // The sole centre (on the sole's bottom) in the foot frame.
  Eigen::Vector3d sole_centre_in_foot(StepFoot foot) const { return settings_.foot(foot).sole.centre(); }
  SoleGeometry sole_geometry() const { return settings_.sole_geometry(); }

  // The ankle force/torque sensors, the trunk IMU and the floor-step box the robot layer added
  // (core/robot/robot_sensors.hpp).
  const RobotSensors& sensors() const { return sensors_; }

  double total_mass() const { return total_mass_; }
  double gravity() const { return -model_->opt.gravity[2]; }  // [m/s^2], along -z
  // qpos with the base at the MJCF's initial pose and the joints at the nominal posture.
  const Eigen::VectorXd& nominal_configuration() const { return nominal_; }

 private:
  void check_and_index();

  RobotSettings settings_;
  mjModel* model_ = nullptr;
  int base_qpos_ = -1;
  int base_dof_ = -1;
  int trunk_body_ = -1;
  int left_foot_body_ = -1;
  int right_foot_body_ = -1;
  double total_mass_ = 0.0;
  RobotSensors sensors_;
  std::vector<RobotJoint> joints_;
  std::vector<int> left_leg_;
  std::vector<int> right_leg_;
  Eigen::VectorXd nominal_;
};

}  // namespace pedilab
