// MujocoRobot's simulation model: its copy of the robot's MJCF with the driver's timestep, the
// floor, sole friction and contact softness, the collision filter, and each joint's servo (its
// actuator, torque limits and gains). The settings themselves: driver_defaults.cpp.
#include "core/driver/mujoco_robot.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "core/driver/drivable_check.hpp"

namespace pedilab {

void check_mujoco_robot_settings(const MujocoRobotSettings& s) {
  const auto positive = [](double v, const std::string& name) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(fmt::format("driver setting {}: must be a positive number, got {}", name, v));
    }
  };
  const auto non_negative = [](double v, const std::string& name) {
    if (!(v >= 0.0) || !std::isfinite(v)) {
      throw std::invalid_argument(fmt::format("driver setting {}: must be >= 0, got {}", name, v));
    }
  };
  positive(s.timestep, "timestep");
  if (s.substeps < 1) throw std::invalid_argument(fmt::format("driver setting substeps: must be >= 1, got {}", s.substeps));
  for (const MotorGains& g : s.motor_gains) {
    non_negative(g.gains.kp, "motor_gains." + g.joint + ".kp");
    non_negative(g.gains.kd, "motor_gains." + g.joint + ".kd");
  }
  positive(s.friction, "friction");
  non_negative(s.torsional_friction, "torsional_friction");
  if (!(s.contact_time_constant >= 2.0 * s.timestep) || !std::isfinite(s.contact_time_constant)) {
    throw std::invalid_argument(fmt::format("driver setting contact_time_constant: must be at least two timesteps ({} s), got {}",
                                            2.0 * s.timestep, s.contact_time_constant));
  }
  positive(s.contact_damping_ratio, "contact_damping_ratio");
  positive(s.contact_threshold_share, "contact_threshold_share");
  positive(s.max_speed, "max_speed");
  non_negative(s.max_latency, "max_latency");
  if (!(s.stability_share > 0.0 && s.stability_share < 1.0)) {
    throw std::invalid_argument(fmt::format("driver setting stability_share: must be in (0, 1), got {}", s.stability_share));
  }
}

void MujocoRobot::configure_contacts() {
  // Rerun on every perturbation: nothing allocates but the refusals' messages.
  const auto mjcf = [&] { return model_->settings().model.filename().string(); };
  const MujocoRobotSettings& driver = settings_;
  m_->opt.timestep = driver.timestep;

  // The limb (child of the trunk) each foot hangs from: its subtree is that leg.
  const auto leg_root = [&](StepFoot foot) {
    int b = model_->foot_body(foot);
    while (m_->body_parentid[b] != model_->trunk_body()) b = m_->body_parentid[b];
    return b;
  };
  const int left_leg = leg_root(StepFoot::Left), right_leg = leg_root(StepFoot::Right);
  const auto in_subtree = [&](int body, int root) {
    for (int b = body; b > 0; b = m_->body_parentid[b]) {
      if (b == root) return true;
    }
    return false;
  };
  // Collision bits (MuJoCo collides two geoms if either's contype meets the other's conaffinity):
  // everything touches the floor, and the legs touch each other (a swing foot striking the support
  // leg); links of one leg, the arms and the trunk do not collide among themselves (the IK holds
  // the arms and the trunk clear), which halves the collision cost.
  constexpr int kFloorBit = 1, kLeftLegBit = 2, kRightLegBit = 4;

  // The floor: the world body's plane, level. Its geoms and both soles get the foot friction.
  const int condim = driver.torsional_friction > 0.0 ? 4 : 3;
  geom_role_.assign(static_cast<std::size_t>(m_->ngeom), kBodyGeom);
  for (int g = 0; g < m_->ngeom; ++g) {
    const int body = m_->geom_bodyid[g];
    if (body == 0) {
      m_->geom_contype[g] = kFloorBit;
      m_->geom_conaffinity[g] = kFloorBit;
    } else if (in_subtree(body, left_leg)) {
      m_->geom_contype[g] = kLeftLegBit;
      m_->geom_conaffinity[g] = kFloorBit | kRightLegBit;
    } else if (in_subtree(body, right_leg)) {
      m_->geom_contype[g] = kRightLegBit;
      m_->geom_conaffinity[g] = kFloorBit | kLeftLegBit;
    } else {
      m_->geom_contype[g] = 0;
      m_->geom_conaffinity[g] = kFloorBit;
    }
    GeomRole role = kBodyGeom;
    if (body == 0) {
      role = kFloorGeom;
    } else if (body == model_->foot_body(StepFoot::Left)) {
      role = kLeftSoleGeom;
    } else if (body == model_->foot_body(StepFoot::Right)) {
      role = kRightSoleGeom;
    }
    geom_role_[static_cast<std::size_t>(g)] = role;
    if (role != kBodyGeom) {
      m_->geom_friction[3 * g] = driver.friction;
      m_->geom_friction[3 * g + 1] = driver.torsional_friction;
      m_->geom_condim[g] = condim;
      m_->geom_solref[mjNREF * g] = driver.contact_time_constant;
      m_->geom_solref[mjNREF * g + 1] = driver.contact_damping_ratio;
    }
  }
  // An explicit <pair> of a sole and the floor replaces MuJoCo's combination of the two: it gets
  // the same settings.
  for (int p = 0; p < m_->npair; ++p) {
    const GeomRole role1 = geom_role_[static_cast<std::size_t>(m_->pair_geom1[p])];
    const GeomRole role2 = geom_role_[static_cast<std::size_t>(m_->pair_geom2[p])];
    if (role1 == kBodyGeom || role2 == kBodyGeom || (role1 == kFloorGeom) == (role2 == kFloorGeom)) continue;
    mjtNum* f = m_->pair_friction + 5 * p;
    f[0] = f[1] = driver.friction;
    f[2] = driver.torsional_friction;
    m_->pair_dim[p] = condim;
    m_->pair_solref[mjNREF * p] = driver.contact_time_constant;
    m_->pair_solref[mjNREF * p + 1] = driver.contact_damping_ratio;
  }
  std::string floor_problem;  // checked at load too (drivable_check.hpp)
  const int floor = level_floor_plane(m_, mjcf(), floor_problem);
  if (floor < 0) throw ConfigError(floor_problem);
  floor_geom_ = floor;
  ground_height_ = m_->geom_pos[3 * floor + 2];
  contact_threshold_ = settings_.contact_threshold_share * model_->total_mass() * model_->gravity();
}

void MujocoRobot::configure_servos() {
  const std::string mjcf = model_->settings().model.filename().string();
  const auto joints = model_->joints();
  robot_servos_.clear();
  for (const RobotJoint& joint : joints) {
    JointServo servo = read_joint_servo(m_, joint, mjcf);
    const MotorGains* gains = settings_.gains_of(joint.name);
    if (const std::string problem = servo_gains_problem(m_, joint, servo, gains, mjcf); !problem.empty()) {
      throw std::invalid_argument(problem);
    }
    if (servo.kind == ServoKind::TorqueMotor) {
      servo.kp = gains->gains.kp;
      servo.kd = gains->gains.kd;
    }
    robot_servos_.push_back(servo);
  }

  // Gains reduced where the explicit loop would be unstable: h^2 kp / I + 2 h kd / I < 4. A position
  // servo's actuator is as explicit as the driver's PD (MuJoCo evaluates its bias from the step's
  // start state), so the same bound holds for both kinds.
  mjData* nominal = mj_makeData(m_);
  if (!nominal) throw std::bad_alloc();
  Eigen::Map<Eigen::VectorXd>(nominal->qpos, m_->nq) = model_->nominal_configuration();
  mj_fwdPosition(m_, nominal);
  const double h = settings_.timestep;
  for (std::size_t j = 0; j < joints.size(); ++j) {
    JointServo& servo = robot_servos_[j];
    const double inertia = nominal->qM[m_->dof_Madr[joints[j].dof]];
    const double load = (h * h * servo.kp + 2.0 * h * servo.kd) / inertia;
    const double scale = load > 0.0 ? std::min(1.0, 4.0 * settings_.stability_share / load) : 1.0;
    servo.kp *= scale;
    servo.kd *= scale;
  }
  mj_deleteData(nominal);
  servos_ = robot_servos_;
  for (const JointServo& servo : servos_) write_actuator_gains(m_, servo);
}

}  // namespace pedilab
