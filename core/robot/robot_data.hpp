#pragma once
// Per-thread workspace of a RobotModel: owns the MuJoCo mjData, gives the kinematic quantities the
// whole-body algorithms need (COM, body poses, sole centres, the COM Jacobian) without allocating.

#include <memory>

#include <Eigen/Core>

#include "core/robot/robot_model.hpp"

namespace pedilab {

class RobotData {
 public:
  using Jacobian3 = Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>;  // 3 x nv, MuJoCo's layout

  explicit RobotData(std::shared_ptr<const RobotModel> model);
  ~RobotData();
  RobotData(const RobotData&) = delete;
  RobotData& operator=(const RobotData&) = delete;

  const RobotModel& model() const { return *model_; }
  mjData* mj() { return data_; }
  const mjData* mj() const { return data_; }

  Eigen::Map<Eigen::VectorXd> qpos() { return {data_->qpos, model_->nq()}; }
  Eigen::Map<const Eigen::VectorXd> qpos() const { return {data_->qpos, model_->nq()}; }
  Eigen::Map<Eigen::VectorXd> qvel() { return {data_->qvel, model_->nv()}; }
  Eigen::Map<Eigen::VectorXd> qacc() { return {data_->qacc, model_->nv()}; }

  // Body poses, COM and the Jacobian inputs from qpos (mj_kinematics + mj_comPos). Everything
  // below reads what the last call computed.
  void update_kinematics();

  Eigen::Vector3d com() const;  // whole-body COM, world frame [m]
  Eigen::Vector3d body_position(int body) const { return Eigen::Map<const Eigen::Vector3d>(data_->xpos + 3 * body); }
  Eigen::Matrix3d body_rotation(int body) const {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(data_->xmat + 9 * body);
  }
  Eigen::Vector3d sole_centre(StepFoot foot) const;  // world frame [m]

  // d com / d qvel (3 x nv): each dof moves its subtree's mass, d c = sum_i (m_i / M) cdof_i at
  // the subtree's COM. O(nv), from MuJoCo's com-based motion axes.
  void com_jacobian(Eigen::Ref<Jacobian3> out) const;

 private:
  std::shared_ptr<const RobotModel> model_;
  mjData* data_ = nullptr;
};

}  // namespace pedilab
