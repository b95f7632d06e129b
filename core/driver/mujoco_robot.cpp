// MujocoRobot: reset, the servo loop, the floor's wrench on the robot, the divergence guard and
// the measurements (the sensed ones through SensorReadout).
#include "core/driver/mujoco_robot.hpp"

#include <algorithm>
#include <cmath>
#include <new>
#include <stdexcept>

#include <fmt/format.h>

namespace pedilab {

namespace {

const MujocoRobotSettings& checked(const MujocoRobotSettings& settings) {
  check_mujoco_robot_settings(settings);
  return settings;
}

}  // namespace

MujocoRobot::MujocoRobot(std::shared_ptr<const RobotModel> model)
    : MujocoRobot(model, mujoco_robot_settings_for(*model)) {}

MujocoRobot::MujocoRobot(std::shared_ptr<const RobotModel> model, const MujocoRobotSettings& settings)
    : model_(std::move(model)),
      settings_(checked(settings)),
      references_(static_cast<Eigen::Index>(model_->joints().size()), settings_.max_latency, settings_.timestep),
      sensors_(model_->sensors(), settings_.control_period(), settings_.max_latency) {
  m_ = mj_copyModel(nullptr, model_->mj());
  if (!m_) throw std::bad_alloc();
  d_ = mj_makeData(m_);
  scratch_ = d_ ? mj_makeData(m_) : nullptr;
  if (!scratch_) {
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw std::bad_alloc();
  }
  try {
    configure_contacts();
    configure_floor(ModelPerturbation{});
    configure_servos();
  } catch (...) {
    mj_deleteData(scratch_);
    mj_deleteData(d_);
    mj_deleteModel(m_);
    throw;
  }
  const auto n = static_cast<Eigen::Index>(model_->joints().size());
  servo_position_ = Eigen::VectorXd::Zero(n);
  servo_velocity_ = Eigen::VectorXd::Zero(n);
  torque_sum_ = Eigen::VectorXd::Zero(n);
  measurement_.joint_positions = Eigen::VectorXd::Zero(n);
  measurement_.joint_velocities = Eigen::VectorXd::Zero(n);
  measurement_.joint_torques = Eigen::VectorXd::Zero(n);
  reset(model_->nominal_configuration());
}

MujocoRobot::~MujocoRobot() {
  mj_deleteData(scratch_);
  mj_deleteData(d_);
  mj_deleteModel(m_);
}

void MujocoRobot::reset(const Eigen::Ref<const Eigen::VectorXd>& qpos) {
  if (qpos.size() != m_->nq) {
    throw std::invalid_argument(fmt::format("reset: qpos has {} entries, the model {}", qpos.size(), m_->nq));
  }
  if (!qpos.allFinite()) throw std::invalid_argument("reset: qpos is not finite");
  mj_resetData(m_, d_);
  Eigen::Map<Eigen::VectorXd>(d_->qpos, m_->nq) = qpos;
  if (perturbation_.floor_tilt != 0.0) set_down_on_floor();
  const auto joints = model_->joints();
  for (std::size_t j = 0; j < joints.size(); ++j) servo_position_(static_cast<Eigen::Index>(j)) = qpos(joints[j].qpos);
  servo_velocity_.setZero();
  references_.clear();
  // The posture as if commanded before any latency reaches back: held until the first command
  // reaches the servos.
  references_.push(d_->time - settings_.max_latency - settings_.timestep, servo_position_, servo_velocity_);
  mj_step1(m_, d_);
  check_state();
  clear_period_sums();
  sense_at_rest();
  measure();
}

void MujocoRobot::sense_at_rest() {
  // The acceleration-stage sensors need a whole forward pass: on a copy, so that d_ goes on exactly
  // as without sensors.
  mj_copyData(scratch_, m_, d_);
  mj_forward(m_, scratch_);
  sensors_.reset(m_, scratch_);
}

void MujocoRobot::clear_period_sums() {
  force_sum_.setZero();
  moment_sum_.setZero();
  left_fz_sum_ = right_fz_sum_ = 0.0;
  for (int f = 0; f < 2; ++f) foot_force_sum_[f].setZero(), foot_moment_sum_[f].setZero();
  torque_sum_.setZero();
  off_sole_body_ = -1;
  self_contact_ = false;
}

void MujocoRobot::command(const Eigen::Ref<const Eigen::VectorXd>& position,
                          const Eigen::Ref<const Eigen::VectorXd>& velocity) {
  if (position.size() != servo_position_.size() || velocity.size() != servo_velocity_.size()) {
    throw std::invalid_argument(fmt::format("command: {} joints expected, got {} positions and {} velocities",
                                            servo_position_.size(), position.size(), velocity.size()));
  }
  if (!position.allFinite() || !velocity.allFinite()) {
    throw std::invalid_argument(fmt::format("command at t = {} s: a joint reference is not finite", d_->time));
  }
  references_.push(d_->time, position, velocity);
}

void MujocoRobot::set_external_force(const Eigen::Vector3d& force) {
  if (!force.allFinite()) throw std::invalid_argument("external force: not finite");
  mjtNum* f = d_->xfrc_applied + 6 * model_->trunk_body();
  for (int i = 0; i < 3; ++i) f[i] = force(i);
}

void MujocoRobot::servo() {
  const auto joints = model_->joints();
  references_.at(d_->time - perturbation_.latency, servo_position_, servo_velocity_);
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    const JointServo& s = servos_[j];
    switch (s.kind) {
      case ServoKind::TorqueMotor: {
        const double q = d_->qpos[joints[j].qpos];
        const double qd = d_->qvel[joints[j].dof];
        const double tau = std::clamp(s.kp * (servo_position_(i) - q) + s.kd * (servo_velocity_(i) - qd), s.tau_lower,
                                      s.tau_upper);
        d_->ctrl[s.actuator] = tau / s.gear;
        break;
      }
      case ServoKind::PositionServo:
        // Velocity feed-forward through the servo's own loop: its force is kp (ctrl - gear q) - kv gear qd
        // (actuator units), so ctrl = gear (q_ref + (kv/kp) qd_ref) gives the joint
        // kp (q_ref - q) + kd (qd_ref - qd) in joint-space gains, the motor path's PD exactly; the
        // gains stay the model's. MuJoCo clamps ctrl to its ctrlrange and the force to forcerange.
        d_->ctrl[s.actuator] = s.gear * (servo_position_(i) + s.kd / s.kp * servo_velocity_(i));
        break;
    }
  }
}

void MujocoRobot::accumulate_torques() {
  // The actuator forces mj_step2 applied in the step just taken (both kinds: what MuJoCo applied).
  for (std::size_t j = 0; j < servos_.size(); ++j) {
    const JointServo& s = servos_[j];
    torque_sum_(static_cast<Eigen::Index>(j)) += s.gear * d_->actuator_force[s.actuator];
  }
}

void MujocoRobot::accumulate_contacts() {
  for (int i = 0; i < d_->ncon; ++i) {
    const mjContact& c = d_->contact[i];
    const GeomRole role1 = geom_role_[static_cast<std::size_t>(c.geom1)];
    const GeomRole role2 = geom_role_[static_cast<std::size_t>(c.geom2)];
    if ((role1 == kFloorGeom) == (role2 == kFloorGeom)) {
      if (role1 != kFloorGeom) self_contact_ = true;
      continue;
    }
    mjtNum local[6];
    mj_contactForce(m_, d_, i, local);
    // The contact frame's rows are the normal (from geom1 to geom2) and two tangents; the force is
    // the one geom1 exerts on geom2.
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    for (int r = 0; r < 3; ++r) force += local[r] * Eigen::Map<const Eigen::Vector3d>(c.frame + 3 * r);
    const bool robot_is_second = role1 == kFloorGeom;
    if (!robot_is_second) force = -force;
    const GeomRole robot_role = robot_is_second ? role2 : role1;
    const Eigen::Map<const Eigen::Vector3d> point(c.pos);
    force_sum_ += force;
    moment_sum_ += point.cross(force);
    if (robot_role == kLeftSoleGeom) {
      left_fz_sum_ += force.z();
      foot_force_sum_[0] += force;
      foot_moment_sum_[0] += point.cross(force);
    } else if (robot_role == kRightSoleGeom) {
      right_fz_sum_ += force.z();
      foot_force_sum_[1] += force;
      foot_moment_sum_[1] += point.cross(force);
    } else if (off_sole_body_ < 0) {
      off_sole_body_ = m_->geom_bodyid[robot_is_second ? c.geom2 : c.geom1];
    }
  }
}

void MujocoRobot::check_state() const {
  for (int w : {mjWARN_BADQPOS, mjWARN_BADQVEL, mjWARN_BADQACC}) {
    if (d_->warning[w].number > 0) {
      throw SimulationDiverged(fmt::format("the simulation diverged: MuJoCo found a bad {} at dof {} (and reset it)",
                                           w == mjWARN_BADQPOS ? "qpos" : w == mjWARN_BADQVEL ? "qvel" : "qacc",
                                           d_->warning[w].lastinfo));
    }
  }
  for (int w : {mjWARN_CONTACTFULL, mjWARN_CNSTRFULL}) {
    if (d_->warning[w].number > 0) {
      throw SimulationDiverged(fmt::format("t = {:.4f} s: MuJoCo ran out of {} space", d_->time,
                                           w == mjWARN_CONTACTFULL ? "contact" : "constraint"));
    }
  }
  for (int i = 0; i < m_->nq; ++i) {
    if (!std::isfinite(d_->qpos[i])) {
      throw SimulationDiverged(fmt::format("t = {:.4f} s: the simulation diverged: qpos[{}] is {}", d_->time, i, d_->qpos[i]));
    }
  }
  for (int i = 0; i < m_->nv; ++i) {
    if (!(std::abs(d_->qvel[i]) <= settings_.max_speed)) {
      throw SimulationDiverged(fmt::format("t = {:.4f} s: the simulation diverged: qvel[{}] = {} beyond max_speed {}",
                                           d_->time, i, d_->qvel[i], settings_.max_speed));
    }
  }
}

void MujocoRobot::step() {
  clear_period_sums();
  for (int s = 0; s < settings_.substeps; ++s) {
    servo();
    mj_step2(m_, d_);
    check_state();
    accumulate_torques();
    accumulate_contacts();
    sensors_.accumulate(m_, d_);  // at the state this step started from, as the contact forces
    mj_step1(m_, d_);  // the new state's kinematics and contacts, for the next servo step and the measurement
    check_state();
  }
  measure();
}

void MujocoRobot::measure() {
  RobotMeasurement& out = measurement_;
  const int trunk = model_->trunk_body();
  out.time = d_->time;
  mj_subtreeVel(m_, d_);
  out.com.position = Eigen::Map<const Eigen::Vector3d>(d_->subtree_com + 3 * trunk);
  out.com.velocity = Eigen::Map<const Eigen::Vector3d>(d_->subtree_linvel + 3 * trunk);
  const mjtNum* base = d_->qpos + model_->base_qpos();
  out.base_position = Eigen::Map<const Eigen::Vector3d>(base);
  out.base_orientation = Eigen::Quaterniond(base[3], base[4], base[5], base[6]);
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const int body = model_->foot_body(foot);
    const Eigen::Map<const Eigen::Vector3d> origin(d_->xpos + 3 * body);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d_->xmat + 9 * body);
    FootMeasurement& f = foot == StepFoot::Left ? out.left : out.right;
    f.sole_centre = origin + rotation * model_->sole_centre_in_foot(foot);
    f.yaw = std::atan2(rotation(1, 0), rotation(0, 0));
    const int k = foot == StepFoot::Left ? 0 : 1;
    f.wrench.position = f.sole_centre;
    f.wrench.force = foot_force_sum_[k] / settings_.substeps;
    f.wrench.torque = foot_moment_sum_[k] / settings_.substeps - f.sole_centre.cross(f.wrench.force);
  }
  const double share = 1.0 / settings_.substeps;
  out.left.normal_force = share * left_fz_sum_;
  out.right.normal_force = share * right_fz_sum_;
  const Eigen::Vector3d force = share * force_sum_;
  const Eigen::Vector3d moment = share * moment_sum_;
  out.normal_force = force.z();
  out.zmp_defined = force.z() > contact_threshold_;
  if (out.zmp_defined) {
    // The point on the floor (z = h) about which the floor's horizontal moment vanishes.
    const double h = ground_height_;
    out.zmp = {(h * force.x() - moment.y()) / force.z(), (moment.x() + h * force.y()) / force.z()};
  } else {
    out.zmp.setZero();
  }
  const auto joints = model_->joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const auto i = static_cast<Eigen::Index>(j);
    out.joint_positions(i) = d_->qpos[joints[j].qpos];
    out.joint_velocities(i) = d_->qvel[joints[j].dof];
  }
  out.joint_torques = share * torque_sum_;
  out.off_sole_contact_body = off_sole_body_;
  out.self_contact = self_contact_;
  sensors_.finish(m_, d_, d_->time, ground_height_, contact_threshold_, out);
}

}  // namespace pedilab
