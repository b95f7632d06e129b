// mpc-herdt's kinematic polygon (StepReach) against UT-mu2's legs: the whole-body IK reaches every
// corner of the landing rectangle and 10 % beyond it in double support, the COM at the walks'
// height (0.29 m) and at 30 % or 50 % of the way from the support foot to the landing; and the IK
// does bound the reach (a landing twice as far ahead is not reached), so the check can fail. The
// reach the IK measured (docs/planners.md, "The planners"): 0.176 m ahead, 0.121 m behind, 0.243 m of
// lateral distance with the COM at 30 %; the inner edge is the no-crossing bound of the soles
// (their width plus the clearance), which the IK alone does not know (it lets the feet overlap).
// On the humanoid the inner edge is its robot.yaml's narrowest stance plus the clearance: its hips
// stop an upright pelvis short of a stance sole (the IK probe below), so its walks cannot be as
// narrow as its soles allow.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "baselines/mpc/herdt_planner.hpp"
#include "core/robot/model_planner_settings.hpp"
#include "core/whole_body/whole_body_ik.hpp"
#include "tests/support/shipped_robot.hpp"

namespace pedilab {
namespace {

// Moves the left foot in 2 mm steps from the nominal stance (0.094 m beside the right foot) to
// `landing` (relative to the right foot), the IK warm-started along the way: whether every
// posture on the way converged.
bool reaches(const WholeBodyIk& ik, IkWorkspace& ws, const Eigen::Vector2d& landing, double com_share) {
  ik.reset(ws);
  const Eigen::Vector2d right(0.0, -0.047), nominal = right + Eigen::Vector2d(0.0, 0.094);
  const Eigen::Vector2d target = right + landing;
  const int steps = std::max(1, static_cast<int>(std::ceil((target - nominal).norm() / 0.002)));
  for (int i = 0; i <= steps; ++i) {
    const Eigen::Vector2d left = nominal + (target - nominal) * i / steps;
    WholeBodyTarget t;
    t.t = 0.001 * i;
    t.feet.left << left, 0.0;
    t.feet.right << right, 0.0;
    const Eigen::Vector2d com = right + com_share * (left - right);
    t.com << com, 0.29;
    t.zmp = com;
    t.phase = SupportPhase::Double;
    t.support = StepFoot::Right;
    if (!ik.solve(t, ws).converged) return false;
  }
  return true;
}

TEST(HerdtReach, TheLegsReachEveryCornerOfTheLandingRectangleWithRoomToSpare) {
  const auto model = test::shipped_robot();
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  const StepReach r = HerdtOptions{}.reach;
  const double inner = model->sole_geometry().width + r.clearance;
  const Eigen::Vector2d nominal(0.0, 0.094);
  for (const double x : {r.forward, -r.backward}) {
    for (const double y : {inner, r.outward}) {
      const Eigen::Vector2d corner(x, y);
      const Eigen::Vector2d beyond = nominal + 1.1 * (corner - nominal);
      for (const double share : {0.3, 0.5}) {
        EXPECT_TRUE(reaches(ik, ws, beyond, share))
            << fmt::format("corner ({}, {}) + 10 %, the COM at {} of the way", x, y, share);
      }
    }
  }
  EXPECT_FALSE(reaches(ik, ws, Eigen::Vector2d(2.0 * r.forward, 0.094), 0.3)) << "the IK bounds nothing";
}

TEST(HerdtReach, TheRobotsSoleLeavesRoomBetweenTheInnerAndTheOuterEdge) {
  const PlannerSettings settings = planner_settings_for(*test::shipped_robot());
  const StepReach r = HerdtOptions{}.reach;
  EXPECT_NO_THROW(HerdtPlanner(settings, HerdtOptions{}));
  // The shipped walks stand 0.094 m wide: inside the lateral range.
  EXPECT_LT(settings.sole.width + r.clearance, 0.094);
  EXPECT_GT(r.outward, 0.094);
}

std::shared_ptr<const RobotModel> humanoid() {
  static const auto model = RobotModel::load(std::string(PEDILAB_SOURCE_DIR) + "/models/mujoco-humanoid/robot.yaml");
  return model;
}

// In single support on the left sole, stance `width` wide, the COM at the walk's height moved from
// the midline towards the stance sole in 1 % steps: its nearest lateral distance to the sole centre
// the IK reaches with the trunk upright (converged without yielding) [m].
double nearest_com_to_stance(const std::shared_ptr<const RobotModel>& model, double width, double com_height,
                             double swing_lift) {
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  double nearest = 0.5 * width;
  for (int i = 0; i <= 100; ++i) {
    WholeBodyTarget t;
    t.t = 0.001 * i;
    t.feet.left << 0.0, 0.5 * width, 0.0;
    t.feet.right << 0.0, -0.5 * width, swing_lift;
    t.com << 0.0, 0.005 * i * width, com_height;
    t.zmp = t.feet.left.head<2>();
    t.phase = SupportPhase::Single;
    t.support = StepFoot::Left;
    const IkResult r = ik.solve(t, ws);
    if (!r.converged || r.trunk_yielded) break;
    nearest = 0.5 * width - t.com.y();
  }
  return nearest;
}

// Measured (robot.yaml's comment): 33 mm at 0.09 m, 36 at 0.12, 45 at 0.2 m; UT-mu2's legs carry it
// over the sole.
TEST(HerdtReach, TheHumanoidsHipsKeepTheComFromTheStanceSoleButUtMu2sDoNot) {
  const auto h = humanoid();
  for (const double width : {0.09, 0.12, 0.2}) {
    const double nearest = nearest_com_to_stance(h, width, 0.8, 0.04);
    EXPECT_GT(nearest, 0.030) << width;
    EXPECT_LT(nearest, 0.050) << width;
  }
  EXPECT_LT(nearest_com_to_stance(test::shipped_robot(), 0.094, 0.29, 0.02), 1e-12);
}

TEST(HerdtReach, TheLandingsInnerEdgeIsTheRobotsNarrowestStancePlusTheClearance) {
  const StepReach r = HerdtOptions{}.reach;
  for (const auto& model : {humanoid(), test::shipped_robot()}) {
    const PlannerSettings settings = planner_settings_for(*model);
    const HerdtPlanner planner(settings, HerdtOptions{});
    const SupportRegion left = *planner.landing_region(StepFoot::Left, Eigen::Vector2d::Zero());
    double inner = 1.0;
    for (int i = 0; i < left.vertex_count(); ++i) inner = std::min(inner, left.vertex(i).y());
    EXPECT_NEAR(inner, min_stance_width(settings) + r.clearance, 1e-12);
  }
  EXPECT_EQ(min_stance_width(planner_settings_for(*humanoid())), 0.12);
}

}  // namespace
}  // namespace pedilab
