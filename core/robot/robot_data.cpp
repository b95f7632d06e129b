// RobotData: mjData ownership and the kinematic read-outs of the whole-body algorithms.
#include "core/robot/robot_data.hpp"

#include <new>

#include <Eigen/Geometry>

namespace pedilab {

RobotData::RobotData(std::shared_ptr<const RobotModel> model) : model_(std::move(model)) {
  data_ = mj_makeData(model_->mj());
  if (!data_) throw std::bad_alloc();
  mj_resetData(model_->mj(), data_);
}

RobotData::~RobotData() { mj_deleteData(data_); }

void RobotData::update_kinematics() {
  mj_kinematics(model_->mj(), data_);
  mj_comPos(model_->mj(), data_);
}

Eigen::Vector3d RobotData::com() const {
  return Eigen::Map<const Eigen::Vector3d>(data_->subtree_com + 3 * model_->trunk_body());
}

Eigen::Vector3d RobotData::sole_centre(StepFoot foot) const {
  const int body = model_->foot_body(foot);
  return body_position(body) + body_rotation(body) * model_->sole_centre_in_foot(foot);
}

void RobotData::com_jacobian(Eigen::Ref<Jacobian3> out) const {
  const mjModel* m = model_->mj();
  const int root = model_->trunk_body();
  const Eigen::Map<const Eigen::Vector3d> root_com(data_->subtree_com + 3 * root);
  const double total = m->body_subtreemass[root];
  for (int i = 0; i < m->nv; ++i) {
    const int body = m->dof_bodyid[i];
    // cdof = [angular; linear] motion of dof i, the linear part taken at the root subtree COM.
    const Eigen::Map<const Eigen::Vector3d> angular(data_->cdof + 6 * i);
    const Eigen::Map<const Eigen::Vector3d> linear(data_->cdof + 6 * i + 3);
    const Eigen::Vector3d offset = Eigen::Map<const Eigen::Vector3d>(data_->subtree_com + 3 * body) - root_com;
    out.col(i) = (m->body_subtreemass[body] / total) * (linear + angular.cross(offset));
  }
}

}  // namespace pedilab
