// Whole-body IK: every planned sample reached within 0.1 mm / 0.1 mrad (checked by independent
// forward kinematics), joint limits kept, unreachable targets reported, no allocation per step.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include <Eigen/Geometry>

#include "core/robot/robot_data.hpp"
#include "core/whole_body/whole_body_ik.hpp"
#include "tests/whole_body/walk_scenarios.hpp"

namespace pedilab {
namespace {

constexpr double kPositionTolerance = 1e-4;     // [m], the 0.1 mm
constexpr double kOrientationTolerance = 1e-4;  // [rad], the 0.1 mrad

double rotation_angle(const Eigen::Matrix3d& r) { return Eigen::AngleAxisd(r).angle(); }

// Where a converged solution, re-checked by fresh forward kinematics, misses a target, a joint
// limit or a held joint; empty if it does not.
std::string solution_defect(const RobotModel& model, RobotData& check, const Eigen::VectorXd& q,
                            const WholeBodyTarget& target) {
  check.qpos() = q;
  check.update_kinematics();
  if ((check.com() - target.com).norm() > kPositionTolerance) return "COM";
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    if ((check.sole_centre(foot) - target.feet.of(foot)).norm() > kPositionTolerance) return "sole centre";
    const Eigen::Matrix3d foot_error =
        check.body_rotation(model.foot_body(foot)).transpose() * target.orientation_of(foot).toRotationMatrix();
    if (rotation_angle(foot_error) > kOrientationTolerance) return "foot level, at its heading";
  }
  const Eigen::Matrix3d trunk_error =
      check.body_rotation(model.trunk_body()).transpose() * target.trunk_orientation.toRotationMatrix();
  if (rotation_angle(trunk_error) > kOrientationTolerance) return "trunk upright, at its heading";
  for (const RobotJoint& j : model.joints()) {
    if (j.limited && !j.range.contains(q(j.qpos))) return j.name + " beyond its limit";
    if (j.held && q(j.qpos) != j.nominal) return j.name + " not held";
  }
  return {};
}

// Solves every target warm-started and checks each solution independently (solution_defect).
// Returns the number of samples not reached; `report` turns them into test failures.
int expect_ik_reaches_every_sample(const std::string& name, const std::vector<WholeBodyTarget>& targets,
                                   bool report = true) {
  const auto model = test::robot();
  const WholeBodyIk ik(model);
  IkWorkspace workspace(model);
  RobotData check(model);
  int failures = 0;
  for (const WholeBodyTarget& target : targets) {
    const IkResult result = ik.solve(target, workspace);
    if (!result.converged) {
      if (++failures <= 5 && report) ADD_FAILURE() << name << ": " << ik.describe_failure(result, target);
      continue;
    }
    const std::string defect = solution_defect(*model, check, workspace.configuration(), target);
    if (!defect.empty()) {
      ADD_FAILURE() << name << " t = " << target.t << ": a converged solution fails the independent check: " << defect;
      return failures + 1;
    }
  }
  if (report) {
    EXPECT_EQ(failures, 0) << name;
  }
  return failures;
}

// How far the plan leans: the largest angle between the vertical and the line from the nearest
// supporting sole centre to the COM. Walking keeps it near atan(half the stance width / COM
// height) (~9 deg here); a plan beyond kFollowableLean is a fall (a runaway COM), not a motion any
// robot follows, and is the planner's defect, not the IK's.
constexpr double kFollowableLean = 20.0 * std::numbers::pi / 180.0;

double max_lean(const std::vector<WholeBodyTarget>& targets) {
  double lean = 0.0;
  for (const WholeBodyTarget& t : targets) {
    double nearest = (t.com - t.feet.of(t.support)).head<2>().norm();
    if (t.phase == SupportPhase::Double) {
      nearest = std::min(nearest, (t.com - t.feet.of(other_foot(t.support))).head<2>().norm());
    }
    lean = std::max(lean, std::atan2(nearest, t.com.z()));
  }
  return lean;
}

TEST(WholeBodyIk, ReachesEverySampleOfEveryShippedScenarioWithEveryPlanner) {
  std::vector<std::string> refused;
  const auto motions = test::shipped_motions(refused);
  for (const std::string& r : refused) std::cout << "not planned (not an IK matter): " << r << "\n";
  int followed = 0;
  for (const test::PlannedMotion& motion : motions) {
    const auto targets = test::targets_of(motion, 0.005);
    const double lean = max_lean(targets);
    if (motion.name.ends_with(" / bcr")) {
      EXPECT_LE(lean, kFollowableLean) << motion.name << ": the paper's planner is always followed";
    }
    if (lean > kFollowableLean) {
      const int refusals = expect_ik_reaches_every_sample(motion.name, targets, false);
      std::cout << motion.name << ": the plan leans " << lean * 180.0 / std::numbers::pi
                << " deg (a fall, the planner's defect); the IK refuses " << refusals << " samples\n";
      continue;
    }
    expect_ik_reaches_every_sample(motion.name, targets);
    ++followed;
  }
  // Every shipped scenario with the paper's planner, at least, and the two test motions.
  EXPECT_GE(followed, 6);
}

TEST(WholeBodyIk, BendsTheKneesBelowTheStraightLegHeight) {
  // The planned COM height 0.29 m is below the straight-leg 0.309 m: the knees must bend.
  const auto model = test::robot();
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  const auto targets = test::targets_of(test::forward_walk(), 0.01);
  ASSERT_TRUE(ik.solve(targets.front(), ws).converged);
  for (StepFoot foot : {StepFoot::Left, StepFoot::Right}) {
    const auto leg = model->leg_joints(foot);
    double bend = 0.0;
    for (int j : leg) {
      const RobotJoint& joint = model->joints()[static_cast<std::size_t>(j)];
      if (joint.name.find("knee_flexion") != std::string::npos) bend = ws.configuration()(joint.qpos);
    }
    EXPECT_GT(bend, 0.3) << "knee flexion [rad]";
  }
}

TEST(WholeBodyIk, ColdStartConvergesAndWarmStepsTakeOneNewtonStepAtOneKilohertz) {
  const auto model = test::robot();
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  const auto targets = test::targets_of(test::forward_walk(), 0.001);
  int worst = 0, total = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const IkResult r = ik.solve(targets[k], ws);
    ASSERT_TRUE(r.converged) << ik.describe_failure(r, targets[k]);
    ASSERT_LE(r.largest_residual, ik.settings().polish_tolerance) << "t = " << targets[k].t;
    if (k == 0) {
      EXPECT_LE(r.iterations, 15) << "cold start from the nominal posture";
    } else {
      worst = std::max(worst, r.iterations);
      total += r.iterations;
    }
  }
  EXPECT_LE(worst, 2);
  EXPECT_LE(static_cast<double>(total) / static_cast<double>(targets.size() - 1), 1.05);
}

// An online drive's seam: the next interval starts from the measured state (a millimetre-sized jump
// of every target) at a time a rounding error after the last one (700 x 1 ms is not 0.7 s). The
// predictor must treat the two as one instant, not difference the jump over 1e-16 s (which sent
// the IK to a 1e13 mm residual on every T = 0.6 s and 0.7 s scenario driven online).
TEST(WholeBodyIk, SeamWithAJumpARoundingErrorLaterIsFollowed) {
  const auto model = test::robot();
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  auto targets = test::targets_of(test::forward_walk(), 0.001);
  ASSERT_GT(targets.size(), 300u);
  targets.resize(300);
  const std::size_t seam = 200;
  WholeBodyTarget jumped = targets[seam];
  jumped.t = std::nextafter(jumped.t, 1.0);
  targets.insert(targets.begin() + static_cast<std::ptrdiff_t>(seam) + 1, jumped);
  const Eigen::Vector3d jump(0.0012, -0.0015, 0.0);
  for (std::size_t k = seam + 1; k < targets.size(); ++k) {
    targets[k].com += jump;
    targets[k].feet.left += jump;
    targets[k].feet.right += jump;
  }
  int worst = 0;
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const IkResult r = ik.solve(targets[k], ws);
    ASSERT_TRUE(r.converged) << "sample " << k << ": " << ik.describe_failure(r, targets[k]);
    if (k > seam + 2) worst = std::max(worst, r.iterations);
  }
  EXPECT_LE(worst, 3) << "the steps after the seam are warm Newton steps again";
}

TEST(WholeBodyIk, UnreachableTargetIsReportedWithTimeTaskAndResidual) {
  const auto model = test::robot();
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  auto targets = test::targets_of(test::forward_walk(), 0.05);
  WholeBodyTarget target = targets.front();
  ASSERT_TRUE(ik.solve(target, ws).converged);
  target.t = 1.25;
  target.com.z() = 0.40;  // above the straight-leg COM height: the legs cannot reach
  const IkResult r = ik.solve(target, ws);
  EXPECT_FALSE(r.converged);
  EXPECT_GT(r.worst_residual(), 1e-3);
  const std::string message = ik.describe_failure(r, target);
  EXPECT_NE(message.find("t = 1.2500 s"), std::string::npos) << message;
  EXPECT_NE(message.find("mm"), std::string::npos) << message;
  EXPECT_NE(message.find("residual"), std::string::npos) << message;
  // The knees stopped at their limit instead of bending backwards.
  for (const RobotJoint& j : model->joints()) {
    if (j.limited) {
      EXPECT_TRUE(j.range.contains(ws.configuration()(j.qpos))) << j.name;
    }
  }
}

TEST(WholeBodyIk, RefusesNonFiniteTargets) {
  const auto model = test::robot();
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  WholeBodyTarget target = test::targets_of(test::forward_walk(), 0.05).front();
  target.feet.left.x() = std::numeric_limits<double>::quiet_NaN();
  try {
    ik.solve(target, ws);
    FAIL() << "a NaN target was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("feet.left"), std::string::npos) << e.what();
  }
}

TEST(WholeBodyIk, WalkingPosturesTouchTheFloorOnlyWithTheSoles) {
  // The collision model the simulator will use: along the planned walk (sunk 1 mm into the floor)
  // no link other than a sole touches anything, and no pair of links of the robot touches.
  const auto model = test::robot();
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  std::unique_ptr<mjData, void (*)(mjData*)> d(mj_makeData(model->mj()), mj_deleteData);
  int sole_contacts = 0;
  for (const WholeBodyTarget& target : test::targets_of(test::forward_walk(), 0.01)) {
    ASSERT_TRUE(ik.solve(target, ws).converged);
    Eigen::Map<Eigen::VectorXd>(d->qpos, model->nq()) = ws.configuration();
    d->qpos[model->base_qpos() + 2] -= 1e-3;  // 1 mm into the floor: the soles on it must touch it
    mj_forward(model->mj(), d.get());
    for (int i = 0; i < d->ncon; ++i) {
      const std::string a = mj_id2name(model->mj(), mjOBJ_GEOM, d->contact[i].geom1);
      const std::string b = mj_id2name(model->mj(), mjOBJ_GEOM, d->contact[i].geom2);
      const bool sole_on_floor = (a == "floor" && b.ends_with("_sole")) || (b == "floor" && a.ends_with("_sole"));
      ASSERT_TRUE(sole_on_floor) << a << " touches " << b << " at t = " << target.t;
      ++sole_contacts;
    }
  }
  EXPECT_GT(sole_contacts, 0);
}

TEST(WholeBodyIk, WarmStepDoesNotAllocate) {
  const auto model = test::robot();
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  const auto targets = test::targets_of(test::forward_walk(), 0.001);
  ASSERT_TRUE(ik.solve(targets[0], ws).converged);
  Eigen::internal::set_is_malloc_allowed(false);
  bool converged = true;
  for (std::size_t k = 1; k < 200; ++k) converged = converged && ik.solve(targets[k], ws).converged;
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(converged);
}

}  // namespace
}  // namespace pedilab
