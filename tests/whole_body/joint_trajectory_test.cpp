// Differentiation of the joint trajectory by stretch: a motion whose acceleration jumps at a seam
// (a joint and the base's yaw, quadratic in time on each side) gets the exact one-sided
// velocities and accelerations on both of the seam's samples; differenced across the seam
// instead, the seam sample's acceleration is neither side's.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

#include "core/whole_body/joint_trajectory.hpp"
#include "tests/whole_body/walk_scenarios.hpp"

namespace pedilab {
namespace {

constexpr double kSeam = 0.1;
constexpr double kBefore = 2.0, kAfter = -3.0;  // accelerations on each side [rad/s^2]

// The angle at t of a motion starting at rest with kBefore until the seam, kAfter after it.
double angle(double t) {
  if (t <= kSeam) return 0.5 * kBefore * t * t;
  const double s = t - kSeam;
  return 0.5 * kBefore * kSeam * kSeam + kBefore * kSeam * s + 0.5 * kAfter * s * s;
}
double rate(double t) { return t <= kSeam ? kBefore * t : kBefore * kSeam + kAfter * (t - kSeam); }

struct Motion {
  JointTrajectory trajectory;
  int joint_dof = 0;
  int yaw_dof = 0;
};

// A knee and the base's yaw both follow angle(t), at the given times and stretches.
Motion motion(const RobotModel& model, const std::vector<double>& times, const std::vector<int>& stretches) {
  Motion m;
  const RobotJoint& joint = model.joints()[3];
  m.joint_dof = joint.dof;
  m.yaw_dof = model.base_dof() + 5;  // angular z, trunk frame: about the world's z for a pure yaw
  JointTrajectory& tr = m.trajectory;
  tr.t = times;
  tr.stretch = stretches;
  tr.qpos.resize(model.nq(), static_cast<Eigen::Index>(times.size()));
  for (std::size_t k = 0; k < times.size(); ++k) {
    Eigen::VectorXd q = model.nominal_configuration();
    const double a = angle(times[k]);
    q(joint.qpos) += a;
    q.segment<4>(model.base_qpos() + 3) << std::cos(0.5 * a), 0.0, 0.0, std::sin(0.5 * a);
    tr.qpos.col(static_cast<Eigen::Index>(k)) = q;
  }
  return m;
}

TEST(JointTrajectory, EachStretchGetsItsOwnOneSidedDerivativesAtASeam) {
  const auto model = test::robot();
  std::vector<double> times;
  std::vector<int> stretches;
  for (int k = 0; k <= 10; ++k) times.push_back(0.01 * k), stretches.push_back(0);
  for (int k = 0; k <= 8; ++k) times.push_back(kSeam + 0.0125 * k), stretches.push_back(1);  // another spacing
  Motion m = motion(*model, times, stretches);
  differentiate(*model, m.trajectory);
  for (std::size_t k = 0; k < times.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    const double want = stretches[k] == 0 ? kBefore : kAfter;
    for (int dof : {m.joint_dof, m.yaw_dof}) {
      EXPECT_NEAR(m.trajectory.qacc(dof, c), want, 1e-9) << "t = " << times[k] << " dof " << dof;
      EXPECT_NEAR(m.trajectory.qvel(dof, c), rate(times[k]), 1e-10) << "t = " << times[k] << " dof " << dof;
    }
  }
  // The seam's two samples: the left and the right limit.
  EXPECT_NEAR(m.trajectory.qacc(m.joint_dof, 10), kBefore, 1e-9);
  EXPECT_NEAR(m.trajectory.qacc(m.joint_dof, 11), kAfter, 1e-9);
}

TEST(JointTrajectory, DifferencedAcrossTheSeamTheAccelerationIsSmeared) {
  // The same motion as one stretch with a single sample at the seam: the centred difference there
  // mixes both sides, an acceleration no side has (what the per-stretch differences avoid).
  const auto model = test::robot();
  std::vector<double> times;
  for (int k = 0; k <= 20; ++k) times.push_back(0.01 * k);
  Motion m = motion(*model, times, std::vector<int>(times.size(), 0));
  differentiate(*model, m.trajectory);
  EXPECT_NEAR(m.trajectory.qacc(m.joint_dof, 10), 0.5 * (kBefore + kAfter), 1e-9);
}

TEST(JointTrajectory, RefusesShortStretchesAndTimesThatDoNotIncreaseWithinOne) {
  const auto model = test::robot();
  Motion short_stretch = motion(*model, {0.0, 0.01, 0.02, 0.02, 0.03}, {0, 0, 0, 1, 1});
  EXPECT_THROW(differentiate(*model, short_stretch.trajectory), std::invalid_argument);
  Motion repeated = motion(*model, {0.0, 0.01, 0.02, 0.02, 0.03, 0.04}, {0, 0, 0, 0, 0, 0});
  EXPECT_THROW(differentiate(*model, repeated.trajectory), std::invalid_argument);
  Motion two_stretches = motion(*model, {0.0, 0.01, 0.02, 0.02, 0.03, 0.04}, {0, 0, 0, 1, 1, 1});
  EXPECT_NO_THROW(differentiate(*model, two_stretches.trajectory));
}

}  // namespace
}  // namespace pedilab
