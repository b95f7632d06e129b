// MujocoRobot::perturb: a trial's perturbation onto the robot's own model, rebuilt from the shared
// model each time (so one perturbation replaces the last), with MuJoCo's derived constants redone
// after the masses change.
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "core/driver/mujoco_robot.hpp"

namespace pedilab {

namespace {

void check_perturbation(const ModelPerturbation& p, const mjModel* m, double max_latency) {
  const int links = m->nbody - 1;
  if (!p.mass_scale.empty() && static_cast<int>(p.mass_scale.size()) != links) {
    throw std::invalid_argument(fmt::format("perturbation mass_scale: {} factors, the robot has {} links (bodies 1..{})",
                                            p.mass_scale.size(), links, links));
  }
  for (std::size_t i = 0; i < p.mass_scale.size(); ++i) {
    if (!(p.mass_scale[i] > 0.0) || !std::isfinite(p.mass_scale[i])) {
      const char* name = mj_id2name(m, mjOBJ_BODY, static_cast<int>(i) + 1);
      throw std::invalid_argument(fmt::format("perturbation mass_scale[{}] (body '{}'): must be a positive number, got {}",
                                              i, name ? name : "?", p.mass_scale[i]));
    }
  }
  if (!p.trunk_com_offset.allFinite()) {
    throw std::invalid_argument(fmt::format("perturbation trunk_com_offset: must be finite, got ({}, {})",
                                            p.trunk_com_offset.x(), p.trunk_com_offset.y()));
  }
  if (p.friction && (!(*p.friction > 0.0) || !std::isfinite(*p.friction))) {
    throw std::invalid_argument(fmt::format("perturbation friction: must be a positive number, got {}", *p.friction));
  }
  if (!(p.servo_gain_scale > 0.0) || !std::isfinite(p.servo_gain_scale)) {
    throw std::invalid_argument(
        fmt::format("perturbation servo_gain_scale: must be a positive number, got {}", p.servo_gain_scale));
  }
  if (!(p.latency >= 0.0 && p.latency <= max_latency)) {
    throw std::invalid_argument(
        fmt::format("perturbation latency: must be in [0, {}] s (the driver's max_latency), got {}", max_latency, p.latency));
  }
}

}  // namespace

void MujocoRobot::perturb(const ModelPerturbation& p) {
  check_perturbation(p, m_, settings_.max_latency);
  apply(p);
  try {
    check_servo_stability(p.servo_gain_scale);
  } catch (...) {
    apply(ModelPerturbation{});
    perturbation_ = ModelPerturbation{};
    reset(model_->nominal_configuration());
    throw;
  }
  perturbation_ = p;
  reset(model_->nominal_configuration());
}

void MujocoRobot::apply(const ModelPerturbation& p) {
  mj_copyModel(m_, model_->mj());  // into the existing buffer: no allocation
  configure_contacts();

  bool inertial = false;
  for (std::size_t i = 0; i < p.mass_scale.size(); ++i) {
    const double s = p.mass_scale[i];
    const int b = static_cast<int>(i) + 1;
    m_->body_mass[b] *= s;
    for (int k = 0; k < 3; ++k) m_->body_inertia[3 * b + k] *= s;
    inertial = inertial || s != 1.0;
  }
  if (!p.trunk_com_offset.isZero(0.0)) {
    mjtNum* ipos = m_->body_ipos + 3 * model_->trunk_body();  // the trunk frame's
    ipos[0] += p.trunk_com_offset.x();
    ipos[1] += p.trunk_com_offset.y();
    inertial = true;
  }
  // The subtree masses (the COM divides by them), the constraint solver's inverse weights and the
  // model's mean inertia follow from the masses: MuJoCo recomputes them at the reference posture.
  if (inertial) mj_setConst(m_, d_);

  if (p.friction) {
    for (int g = 0; g < m_->ngeom; ++g) {
      if (geom_role_[static_cast<std::size_t>(g)] != kBodyGeom) m_->geom_friction[3 * g] = *p.friction;
    }
  }
  // Both kinds alike: a motor's PD gains, or a position servo's actuator gains (the copy above
  // restored the model's).
  servos_ = robot_servos_;  // same size: no allocation
  for (JointServo& servo : servos_) {
    servo.kp *= p.servo_gain_scale;
    servo.kd *= p.servo_gain_scale;
    write_actuator_gains(m_, servo);
  }
}

void MujocoRobot::check_servo_stability(double gain_scale) {
  // The joint inertias of the (perturbed) free-floating robot at the nominal posture, as the
  // stability reduction took them on the robot as modelled.
  Eigen::Map<Eigen::VectorXd>(d_->qpos, m_->nq) = model_->nominal_configuration();
  mj_fwdPosition(m_, d_);
  const double h = settings_.timestep;
  const auto joints = model_->joints();
  for (std::size_t j = 0; j < joints.size(); ++j) {
    const JointServo& servo = servos_[j];
    const double inertia = d_->qM[m_->dof_Madr[joints[j].dof]];
    const double load = (h * h * servo.kp + 2.0 * h * servo.kd) / inertia;
    if (!(load < 4.0)) {
      throw std::invalid_argument(fmt::format(
          "perturbation servo_gain_scale {}: joint '{}' ({}, kp {:.4g}, kd {:.4g}, inertia {:.4g} kg m^2) would be "
          "unstable at the {} s timestep: h^2 kp / I + 2 h kd / I = {:.3g} >= 4",
          gain_scale, joints[j].name, to_string(servo.kind), servo.kp, servo.kd, inertia, h, load));
    }
  }
}

}  // namespace pedilab
