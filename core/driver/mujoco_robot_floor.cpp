// MujocoRobot's floor perturbations: the floor plane tilted about a horizontal axis, a box step on
// it (the model's floor-step geom, disabled otherwise), and the robot set down on a tilted floor.
#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "core/driver/mujoco_robot.hpp"

namespace pedilab {

namespace {

// Below the floor plane, the step reaches this far: its bottom face never shows.
constexpr double kStepFooting = 0.01;  // [m]

}  // namespace

void MujocoRobot::configure_floor(const ModelPerturbation& p) {
  if (p.floor_tilt != 0.0) {
    const Eigen::Vector3d axis(std::cos(p.floor_tilt_axis), std::sin(p.floor_tilt_axis), 0.0);
    mjtNum* q = m_->geom_quat + 4 * floor_geom_;
    const Eigen::Quaterniond level(q[0], q[1], q[2], q[3]);
    const Eigen::Quaterniond tilted = Eigen::Quaterniond(Eigen::AngleAxisd(p.floor_tilt, axis)) * level;
    q[0] = tilted.w();
    q[1] = tilted.x();
    q[2] = tilted.y();
    q[3] = tilted.z();
    m_->geom_sameframe[floor_geom_] = 0;  // MuJoCo copies the body's frame to a "same frame" geom
  }
  const int step = model_->sensors().floor_step_geom;
  if (!p.floor_step) {
    m_->geom_contype[step] = 0;
    m_->geom_conaffinity[step] = 0;
    return;
  }
  // A floor geom like the plane (configure_contacts gave it the floor's friction and softness).
  const FloorStep& box = *p.floor_step;
  const Eigen::Vector3d half(0.5 * (box.max.x() - box.min.x()), 0.5 * (box.max.y() - box.min.y()),
                             0.5 * (box.height + kStepFooting));
  mjtNum* pos = m_->geom_pos + 3 * step;
  pos[0] = 0.5 * (box.min.x() + box.max.x());
  pos[1] = 0.5 * (box.min.y() + box.max.y());
  pos[2] = ground_height_ + box.height - half.z();
  for (int k = 0; k < 3; ++k) m_->geom_size[3 * step + k] = half(k);
  m_->geom_rbound[step] = half.norm();  // the collision's bounding sphere
  m_->geom_contype[step] = m_->geom_contype[floor_geom_];
  m_->geom_conaffinity[step] = m_->geom_conaffinity[floor_geom_];
}

void MujocoRobot::set_down_on_floor() {
  // The lowest sole corner onto the plane (the others above it), the base moved along z.
  mj_kinematics(m_, d_);
  const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> floor(d_->geom_xmat + 9 * floor_geom_);
  const Eigen::Vector3d normal = floor.col(2);
  const Eigen::Map<const Eigen::Vector3d> origin(d_->geom_xpos + 3 * floor_geom_);
  double lowest = INFINITY;
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const SoleRectangle& sole = model_->settings().foot(foot).sole;
    const int body = model_->foot_body(foot);
    const Eigen::Map<const Eigen::Vector3d> position(d_->xpos + 3 * body);
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> rotation(d_->xmat + 9 * body);
    for (double x : {sole.x.lower, sole.x.upper}) {
      for (double y : {sole.y.lower, sole.y.upper}) {
        const Eigen::Vector3d corner = position + rotation * Eigen::Vector3d(x, y, sole.z);
        lowest = std::min(lowest, normal.dot(corner - origin));
      }
    }
  }
  d_->qpos[model_->base_qpos() + 2] -= lowest / normal.z();
}

}  // namespace pedilab
