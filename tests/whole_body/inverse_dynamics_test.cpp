// Inverse-dynamics checker: statics (ZMP = COM projection, torques = gravity torques by virtual
// work), dynamics (forward dynamics reproduces the motion from the torques and foot wrenches; the
// ZMP deviation from the LIPM is the centroidal angular-momentum term), the slow-motion agreement
// with the LIPM and the excursions at kicks the paper describes.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include <Eigen/Geometry>

#include "core/robot/robot_data.hpp"
#include "core/whole_body/inverse_dynamics.hpp"
#include "core/whole_body/whole_body_ik.hpp"
#include "core/whole_body/whole_body_pipeline.hpp"
#include "tests/whole_body/walk_scenarios.hpp"

namespace pedilab {
namespace {

Eigen::VectorXd posture_for(const WholeBodyTarget& target) {
  const WholeBodyIk ik(test::robot());
  IkWorkspace ws(test::robot());
  const IkResult r = ik.solve(target, ws);
  EXPECT_TRUE(r.converged) << ik.describe_failure(r, target);
  return ws.configuration();
}

// Targets of the forward walk in double support, in single support on each foot.
std::vector<WholeBodyTarget> static_cases() {
  const auto targets = test::targets_of(test::forward_walk(), 0.01);
  std::vector<WholeBodyTarget> out{targets.front()};
  for (StepFoot foot : {StepFoot::Right, StepFoot::Left}) {
    for (const WholeBodyTarget& t : targets) {
      if (t.phase == SupportPhase::Single && t.support == foot && t.feet.of(other_foot(foot)).z() > 0.015) {
        out.push_back(t);
        break;
      }
    }
  }
  EXPECT_EQ(out.size(), 3u);
  return out;
}

TEST(InverseDynamics, StaticPostureZmpIsTheComGroundProjection) {
  const auto model = test::robot();
  const InverseDynamics id(model);
  InverseDynamicsWorkspace ws(model);
  RobotData fk(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model->nv());
  Eigen::VectorXd tau(model->joints().size());
  for (const WholeBodyTarget& target : static_cases()) {
    const Eigen::VectorXd q = posture_for(target);
    fk.qpos() = q;
    fk.update_kinematics();
    const InverseDynamicsSample s = id.evaluate(q, zero, zero, target.phase, target.support, ws, tau);
    ASSERT_TRUE(s.zmp_defined);
    EXPECT_NEAR(s.zmp.x(), fk.com().x(), 1e-9) << "t = " << target.t;
    EXPECT_NEAR(s.zmp.y(), fk.com().y(), 1e-9) << "t = " << target.t;
    EXPECT_NEAR(s.force.z(), model->total_mass() * model->gravity(), 1e-9);
    EXPECT_NEAR(s.force.head<2>().norm(), 0.0, 1e-9);
    EXPECT_LT(s.base_residual, 1e-9);
  }
}

// The support foot's pose kept where `reference` says: the COM height of posture q re-rooted at it.
double com_height_with_foot_fixed(RobotData& fk, const Eigen::VectorXd& q, StepFoot support,
                                  const Eigen::Isometry3d& reference) {
  fk.qpos() = q;
  fk.update_kinematics();
  const int foot = fk.model().foot_body(support);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = fk.body_rotation(foot);
  pose.translation() = fk.body_position(foot);
  return (reference * pose.inverse() * fk.com()).z();
}

TEST(InverseDynamics, StaticTorquesAreTheGravityTorquesByVirtualWork) {
  // With the support foot fixed, holding a posture takes tau_j = dU/dtheta_j, U = M g z_COM:
  // computed here by central differences of forward kinematics only.
  const auto model = test::robot();
  const InverseDynamics id(model);
  InverseDynamicsWorkspace ws(model);
  RobotData fk(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model->nv());
  Eigen::VectorXd tau(model->joints().size());
  const double weight = model->total_mass() * model->gravity();
  for (const WholeBodyTarget& target : static_cases()) {
    if (target.phase != SupportPhase::Single) continue;
    const Eigen::VectorXd q = posture_for(target);
    id.evaluate(q, zero, zero, target.phase, target.support, ws, tau);
    fk.qpos() = q;
    fk.update_kinematics();
    const int foot = model->foot_body(target.support);
    Eigen::Isometry3d reference = Eigen::Isometry3d::Identity();
    reference.linear() = fk.body_rotation(foot);
    reference.translation() = fk.body_position(foot);
    constexpr double h = 1e-6;
    double largest = 0.0;
    for (std::size_t j = 0; j < model->joints().size(); ++j) {
      Eigen::VectorXd plus = q, minus = q;
      plus(model->joints()[j].qpos) += h;
      minus(model->joints()[j].qpos) -= h;
      const double gravity_torque = weight *
          (com_height_with_foot_fixed(fk, plus, target.support, reference) -
           com_height_with_foot_fixed(fk, minus, target.support, reference)) / (2.0 * h);
      EXPECT_NEAR(tau(static_cast<Eigen::Index>(j)), gravity_torque, 1e-6) << model->joints()[j].name;
      largest = std::max(largest, std::abs(gravity_torque));
    }
    EXPECT_GT(largest, 0.5) << "the posture loads the joints";  // the check is not vacuous
  }
}

TEST(InverseDynamics, ForwardDynamicsFromTheTorquesAndFootWrenchesReproducesTheMotion) {
  // MuJoCo's forward dynamics (contacts off) driven by the checker's joint torques and its foot
  // wrenches must give back the accelerations the checker was given.
  const auto model = test::robot();
  const auto motion = test::forward_walk();
  const auto targets = test::targets_of(motion, 0.005);
  const WholeBodyResult run = run_whole_body(model, targets);
  std::unique_ptr<mjModel, void (*)(mjModel*)> free_model(mj_copyModel(nullptr, model->mj()), mj_deleteModel);
  free_model->opt.disableflags |= mjDSBL_CONTACT;
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(free_model.get()), mj_deleteData);
  const InverseDynamics id(model);
  InverseDynamicsWorkspace ws(model);
  Eigen::VectorXd tau(model->joints().size());
  for (std::size_t k = 5; k < targets.size(); k += 37) {
    const auto c = static_cast<Eigen::Index>(k);
    const InverseDynamicsSample s = id.evaluate(run.joints.qpos.col(c), run.joints.qvel.col(c), run.joints.qacc.col(c),
                                                targets[k].phase, targets[k].support, ws, tau);
    mj_resetData(free_model.get(), d.get());
    Eigen::Map<Eigen::VectorXd>(d->qpos, model->nq()) = run.joints.qpos.col(c);
    Eigen::Map<Eigen::VectorXd>(d->qvel, model->nv()) = run.joints.qvel.col(c);
    mj_kinematics(free_model.get(), d.get());
    mj_comPos(free_model.get(), d.get());
    for (const auto& [foot, w] : {std::pair{StepFoot::Left, s.left}, std::pair{StepFoot::Right, s.right}}) {
      mj_applyFT(free_model.get(), d.get(), w.force.data(), w.moment.data(), w.point.data(), model->foot_body(foot),
                 d->qfrc_applied);
    }
    for (std::size_t j = 0; j < model->joints().size(); ++j) d->qfrc_applied[model->joints()[j].dof] += tau(static_cast<Eigen::Index>(j));
    mj_forward(free_model.get(), d.get());
    const Eigen::VectorXd qacc = Eigen::Map<const Eigen::VectorXd>(d->qacc, model->nv());
    EXPECT_LT((qacc - run.joints.qacc.col(c)).cwiseAbs().maxCoeff(), 1e-6 * (1.0 + run.joints.qacc.col(c).norm()))
        << "t = " << targets[k].t;
  }
}

TEST(InverseDynamics, ZmpDeviationFromTheLipmIsTheCentroidalAngularMomentumTerm) {
  // Exact for any multibody: xZ = xG - (zG - h) xG''/(zG'' + g) - Ly'/(M (zG'' + g)),
  // yZ = yG - (zG - h) yG''/(zG'' + g) + Lx'/(M (zG'' + g)), L about the COM. L comes here from
  // MuJoCo's subtree momenta (mj_subtreeVel), independent of the RNE the checker uses.
  const auto model = test::robot();
  const auto motion = test::forward_walk();
  const double dt = 0.002;
  const auto targets = test::targets_of(motion, dt);
  const WholeBodyResult run = run_whole_body(model, targets);
  RobotData d(model);
  const std::size_t n = targets.size();
  Eigen::Matrix3Xd com(3, static_cast<Eigen::Index>(n)), momentum(3, static_cast<Eigen::Index>(n));
  for (std::size_t k = 0; k < n; ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    d.qpos() = run.joints.qpos.col(c);
    d.qvel() = run.joints.qvel.col(c);
    d.update_kinematics();
    mj_comVel(model->mj(), d.mj());
    mj_subtreeVel(model->mj(), d.mj());
    com.col(c) = d.com();
    momentum.col(c) = Eigen::Map<const Eigen::Vector3d>(d.mj()->subtree_angmom + 3 * model->trunk_body());
  }
  const double g = model->gravity(), mass = model->total_mass();
  double largest_term = 0.0, largest_gap = 0.0;
  for (std::size_t k = 1; k + 1 < n; ++k) {
    if (test::distance_to_transition(motion, targets[k].t) < 4 * dt) continue;
    if (targets[k - 1].stretch != targets[k].stretch || targets[k + 1].stretch != targets[k].stretch) continue;
    const auto c = static_cast<Eigen::Index>(k);
    // Differences on the stretch's own (uniform, at most dt) spacing.
    const double h1 = targets[k].t - targets[k - 1].t, h2 = targets[k + 1].t - targets[k].t;
    const Eigen::Vector3d acc =
        (2.0 / (h1 + h2)) * ((com.col(c + 1) - com.col(c)) / h2 - (com.col(c) - com.col(c - 1)) / h1);
    const Eigen::Vector3d rate = (momentum.col(c + 1) - momentum.col(c - 1)) / (h1 + h2);
    const double fz = mass * (acc.z() + g);
    const double height = com(2, c);
    const Eigen::Vector2d term(-rate.y() / fz * mass, rate.x() / fz * mass);
    const Eigen::Vector2d lipm(com(0, c) - height * acc.x() / (acc.z() + g), com(1, c) - height * acc.y() / (acc.z() + g));
    const Eigen::Vector2d predicted = lipm + term / mass;
    largest_gap = std::max(largest_gap, (run.dynamics.zmp.col(c) - predicted).norm());
    largest_term = std::max(largest_term, term.norm() / mass);
  }
  EXPECT_LT(largest_gap, 5e-5) << "ID ZMP vs COM + angular-momentum decomposition [m]";
  EXPECT_GT(largest_term, 2e-3) << "the angular-momentum term is not negligible in walking [m]";
}

TEST(InverseDynamics, SlowMotionAgreesWithTheLipmZmp) {
  const auto motion = test::slow_sway();
  const auto targets = test::targets_of(motion, 0.005);
  const WholeBodyResult run = run_whole_body(test::robot(), targets);
  ASSERT_TRUE(run.ik_ok());
  double largest = 0.0, squared = 0.0;
  // Seams included: each of their two samples is differentiated within its own interval, so the
  // planned ZMP's jump there is followed on both sides, not smeared across it.
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const double e = (run.dynamics.zmp.col(static_cast<Eigen::Index>(k)) - targets[k].zmp).norm();
    largest = std::max(largest, e);
    squared += e * e;
  }
  // The neglected term is about a fifth of the ZMP-COM offset (<= 4 mm in this motion).
  EXPECT_LT(largest, 1.2e-3) << "max |ID ZMP - LIPM ZMP| [m]";
  EXPECT_LT(std::sqrt(squared / static_cast<double>(targets.size())), 2e-4) << "RMS [m]";
  EXPECT_GT(run.metrics.zmp_margin.min, 0.02) << "the slow sway keeps the ZMP well inside";
  EXPECT_EQ(run.metrics.zmp_margin.violation_time, 0.0);
}

TEST(InverseDynamics, AtKicksTheZmpJumpsWithThePlanAndLeavesSupportOnlyBriefly) {
  // The paper (Sec. V, Fig. 7): the locus deviates from the plan by the torque about the COM
  // neglected in planning, and passes outside the support region at each boundary moment due to
  // kicks. Here each step's support changes at the seam in one instant: the planned ZMP jumps from
  // the old support sole toward the new one and the foot lifts. The seam has two samples, the
  // left limit (the old interval, on its support sole) and the right limit (the new one, on the
  // other foot), each differentiated within its own interval: the ID ZMP jumps with the plan, by as
  // much, and each limit follows its own side's plan. The ID ZMP leaves the support only around
  // kicks and lift-offs, for milliseconds, by a fraction of a millimetre to a few millimetres.
  const auto motion = test::forward_walk();
  const auto targets = test::targets_of(motion, kWholeBodySamplePeriod);
  const WholeBodyResult run = run_whole_body(test::robot(), targets);
  ASSERT_TRUE(run.ik_ok());
  const SoleGeometry sole = test::robot()->sole_geometry();
  double worst_away = 0.0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const Eigen::Vector2d zmp = run.dynamics.zmp.col(static_cast<Eigen::Index>(k));
    const double margin = support_region(targets[k], sole).signed_distance(zmp);
    const double near = test::distance_to_transition(motion, targets[k].t);
    if (margin < 0.0) {
      EXPECT_LT(near, 0.02) << "outside away from a kick or lift-off at t = " << targets[k].t;
      EXPECT_GT(margin, -0.003) << "t = " << targets[k].t;
    }
    if (near > 0.03) worst_away = std::max(worst_away, (zmp - targets[k].zmp).norm());
  }
  EXPECT_LT(worst_away, 0.015) << "deviation from the plan away from kicks [m]";
  EXPECT_GT(worst_away, 0.002) << "the torque about the COM is not zero";
  EXPECT_LT(run.metrics.zmp_margin.violation_time, 0.03);

  int kicks = 0;
  for (std::size_t k = 0; k + 1 < targets.size(); ++k) {
    if (targets[k + 1].interval == targets[k].interval) continue;
    const IntervalPlan& before = motion.plans[static_cast<std::size_t>(targets[k].interval)];
    const IntervalPlan& after = motion.plans[static_cast<std::size_t>(targets[k + 1].interval)];
    ASSERT_EQ(targets[k].t, targets[k + 1].t) << "a seam has two samples at one time";
    if (!before.swing.active || !after.swing.active) continue;
    const Eigen::Vector2d left = run.dynamics.zmp.col(static_cast<Eigen::Index>(k));
    const Eigen::Vector2d right = run.dynamics.zmp.col(static_cast<Eigen::Index>(k + 1));
    const Eigen::Vector2d planned_jump = targets[k + 1].zmp - targets[k].zmp;
    EXPECT_EQ(targets[k].phase, SupportPhase::Single);
    EXPECT_NE(targets[k + 1].support, targets[k].support) << "the support changes at the seam";
    EXPECT_GT(planned_jump.norm(), 0.02) << "the kick at t = " << targets[k].t;
    EXPECT_LT((right - left - planned_jump).norm(), 0.25 * planned_jump.norm()) << "t = " << targets[k].t;
    EXPECT_LT((left - targets[k].zmp).norm(), 0.015) << "left limit at t = " << targets[k].t;
    EXPECT_LT((right - targets[k + 1].zmp).norm(), 0.025) << "right limit at t = " << targets[k].t;
    ++kicks;
  }
  EXPECT_EQ(kicks, 3);
}

TEST(InverseDynamics, DoubleSupportShareFollowsTheZmpBetweenTheSoles) {
  const auto model = test::robot();
  const InverseDynamics id(model);
  InverseDynamicsWorkspace ws(model);
  RobotData fk(model);
  const Eigen::VectorXd zero = Eigen::VectorXd::Zero(model->nv());
  Eigen::VectorXd tau(model->joints().size());
  WholeBodyTarget target = test::targets_of(test::forward_walk(), 0.05).front();
  for (double toward_left : {0.0, 0.25, 0.5, 1.0}) {
    target.com.head<2>() = (toward_left * target.feet.left + (1.0 - toward_left) * target.feet.right).head<2>();
    const Eigen::VectorXd q = posture_for(target);
    fk.qpos() = q;
    fk.update_kinematics();
    const InverseDynamicsSample s = id.evaluate(q, zero, zero, SupportPhase::Double, StepFoot::Left, ws, tau);
    EXPECT_NEAR(s.left_share, toward_left, 2e-3);  // the ZMP is the COM, within the IK tolerance
    EXPECT_NEAR((s.left.force + s.right.force - s.force).norm(), 0.0, 1e-9);
    const Eigen::Vector3d moment = s.left.point.cross(s.left.force) + s.left.moment + s.right.point.cross(s.right.force) + s.right.moment;
    EXPECT_NEAR((moment - s.moment).norm(), 0.0, 1e-9);
    EXPECT_LT(s.base_residual, 1e-9);
  }
}

TEST(InverseDynamics, SampleDoesNotAllocate) {
  const auto model = test::robot();
  const auto targets = test::targets_of(test::forward_walk(), 0.01);
  const WholeBodyResult run = run_whole_body(model, targets);
  const InverseDynamics id(model);
  InverseDynamicsWorkspace ws(model);
  Eigen::VectorXd tau(model->joints().size());
  Eigen::internal::set_is_malloc_allowed(false);
  double sum = 0.0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const auto c = static_cast<Eigen::Index>(k);
    sum += id.evaluate(run.joints.qpos.col(c), run.joints.qvel.col(c), run.joints.qacc.col(c), targets[k].phase,
                       targets[k].support, ws, tau).force.z();
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_GT(sum, 0.0);
}

TEST(InverseDynamics, FallingFasterThanGravityIsFlagged) {
  const auto model = test::robot();
  const InverseDynamics id(model);
  InverseDynamicsWorkspace ws(model);
  const WholeBodyTarget target = test::targets_of(test::forward_walk(), 0.05).front();
  const Eigen::VectorXd q = posture_for(target);
  Eigen::VectorXd qacc = Eigen::VectorXd::Zero(model->nv());
  qacc(model->base_dof() + 2) = -1.5 * model->gravity();  // the whole robot accelerates down at 1.5 g
  Eigen::VectorXd tau(model->joints().size());
  const InverseDynamicsSample s =
      id.evaluate(q, Eigen::VectorXd::Zero(model->nv()), qacc, SupportPhase::Double, StepFoot::Left, ws, tau);
  EXPECT_LT(s.force.z(), 0.0);
  EXPECT_FALSE(s.zmp_defined);
  EXPECT_TRUE(std::isnan(s.zmp.x()));  // explicitly undefined, and flagged by zmp_defined
}

}  // namespace
}  // namespace pedilab
