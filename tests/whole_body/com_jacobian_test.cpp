// The COM Jacobian (eq. (30) in floating-base form) against central finite differences of the
// COM through MuJoCo's own position integration, and against MuJoCo's mj_jacSubtreeCom.
#include <gtest/gtest.h>

#include <random>

#include "core/robot/robot_data.hpp"
#include "tests/whole_body/walk_scenarios.hpp"

namespace pedilab {
namespace {

// Random postures within the joint limits, random base orientation.
Eigen::VectorXd random_configuration(const RobotModel& model, std::mt19937& rng) {
  Eigen::VectorXd q = model.nominal_configuration();
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  for (const RobotJoint& j : model.joints()) {
    const double mid = 0.5 * (j.range.lower + j.range.upper);
    const double half = std::min(0.5 * (j.range.upper - j.range.lower), 1.0);
    q(j.qpos) = mid + 0.9 * half * unit(rng);
  }
  Eigen::Vector4d quat(unit(rng), unit(rng), unit(rng), unit(rng));
  q.segment<4>(model.base_qpos() + 3) = quat.normalized();
  q.segment<3>(model.base_qpos()) += Eigen::Vector3d(unit(rng), unit(rng), unit(rng)) * 0.1;
  return q;
}

TEST(ComJacobian, MatchesFiniteDifferences) {
  const auto model = test::robot();
  RobotData d(model);
  std::mt19937 rng(7);
  RobotData::Jacobian3 jacobian(3, model->nv());
  constexpr double h = 1e-6;
  for (int trial = 0; trial < 5; ++trial) {
    const Eigen::VectorXd q = random_configuration(*model, rng);
    d.qpos() = q;
    d.update_kinematics();
    d.com_jacobian(jacobian);
    for (int i = 0; i < model->nv(); ++i) {
      Eigen::VectorXd step = Eigen::VectorXd::Zero(model->nv());
      step(i) = h;
      Eigen::VectorXd plus = q, minus = q;
      mj_integratePos(model->mj(), plus.data(), step.data(), 1.0);
      mj_integratePos(model->mj(), minus.data(), step.data(), -1.0);
      d.qpos() = plus;
      d.update_kinematics();
      const Eigen::Vector3d com_plus = d.com();
      d.qpos() = minus;
      d.update_kinematics();
      const Eigen::Vector3d numeric = (com_plus - d.com()) / (2.0 * h);
      EXPECT_LT((jacobian.col(i) - numeric).norm(), 1e-8) << "dof " << i << " trial " << trial;
    }
  }
}

TEST(ComJacobian, MatchesMujocoSubtreeComJacobian) {
  const auto model = test::robot();
  RobotData d(model);
  std::mt19937 rng(11);
  RobotData::Jacobian3 ours(3, model->nv()), mujoco(3, model->nv());
  for (int trial = 0; trial < 5; ++trial) {
    d.qpos() = random_configuration(*model, rng);
    d.update_kinematics();
    d.com_jacobian(ours);
    mj_jacSubtreeCom(model->mj(), d.mj(), mujoco.data(), model->trunk_body());
    EXPECT_LT((ours - mujoco).cwiseAbs().maxCoeff(), 1e-12);
  }
}

}  // namespace
}  // namespace pedilab
