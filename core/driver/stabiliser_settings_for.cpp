#include "core/driver/stabiliser_settings_for.hpp"

#include <algorithm>
#include <cmath>
#include <memory>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"

namespace pedilab {

namespace {

struct DataDeleter {
  void operator()(mjData* d) const { mj_deleteData(d); }
};

}  // namespace

StabiliserSettings stabiliser_settings_for(const MujocoRobot& robot) {
  const RobotModel& model = robot.model();
  const mjModel* m = robot.mj_model();
  std::unique_ptr<mjData, DataDeleter> d(mj_makeData(m));
  const Eigen::VectorXd q = model.nominal_configuration();
  for (int i = 0; i < m->nq; ++i) d->qpos[i] = q(i);
  mj_kinematics(m, d.get());
  mj_comPos(m, d.get());

  StabiliserSettings s;
  s.mass = model.total_mass();
  s.gravity = model.gravity();
  s.ground_height = robot.ground_height();
  s.control_period = robot.control_period();
  s.sole = model.settings().sole_geometry();
  // The COM above the lower sole at the nominal posture (both soles level at zero height there).
  const int trunk = model.trunk_body();
  double sole_z = HUGE_VAL;
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const int body = model.foot_body(foot);
    const Eigen::Map<const Eigen::Vector3d> origin(d->xpos + 3 * body);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d->xmat + 9 * body);
    sole_z = std::min(sole_z, (origin + rotation * model.sole_centre_in_foot(foot)).z());
  }
  s.com_height = d->subtree_com[3 * trunk + 2] - sole_z;

  const auto joints = model.joints();
  const auto& servos = robot.servos();
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const std::size_t f = foot_index(foot);
    const int foot_body = model.foot_body(foot);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> foot_rotation(d->xmat + 9 * foot_body);
    const Eigen::Vector3d sole = Eigen::Map<const Eigen::Vector3d>(d->xpos + 3 * foot_body) +
                                 foot_rotation * model.sole_centre_in_foot(foot);
    int roll = -1, pitch = -1;
    Eigen::Vector3d anchor_sum = Eigen::Vector3d::Zero();
    for (int body = foot_body; body > 0 && body != trunk && (roll < 0 || pitch < 0); body = m->body_parentid[body]) {
      for (int k = 0; k < m->body_jntnum[body]; ++k) {
        const int jnt = m->body_jntadr[body] + k;
        if (m->jnt_type[jnt] != mjJNT_HINGE) continue;
        const Eigen::Map<const Eigen::Vector3d> axis(d->xaxis + 3 * jnt);
        if (std::abs(axis.z()) > 0.5) continue;  // a yaw joint
        int& slot = std::abs(axis.x()) > std::abs(axis.y()) ? roll : pitch;
        if (slot >= 0) continue;
        slot = jnt;
        anchor_sum += Eigen::Map<const Eigen::Vector3d>(d->xanchor + 3 * jnt);
      }
    }
    if (roll < 0 || pitch < 0) {
      throw ConfigError(fmt::format("{}: feet.{}.body '{}': no ankle roll and pitch hinges found between the foot and "
                                    "the trunk (a stabiliser needs them)",
                                    model.settings().file.string(), foot == StepFoot::Left ? "left" : "right",
                                    model.settings().foot(foot).body));
    }
    s.ankle_from_sole[f] = foot_rotation.transpose() * (0.5 * anchor_sum - sole);
    const auto servo_of = [&](int jnt) -> const JointServo& {
      for (std::size_t j = 0; j < joints.size(); ++j) {
        if (joints[j].id == jnt) return servos[j];
      }
      throw ConfigError(fmt::format("{}: ankle joint {} has no servo", model.settings().file.string(), jnt));
    };
    const JointServo& r = servo_of(roll);
    const JointServo& p = servo_of(pitch);
    s.ankle_limits[f] = {std::min(-r.tau_lower, r.tau_upper), std::min(-p.tau_lower, p.tau_upper)};
    s.ankle_stiffness[f] = {r.kp, p.kp};
  }
  check_stabiliser_settings(s);
  return s;
}

}  // namespace pedilab
