#pragma once
// The inverse-dynamics checker of one sample: from q, qdot, qddot of the full multibody model, the
// total external force f and its moment n_O about the world origin (sum over links of
// m_i (p_i'' + g) and of the rate of angular momentum, via MuJoCo's RNE), the ZMP of eq. (8)
//   xZ = (h fx - nOy) / fz,   yZ = (nOx + h fy) / fz
// on the ground at height h, and the joint torques with that wrench applied at the feet.
//
// Sharing the wrench between the feet: in single support the support foot carries it all, at the
// ZMP. In double support the ZMP is projected onto the segment between the sole centres; the
// projection's position s (0 at the right sole centre, 1 at the left) is the left foot's share of
// the force and of the moment about the ZMP, the right foot takes 1 - s, and both centres of
// pressure are offset from their sole centres by the ZMP's offset from the segment, so that the
// shares' moments add up to n_O exactly (the usual ZMP-ratio distribution).

#include <memory>

#include <Eigen/Core>

#include "core/robot/robot_data.hpp"
#include "core/robot/robot_model.hpp"
#include "core/whole_body/whole_body_target.hpp"

namespace pedilab {

// What one foot carries: `force` and the moment `moment` about `point` (its centre of pressure on
// the ground), world frame.
struct SoleWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();
  Eigen::Vector3d point = Eigen::Vector3d::Zero();
};

struct InverseDynamicsSample {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // total external force on the robot, world [N]
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // its moment about the world origin [N m]
  Eigen::Vector2d zmp = Eigen::Vector2d::Zero();     // eq. (8); NaN unless zmp_defined
  bool zmp_defined = false;                          // fz > 0: the ground can push (fz <= 0 is flagged)
  double left_share = 0.0;                           // the left foot's share of the wrench
  SoleWrench left;
  SoleWrench right;
  // |generalized force left on the free joint| once the feet carry the wrench: 0 up to rounding,
  // the check that the sharing reproduces the whole wrench.
  double base_residual = 0.0;
};

class InverseDynamicsWorkspace {
 public:
  explicit InverseDynamicsWorkspace(std::shared_ptr<const RobotModel> model);

 private:
  friend class InverseDynamics;
  RobotData data_;
  Eigen::VectorXd needed_;   // nv: M qddot + c - passive, what actuators and contacts supply
  Eigen::VectorXd contact_;  // nv: the feet's wrenches as generalized forces
};

class InverseDynamics {
 public:
  explicit InverseDynamics(std::shared_ptr<const RobotModel> model, double ground_height = 0.0);

  // One sample. qpos (nq), qvel and qacc (nv) in MuJoCo's conventions; the support phase and foot
  // decide the sharing. Writes the joint torques in model().joints() order into `torques`.
  InverseDynamicsSample evaluate(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                                 const Eigen::Ref<const Eigen::VectorXd>& qvel,
                                 const Eigen::Ref<const Eigen::VectorXd>& qacc, SupportPhase phase,
                                 StepFoot support, InverseDynamicsWorkspace& workspace,
                                 Eigen::Ref<Eigen::VectorXd> torques) const;

  const RobotModel& model() const { return *model_; }
  double ground_height() const { return ground_height_; }

 private:
  std::shared_ptr<const RobotModel> model_;
  double ground_height_;
};

}  // namespace pedilab
