#pragma once
// The robot model: an immutable MuJoCo model (MJCF, or converted from a URDF) plus its robot.yaml settings, checked once at
// load. Shared read-only between threads; each thread computes in its own RobotData.

#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include <Eigen/Core>
#include <mujoco/mujoco.h>

#include "core/geometry/support_region.hpp"
#include "core/planning/state.hpp"
#include "core/config/robot_settings.hpp"
#include "core/robot/urdf_model.hpp"
#include "core/config/robot_problems.hpp"
#include "core/robot/robot_sensors.hpp"

namespace pedilab {

// The torque a joint's actuator can apply [N m] and which setting says so: its own limit from the
// model where it has one, robot.yaml's rated_torque where not (RobotModel::load).
struct TorqueLimit {
  double lower = 0.0;  // [N m], <= 0
  double upper = 0.0;  // [N m], >= 0
  // What limits it: "forcerange" (gear x forcerange: a position servo, or any actuator with a bias),
  // "ctrlrange" (gear x gain x ctrlrange: a <motor>), "ctrlrange, forcerange" (a motor with both, each
  // binding on one side), "<limit effort>" (a URDF joint's, which is its motor's ctrlrange) or
  // "rated_torque" (robot.yaml's, for a joint with no single limited actuator).
  std::string source;

  // The bound on tau's side, as a magnitude.
  double bound(double tau) const { return tau >= 0.0 ? upper : -lower; }
  // |tau| against the bound on its side: 1 at the limit (infinite for a torque the actuator cannot
  // apply at all).
  double ratio(double tau) const;
};

// One actuated one-degree-of-freedom joint (hinge or slide), in the MJCF's order.
struct RobotJoint {
  std::string name;
  int id = -1;              // MuJoCo joint id
  int qpos = -1;            // index into qpos
  int dof = -1;             // index into qvel / qacc / generalized forces
  bool limited = false;
  Range range;              // [rad] (or [m] for a slide), meaningful when limited
  double nominal = 0.0;     // the nominal posture
  TorqueLimit torque_limit;
  bool held = false;        // kept at the nominal posture by the walking IK
};

class RobotModel {
 public:
  // Reads robot.yaml, then the MJCF or URDF it names (path relative to the yaml); a URDF's
  // package:// meshes are looked up in `package_path`, then PEDILAB_PACKAGE_PATH (package_path.hpp).
  // Throws ConfigError naming the file, the key and the value on any mismatch, and for a joint with
  // no torque limit of its own when robot.yaml gives no rated_torque.
  static std::shared_ptr<const RobotModel> load(const std::filesystem::path& robot_yaml,
                                                std::vector<std::filesystem::path> package_path = {});

  explicit RobotModel(RobotSettings settings, std::vector<std::filesystem::path> package_path = {});
  ~RobotModel();
  RobotModel(const RobotModel&) = delete;
  RobotModel& operator=(const RobotModel&) = delete;

  const mjModel* mj() const { return model_; }
  const RobotSettings& settings() const { return settings_; }
  // Every file the model was read from, absolute: the MJCF and what it includes and reads
  // (model_files.hpp), or the URDF and the mesh files its geometry resolved to (visual ones too).
  std::span<const std::filesystem::path> model_files() const { return model_files_; }
  // One line per URDF link whose collision meshes were dropped, and why (urdf_model.hpp).
  std::span<const std::string> notes() const { return notes_; }
  // How the URDF was converted (its package path, the meshes MuJoCo refused), for the renderer's
  // copy; nullptr for an MJCF.
  const UrdfConversionOptions* urdf_conversion() const { return urdf_ ? &*urdf_ : nullptr; }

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
  // Checks the model against its settings, every problem at once (RobotRefused), and indexes it.
  void check_and_index();
  void index_joints(RobotProblems& problems);
  void check_named_joints(RobotProblems& problems);
  void index_feet(RobotProblems& problems);
  // The body named `name` (robot.yaml's `key`), or -1 with the problem added.
  int find_body(const std::string& name, const std::string& key, RobotProblems& problems) const;

  RobotSettings settings_;
  std::optional<UrdfConversionOptions> urdf_;
  std::vector<std::filesystem::path> model_files_;
  std::vector<std::string> notes_;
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
