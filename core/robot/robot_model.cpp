// Loads the MJCF (or URDF) named by robot.yaml and checks that the two describe the same
// free-floating robot.
#include "core/robot/robot_model.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

#include <fmt/format.h>

#include "core/robot/model_files.hpp"
#include "core/robot/urdf_model.hpp"

namespace pedilab {

namespace {

// The torque range of the one actuator on joint `j` if it is limited: gear x its force, the force of
// a gain-only actuator (a <motor>: force = gain ctrl) limited by gain x ctrlrange as well as by
// forcerange. Empty when the joint has no actuator, more than one, or an unlimited one.
std::optional<TorqueLimit> actuator_torque_limit(const mjModel* m, int j, bool urdf) {
  int a = -1;
  for (int u = 0; u < m->nu; ++u) {
    if (m->actuator_trntype[u] != mjTRN_JOINT || m->actuator_trnid[2 * u] != j) continue;
    if (a >= 0) return std::nullopt;
    a = u;
  }
  if (a < 0) return std::nullopt;
  const double gear = m->actuator_gear[6 * a];
  const double gain = m->actuator_gainprm[mjNGAIN * a];
  const bool gain_only = m->actuator_gaintype[a] == mjGAIN_FIXED && m->actuator_biastype[a] == mjBIAS_NONE &&
                         m->actuator_dyntype[a] == mjDYN_NONE && gain > 0.0;
  const bool by_ctrl = gain_only && m->actuator_ctrllimited[a];
  const bool by_force = m->actuator_forcelimited[a] != 0;
  if (!(gear > 0.0) || (!by_ctrl && !by_force)) return std::nullopt;
  double lower = -mjMAXVAL, upper = mjMAXVAL;
  bool ctrl_binds = false, force_binds = false;
  if (by_ctrl) {
    lower = gain * m->actuator_ctrlrange[2 * a];
    upper = gain * m->actuator_ctrlrange[2 * a + 1];
    ctrl_binds = true;
  }
  if (by_force) {
    const double force_lower = m->actuator_forcerange[2 * a], force_upper = m->actuator_forcerange[2 * a + 1];
    force_binds = !by_ctrl || force_lower > lower || force_upper < upper;
    ctrl_binds = by_ctrl && (lower >= force_lower || upper <= force_upper);
    lower = std::max(lower, force_lower);
    upper = std::min(upper, force_upper);
  }
  TorqueLimit limit;
  limit.lower = gear * lower;
  limit.upper = gear * upper;
  limit.source = ctrl_binds && force_binds ? "ctrlrange, forcerange" : ctrl_binds ? (urdf ? "<limit effort>" : "ctrlrange")
                                                                                  : "forcerange";
  return limit;
}

}  // namespace

double TorqueLimit::ratio(double tau) const {
  const double b = bound(tau);
  if (b > 0.0) return std::abs(tau) / b;
  return tau == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
}

std::shared_ptr<const RobotModel> RobotModel::load(const std::filesystem::path& robot_yaml,
                                                   std::vector<std::filesystem::path> package_path) {
  return std::make_shared<const RobotModel>(load_robot_settings(robot_yaml), std::move(package_path));
}

RobotModel::RobotModel(RobotSettings settings, std::vector<std::filesystem::path> package_path)
    : settings_(std::move(settings)) {
  // Either way with the robot layer's sensors (robot_sensors.hpp).
  if (is_urdf(settings_.model)) {
    urdf_.emplace().package_path = std::move(package_path);
    ConvertedUrdf converted;
    model_ = load_urdf_model(settings_, *urdf_, &converted,
                             [&](const std::string& mjcf) { return with_robot_sensors(mjcf, settings_); });
    model_files_ = std::move(converted.files);
    notes_ = std::move(converted.notes);
  } else {
    model_ = compile_mjcf_at(mjcf_with_robot_sensors(settings_), settings_.model, settings_);
    model_files_ = mjcf_files(settings_.model);
  }
  try {
    check_and_index();
    sensors_ = find_robot_sensors(model_, trunk_body_, left_foot_body_, right_foot_body_, settings_);
  } catch (...) {
    mj_deleteModel(model_);
    throw;
  }
}

RobotModel::~RobotModel() { mj_deleteModel(model_); }

int RobotModel::joint_index(std::string_view name) const {
  for (std::size_t i = 0; i < joints_.size(); ++i) {
    if (joints_[i].name == name) return static_cast<int>(i);
  }
  return -1;
}

std::span<const int> RobotModel::leg_joints(StepFoot foot) const {
  return foot == StepFoot::Left ? std::span<const int>(left_leg_) : std::span<const int>(right_leg_);
}

int RobotModel::find_body(const std::string& name, const std::string& key, RobotProblems& problems) const {
  const int id = mj_name2id(model_, mjOBJ_BODY, name.c_str());
  if (id < 0) {
    problems.add(fmt::format("{}: no body '{}' in {}", settings_.where(key), name, settings_.model.filename().string()));
  }
  return id;
}

void RobotModel::check_and_index() {
  const mjModel* m = model_;
  const std::string mjcf = settings_.model.filename().string();
  RobotProblems problems;
  trunk_body_ = find_body(settings_.trunk, "trunk", problems);
  if (trunk_body_ >= 0 && (m->body_parentid[trunk_body_] != 0 || m->body_jntnum[trunk_body_] != 1 ||
                           m->jnt_type[m->body_jntadr[trunk_body_]] != mjJNT_FREE)) {
    problems.add(fmt::format("{}: body '{}' of {} must be a child of the world with a single free joint",
                             settings_.where("trunk"), settings_.trunk, mjcf));
  }
  problems.refuse_if_any();  // everything below hangs from the trunk
  base_qpos_ = m->jnt_qposadr[m->body_jntadr[trunk_body_]];
  base_dof_ = m->jnt_dofadr[m->body_jntadr[trunk_body_]];

  for (int b = 1; b < m->nbody; ++b) {
    if (m->body_rootid[b] != trunk_body_) {
      problems.add(fmt::format("{}: body '{}' is not part of the robot under '{}'", mjcf, mj_id2name(m, mjOBJ_BODY, b),
                               settings_.trunk));
    }
    total_mass_ += m->body_mass[b];
  }
  index_joints(problems);
  check_named_joints(problems);
  index_feet(problems);
  problems.refuse_if_any();
}

void RobotModel::index_joints(RobotProblems& problems) {
  const mjModel* m = model_;
  const std::string mjcf = settings_.model.filename().string();
  for (int j = 0; j < m->njnt; ++j) {
    if (j == m->body_jntadr[trunk_body_]) continue;
    const char* name = mj_id2name(m, mjOBJ_JOINT, j);
    if (m->jnt_type[j] != mjJNT_HINGE && m->jnt_type[j] != mjJNT_SLIDE) {
      problems.add(fmt::format("{}: joint '{}': only hinge and slide joints are supported below the trunk", mjcf,
                               name ? name : "(unnamed)"));
    }
    if (!name || !*name) problems.add(fmt::format("{}: joint {} has no name", mjcf, j));
    RobotJoint joint;
    joint.name = name ? name : "";
    joint.id = j;
    joint.qpos = m->jnt_qposadr[j];
    joint.dof = m->jnt_dofadr[j];
    joint.limited = m->jnt_limited[j] != 0;
    joint.range = {m->jnt_range[2 * j], m->jnt_range[2 * j + 1]};
    if (auto own = actuator_torque_limit(m, j, is_urdf(settings_.model))) {
      joint.torque_limit = std::move(*own);
    } else if (settings_.rated_torque) {
      joint.torque_limit = {-*settings_.rated_torque, *settings_.rated_torque, "rated_torque"};
    } else {
      problems.add(fmt::format("{}: missing: joint '{}' of {} has no torque limit of its own (one actuator with a "
                               "forcerange, or a <motor> with a ctrlrange) for the torque ratios",
                               settings_.where("rated_torque"), joint.name, mjcf));
    }
    joints_.push_back(std::move(joint));
  }
}

// robot.yaml's joints by name: the nominal posture (within each joint's range), the held joints,
// the per-joint servo gains.
void RobotModel::check_named_joints(RobotProblems& problems) {
  const std::string mjcf = settings_.model.filename().string();
  nominal_ = Eigen::Map<const Eigen::VectorXd>(model_->qpos0, model_->nq);
  for (const auto& [name, angle] : settings_.nominal_posture) {
    const std::string key = "nominal_posture_deg." + name;
    const int i = joint_index(name);
    if (i < 0) {
      problems.add(fmt::format("{}: no joint '{}' in {}", settings_.where(key), name, mjcf));
      continue;
    }
    RobotJoint& joint = joints_[static_cast<std::size_t>(i)];
    if (joint.limited && !joint.range.contains(angle)) {
      problems.add(fmt::format("{}: {:.6g} rad is outside the joint range [{:.6g}, {:.6g}]", settings_.where(key), angle,
                               joint.range.lower, joint.range.upper));
    }
    joint.nominal = angle;
    nominal_(joint.qpos) = angle;
  }
  for (const std::string& name : settings_.held_joints) {
    const int i = joint_index(name);
    if (i < 0) {
      problems.add(fmt::format("{}: no joint '{}' in {}", settings_.where("held_joints." + name), name, mjcf));
      continue;
    }
    joints_[static_cast<std::size_t>(i)].held = true;
  }
  for (const auto& [name, gains] : settings_.driver.joint_servos) {
    if (joint_index(name) < 0) {
      problems.add(fmt::format("{}: no joint '{}' in {}", settings_.where("driver.joint_servos." + name), name, mjcf));
    }
  }
}

// Each foot's body and the leg's joints from the trunk to it; the soles alike.
void RobotModel::index_feet(RobotProblems& problems) {
  const mjModel* m = model_;
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const std::string side = foot == StepFoot::Left ? "left" : "right";
    const std::string key = "feet." + side + ".body";
    const int body = find_body(settings_.foot(foot).body, key, problems);
    if (body < 0) continue;
    if (body == trunk_body_) {
      problems.add(fmt::format("{}: the foot cannot be the trunk", settings_.where(key)));
      continue;
    }
    std::vector<int>& leg = foot == StepFoot::Left ? left_leg_ : right_leg_;
    for (int b = body; b != trunk_body_; b = m->body_parentid[b]) {
      for (int k = m->body_jntnum[b] - 1; k >= 0; --k) {
        const char* joint = mj_id2name(m, mjOBJ_JOINT, m->body_jntadr[b] + k);  // unnamed: refused above
        leg.push_back(joint ? joint_index(joint) : -1);
      }
    }
    std::reverse(leg.begin(), leg.end());
    (foot == StepFoot::Left ? left_foot_body_ : right_foot_body_) = body;
  }

  const SoleGeometry l = settings_.left.sole.geometry();
  const SoleGeometry r = settings_.right.sole.geometry();
  if (std::abs(l.length - r.length) > 1e-9 || std::abs(l.width - r.width) > 1e-9) {
    problems.add(fmt::format("{}: the right sole ({} x {} m) differs from the left ({} x {} m); support regions "
                             "assume one sole size",
                             settings_.where("feet.right.body"), r.length, r.width, l.length, l.width));
  }
}

}  // namespace pedilab
