// Inverse dynamics of one sample: RNE, the external wrench, the ZMP and the feet's shares.
#include "core/whole_body/inverse_dynamics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Geometry>

namespace pedilab {

InverseDynamicsWorkspace::InverseDynamicsWorkspace(std::shared_ptr<const RobotModel> model)
    : data_(model), needed_(model->nv()), contact_(model->nv()) {}

InverseDynamics::InverseDynamics(std::shared_ptr<const RobotModel> model, double ground_height)
    : model_(std::move(model)), ground_height_(ground_height) {
  if (!std::isfinite(ground_height_)) throw std::invalid_argument("ground_height: not finite");
}

InverseDynamicsSample InverseDynamics::evaluate(const Eigen::Ref<const Eigen::VectorXd>& qpos,
                                                const Eigen::Ref<const Eigen::VectorXd>& qvel,
                                                const Eigen::Ref<const Eigen::VectorXd>& qacc, SupportPhase phase,
                                                StepFoot support, InverseDynamicsWorkspace& ws,
                                                Eigen::Ref<Eigen::VectorXd> torques) const {
  const mjModel* m = model_->mj();
  mjData* d = ws.data_.mj();
  ws.data_.qpos() = qpos;
  ws.data_.qvel() = qvel;
  ws.data_.qacc() = qacc;
  mj_kinematics(m, d);
  mj_comPos(m, d);
  mj_comVel(m, d);
  mj_passive(m, d);
  mj_rne(m, d, 1, ws.needed_.data());
  ws.needed_ -= Eigen::Map<const Eigen::VectorXd>(d->qfrc_passive, m->nv);

  // The free joint's generalized force is the external wrench the robot needs: force in the world
  // frame at the trunk origin, torque about that origin in the trunk frame.
  InverseDynamicsSample out;
  const int base = model_->base_dof();
  const int trunk = model_->trunk_body();
  const Eigen::Vector3d trunk_origin = ws.data_.body_position(trunk);
  out.force = ws.needed_.segment<3>(base);
  out.moment = trunk_origin.cross(out.force) + ws.data_.body_rotation(trunk) * ws.needed_.segment<3>(base + 3);

  const double h = ground_height_;
  const Eigen::Vector3d& f = out.force;
  const Eigen::Vector3d& n = out.moment;
  out.zmp_defined = f.z() > 0.0;
  out.zmp = out.zmp_defined ? Eigen::Vector2d((h * f.x() - n.y()) / f.z(), (n.x() + h * f.y()) / f.z())
                            : Eigen::Vector2d::Constant(std::numeric_limits<double>::quiet_NaN());

  // Shares and centres of pressure (see the header). Without a ZMP (fz <= 0) the reference point
  // is the point of the segment that the phase gives.
  const Eigen::Vector3d left = ws.data_.sole_centre(StepFoot::Left);
  const Eigen::Vector3d right = ws.data_.sole_centre(StepFoot::Right);
  double s = support == StepFoot::Left ? 1.0 : 0.0;
  Eigen::Vector2d on_segment = s * left.head<2>() + (1.0 - s) * right.head<2>();
  if (phase == SupportPhase::Double) {
    const Eigen::Vector2d span = left.head<2>() - right.head<2>();
    const Eigen::Vector2d point = out.zmp_defined ? out.zmp : Eigen::Vector2d(0.5 * (left + right).head<2>());
    s = span.squaredNorm() > 0.0 ? std::clamp((point - right.head<2>()).dot(span) / span.squaredNorm(), 0.0, 1.0) : 0.5;
    on_segment = right.head<2>() + s * span;
  }
  const Eigen::Vector2d reference = out.zmp_defined ? out.zmp : on_segment;
  const Eigen::Vector2d offset = reference - on_segment;
  const Eigen::Vector3d reference_point(reference.x(), reference.y(), h);
  const Eigen::Vector3d moment_at_reference = n - reference_point.cross(f);
  out.left_share = s;

  ws.contact_.setZero();
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const double share = foot == StepFoot::Left ? s : 1.0 - s;
    if (share == 0.0) continue;
    const Eigen::Vector3d& centre = foot == StepFoot::Left ? left : right;
    SoleWrench& w = foot == StepFoot::Left ? out.left : out.right;
    w.point = {centre.x() + offset.x(), centre.y() + offset.y(), h};
    w.force = share * f;
    w.moment = share * moment_at_reference;
    mj_applyFT(m, d, w.force.data(), w.moment.data(), w.point.data(), model_->foot_body(foot), ws.contact_.data());
  }
  ws.needed_ -= ws.contact_;
  out.base_residual = ws.needed_.segment<6>(base).norm();
  const auto joints = model_->joints();
  for (std::size_t i = 0; i < joints.size(); ++i) torques(static_cast<Eigen::Index>(i)) = ws.needed_(joints[i].dof);
  return out;
}

}  // namespace pedilab
