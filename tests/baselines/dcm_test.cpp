// dcm against the properties of Englsberger et al. 2015: the end-of-step DCMs of the backward
// recursion (by hand), the DCM reaching the final VRP and the COM converging to it, the DCM and
// its velocity continuous at every blend end and interval seam, the blend being the cubic Hermite
// DCM, the COM the exact LIPM response, S intervals ending at their targets; how a measured state
// is absorbed; the options; bad look-ahead commands refused.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "baselines/dcm/dcm_options.hpp"
#include "baselines/dcm/dcm_planner.hpp"
#include "baselines/dcm/dcm_reference.hpp"
#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/baselines/forward_walk.hpp"
#include "tests/support/lipm_integration.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

const PlannerSettings& settings() { return test::robot_planner_settings(); }
double walk_omega() { return std::sqrt(settings().gravity / 0.29); }

std::vector<IntervalPlan> plan_walk(const std::vector<StepCommand>& commands, const DcmOptions& options = {},
                                    const PlannerState& start = test::standing_start()) {
  const DcmPlanner planner(settings(), options);
  auto workspace = planner.make_workspace();
  std::vector<IntervalPlan> plans;
  plan_sequence(planner, *workspace, start, commands, plans);
  return plans;
}

// The DCM xi = x + x'/w and its velocity xi' = w (xi - zmp) of one piece at local time tau.
struct DcmState {
  double dcm;
  double velocity;
};
DcmState dcm_of(const LipmPiece& piece, double w, double tau) {
  const AxisSample s = evaluate_piece(piece, w, tau);
  const double xi = s.position + s.velocity / w;
  return {xi, w * (xi - s.zmp)};
}
DcmState dcm_at(const IntervalPlan& plan, int axis, double t) {
  const AxisSample s = plan.axes[static_cast<std::size_t>(axis)].trajectory.evaluate(t);
  const double xi = s.position + s.velocity / plan.omega;
  return {xi, plan.omega * (xi - s.zmp)};
}

TEST(Dcm, EndOfStepPointsAreTheBackwardRecursionByHand) {
  // L then R (T 0.5 s), then a stop at (0.10, 0) for 0.6 s; default options (share 0.3, switch 0.5).
  std::vector<StepCommand> commands = {test::walk_command(StepFoot::Left, 0.05, 0.047),
                                       test::walk_command(StepFoot::Right, 0.10, -0.047),
                                       test::walk_command(StepFoot::Stay, 0.10, 0.0)};
  commands[0].T = commands[1].T = 0.5;
  commands[2].T = 0.6;
  const double w = walk_omega();
  // VRPs: the right sole under the left step, the landed left sole under the right step.
  const Eigen::Vector2d r0(0.0, -0.047), r1(0.05, 0.047), stop(0.10, 0.0);
  const double lead1 = 0.5 * (0.3 * 0.5);  // from the R interval's start to its VRP switch
  const double lead_stop = 0.5 * 0.6;      // an S interval blends over its whole T
  const Eigen::Vector2d switch1 = r1 + std::exp(-w * (0.5 - lead1 + lead_stop)) * (stop - r1);
  const Eigen::Vector2d end0 = r0 + std::exp(-w * lead1) * (switch1 - r0);
  const Eigen::Vector2d blend_end0 = r0 + std::exp(-w * (0.5 - 0.15)) * (end0 - r0);
  const Eigen::Vector2d end1 = r1 + std::exp(-w * lead_stop) * (stop - r1);

  const Feet feet = test::standing_start().feet;
  const DcmIntervalReference first = dcm_interval_reference(feet, commands, w, settings(), DcmOptions{});
  EXPECT_TRUE(first.vrp.isApprox(r0, 1e-15));
  EXPECT_NEAR(first.blend_duration, 0.15, 1e-15);
  EXPECT_LT((first.end_dcm - end0).norm(), 1e-15);
  EXPECT_LT((first.blend_end_dcm - blend_end0).norm(), 1e-15);
  EXPECT_FALSE(first.final_stop);

  // The planned motion passes through them.
  const std::vector<IntervalPlan> plans = plan_walk(commands);
  for (int a = 0; a < 2; ++a) {
    EXPECT_NEAR(dcm_at(plans[0], a, 0.5).dcm, end0(a), 1e-12) << a;
    EXPECT_NEAR(dcm_at(plans[0], a, 0.15).dcm, blend_end0(a), 1e-12) << a;
    EXPECT_NEAR(dcm_at(plans[1], a, 0.5).dcm, end1(a), 1e-12) << a;
  }
  // Look-ahead intervals have the omega of the height they start at: the first step ending 2 cm
  // lower puts the R interval (its lead and its hold) on sqrt(g / 0.27); the stop after it starts
  // at 0.29 m again.
  std::vector<StepCommand> lower = commands;
  lower[0].com_height = 0.27;
  const double w1 = std::sqrt(settings().gravity / 0.27);
  const Eigen::Vector2d lower_switch1 = r1 + std::exp(-(w1 * (0.5 - lead1) + w * lead_stop)) * (stop - r1);
  const Eigen::Vector2d lower_end0 = r0 + std::exp(-w1 * lead1) * (lower_switch1 - r0);
  EXPECT_LT((dcm_interval_reference(feet, lower, w, settings(), DcmOptions{}).end_dcm - lower_end0).norm(), 1e-15);

  // A queue ending in a step rests at the midpoint of the final feet: no lead after it.
  const std::span<const StepCommand> only_step(commands.data(), 1);
  const DcmIntervalReference last = dcm_interval_reference(feet, only_step, w, settings(), DcmOptions{});
  EXPECT_LT((last.end_dcm - Eigen::Vector2d(0.025, 0.0)).norm(), 1e-15);
}

TEST(Dcm, TheDcmReachesTheFinalVrpAndTheComConverges) {
  // The forward walk's three 0.7 s stops at (0.20, 0), without settling: the DCM is at the target
  // at rest after the first, then the COM follows x' = -w (x - xi) alone: its gap shrinks e^{-wT}.
  DcmOptions options;
  options.final_settling = false;
  const std::vector<IntervalPlan> plans = plan_walk(test::forward_walk(), options);
  const Eigen::Vector2d target(0.20, 0.0);
  const double w = walk_omega();
  double previous_gap = std::numeric_limits<double>::infinity();
  for (std::size_t k = 4; k < plans.size(); ++k) {
    const IntervalPlan& stop = plans[k];
    double gap = 0.0;
    for (int a = 0; a < 2; ++a) {
      const DcmState end = dcm_at(stop, a, stop.T);
      EXPECT_NEAR(end.dcm, target(a), 1e-12) << k;
      EXPECT_NEAR(end.velocity, 0.0, 1e-11) << k;
      EXPECT_NEAR(stop.axes[static_cast<std::size_t>(a)].trajectory.zmp(stop.T), target(a), 1e-12) << k;
      gap = std::max(gap, std::abs(stop.axes[static_cast<std::size_t>(a)].planned.com_end - target(a)));
    }
    if (k > 4) {
      EXPECT_NEAR(gap / previous_gap, std::exp(-w * stop.T), 1e-6) << k;
    }
    previous_gap = gap;
  }
  EXPECT_LT(previous_gap, 1e-5);
  EXPECT_GT(previous_gap, 0.0);  // converging, not arrived: that is what settling adds

  // With settling the final stop ends with the COM itself at rest on the target.
  DcmOptions settling;
  settling.final_settling = true;
  const std::vector<IntervalPlan> settled = plan_walk(test::forward_walk(), settling);
  const IntervalPlan& last = settled.back();
  EXPECT_STREQ(last.diagnostics.detail, "DCM, final stop settled (closed form)");
  for (std::size_t a = 0; a < 2; ++a) {
    EXPECT_NEAR(last.axes[a].planned.com_end, target(static_cast<Eigen::Index>(a)), 1e-12);
    EXPECT_NEAR(last.axes[a].planned.velocity_end, 0.0, 1e-12);
    EXPECT_NEAR(last.axes[a].trajectory.zmp(last.T), target(static_cast<Eigen::Index>(a)), 1e-12);
  }
}

TEST(Dcm, TheDcmAndItsVelocityAreContinuousAtEveryBlendEndAndSeam) {
  for (const auto& path : test::shipped_scenarios()) {
    const Scenario scenario = load_scenario(path);
    SCOPED_TRACE(scenario.name);
    const std::vector<IntervalPlan> plans = plan_walk(scenario.steps, DcmOptions{}, scenario.initial);
    for (std::size_t k = 0; k < plans.size(); ++k) {
      const IntervalPlan& plan = plans[k];
      for (int a = 0; a < 2; ++a) {
        const auto& pieces = plan.axes[static_cast<std::size_t>(a)].trajectory.pieces();
        for (std::size_t i = 1; i < pieces.size(); ++i) {  // the blend's end
          const DcmState before = dcm_of(pieces[i - 1], plan.omega, pieces[i].t0 - pieces[i - 1].t0);
          const DcmState after = dcm_of(pieces[i], plan.omega, 0.0);
          EXPECT_NEAR(before.dcm, after.dcm, 1e-12) << "interval " << k << " axis " << a;
          EXPECT_NEAR(before.velocity, after.velocity, 1e-11) << "interval " << k << " axis " << a;
        }
        if (k + 1 < plans.size()) {  // the seam (the same omega on both sides here)
          ASSERT_EQ(plans[k + 1].omega, plan.omega);
          const DcmState end = dcm_at(plan, a, plan.T);
          const DcmState next = dcm_at(plans[k + 1], a, 0.0);
          EXPECT_NEAR(end.dcm, next.dcm, 1e-12) << "seam after interval " << k << " axis " << a;
          EXPECT_NEAR(end.velocity, next.velocity, 1e-11) << "seam after interval " << k << " axis " << a;
        }
      }
    }
  }
}

TEST(Dcm, TheDoubleSupportBlendIsTheCubicHermiteDcm) {
  // Interval 1 of the forward walk: over the blend the DCM is the Hermite cubic (written here with
  // the Hermite basis) from the state's DCM, moving as the carried ZMP makes it, to the reference's
  // hand-over point, moving as the support VRP makes it.
  const auto commands = test::forward_walk();
  const std::vector<IntervalPlan> plans = plan_walk(commands);
  const IntervalPlan& plan = plans[1];
  const double w = plan.omega;
  const PlannerState start = plans[0].end_state();
  const DcmIntervalReference reference =
      dcm_interval_reference(start.feet, std::span(commands).subspan(1), w, settings(), DcmOptions{});
  const double h = 0.3 * plan.T;
  for (int a = 0; a < 2; ++a) {
    const double xi0 = start.com.position(a) + start.com.velocity(a) / w;
    const double zmp0 = start.com.position(a) - (*start.com_acceleration)(a) / (w * w);
    const DcmState p0{xi0, w * (xi0 - zmp0)};
    const DcmState p1{reference.blend_end_dcm(a), w * (reference.blend_end_dcm(a) - reference.vrp(a))};
    const LipmPiece& blend = plan.axes[static_cast<std::size_t>(a)].trajectory.pieces().front();
    for (double u : {0.0, 0.1, 0.37, 0.5, 0.81, 1.0}) {
      const double h00 = 2 * u * u * u - 3 * u * u + 1, h10 = u * u * u - 2 * u * u + u;
      const double h01 = -2 * u * u * u + 3 * u * u, h11 = u * u * u - u * u;
      const double hermite = h00 * p0.dcm + h10 * h * p0.velocity + h01 * p1.dcm + h11 * h * p1.velocity;
      EXPECT_NEAR(dcm_of(blend, w, u * h).dcm, hermite, 1e-13) << a << " " << u;
    }
  }
}

TEST(Dcm, TheComIsTheExactLipmResponseToThePlannedVrp) {
  const std::vector<IntervalPlan> plans = plan_walk(test::forward_walk());
  for (std::size_t k = 0; k < plans.size(); ++k) {
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisPlan& axis = plans[k].axes[a];
      EXPECT_NEAR(axis.trajectory.evaluate(0.0).position, axis.problem.initial.position, 1e-15);
      EXPECT_NEAR(axis.trajectory.evaluate(0.0).velocity, axis.problem.initial.velocity, 1e-15);
      const auto reached = test::integrate_lipm(axis.trajectory, axis.problem.initial.position,
                                                axis.problem.initial.velocity);
      EXPECT_NEAR(reached.position, axis.planned.com_end, 1e-10) << k;
      EXPECT_NEAR(reached.velocity, axis.planned.velocity_end, 1e-10) << k;
    }
  }
}

TEST(Dcm, AnSIntervalEndsAtItsTargetAtRest) {
  // start-stop opens with a 0.3 s stop at (0, 0) from standing and closes with one at (0.06, 0):
  // both end with the DCM and the VRP on the target, the DCM at rest; with final settling the
  // closing one ends with the COM itself at rest there.
  const Scenario scenario = test::shipped_scenario("start-stop");
  const std::vector<IntervalPlan> plans = plan_walk(scenario.steps, DcmOptions{}, scenario.initial);
  for (const IntervalPlan* stop : {&plans.front(), &plans.back()}) {
    const Eigen::Vector2d target = stop->command.target.head<2>();
    for (int a = 0; a < 2; ++a) {
      EXPECT_NEAR(dcm_at(*stop, a, stop->T).dcm, target(a), 1e-12);
      EXPECT_NEAR(dcm_at(*stop, a, stop->T).velocity, 0.0, 1e-11);
      EXPECT_NEAR(stop->axes[static_cast<std::size_t>(a)].trajectory.zmp(stop->T), target(a), 1e-12);
    }
  }
  EXPECT_GT(std::abs(plans.back().axes[1].planned.velocity_end), 0.01);  // the COM still converging
  DcmOptions settling;
  settling.final_settling = true;
  const IntervalPlan closing = plan_walk(scenario.steps, settling, scenario.initial).back();
  EXPECT_NEAR(closing.axes[0].planned.com_end, 0.06, 1e-12);
  EXPECT_NEAR(closing.axes[1].planned.com_end, 0.0, 1e-12);
  EXPECT_NEAR(closing.axes[0].planned.velocity_end, 0.0, 1e-12);
  EXPECT_NEAR(closing.axes[1].planned.velocity_end, 0.0, 1e-12);
}

TEST(Dcm, AMeasuredStateIsAbsorbedByTheBlendAndTheSupportVrpStaysOnTheSole) {
  // Interval 2 of the forward walk replanned from a state 5 mm and 3 cm/s off the plan, with no
  // acceleration carried (as measured online): met exactly, the ZMP starts under the COM, and the
  // blend hands over to the same reference: the same DCM at its end and at T, the VRP on the sole.
  const std::vector<IntervalPlan> plans = plan_walk(test::forward_walk());
  const auto commands = test::forward_walk();
  PlannerState measured = plans[1].end_state();
  measured.com.position.head<2>() += Eigen::Vector2d(0.005, -0.005);
  measured.com.velocity.head<2>() += Eigen::Vector2d(0.03, 0.03);
  measured.com_acceleration.reset();
  const DcmPlanner planner(settings(), DcmOptions{});
  auto workspace = planner.make_workspace();
  IntervalPlan replanned;
  planner.plan({measured, std::span(commands).subspan(2)}, *workspace, replanned);
  const double blend_end = 0.3 * replanned.T;
  const Eigen::Vector2d support = replanned.start.feet.right.head<2>();
  for (int a = 0; a < 2; ++a) {
    const auto& trajectory = replanned.axes[static_cast<std::size_t>(a)].trajectory;
    EXPECT_NEAR(trajectory.evaluate(0.0).position, measured.com.position(a), 1e-15);
    EXPECT_NEAR(trajectory.evaluate(0.0).velocity, measured.com.velocity(a), 1e-15);
    EXPECT_EQ(trajectory.zmp(0.0), measured.com.position(a));
    EXPECT_NEAR(dcm_at(replanned, a, blend_end).dcm, dcm_at(plans[2], a, blend_end).dcm, 1e-12);
    EXPECT_NEAR(dcm_at(replanned, a, replanned.T).dcm, dcm_at(plans[2], a, plans[2].T).dcm, 1e-12);
    EXPECT_EQ(trajectory.zmp(0.5 * (blend_end + replanned.T)), support(a));
  }
}

TEST(Dcm, OptionsSetTheBlendTheSupportVrpAndTheSettling) {
  DcmOptions options;
  options.double_support_share = 0.4;
  options.vrp_offset_x = 0.01;
  options.final_settling = true;
  const std::vector<IntervalPlan> plans = plan_walk(test::forward_walk(), options);
  const IntervalPlan& step = plans[1];  // R kicks, the left sole supports
  for (std::size_t a = 0; a < 2; ++a) {
    ASSERT_EQ(step.axes[a].trajectory.pieces().size(), 2u);
    EXPECT_NEAR(step.axes[a].trajectory.pieces()[1].t0, 0.4 * step.T, 1e-15);
  }
  EXPECT_EQ(step.axes[0].trajectory.zmp(0.9 * step.T), step.start.feet.left.x() + 0.01);
  EXPECT_EQ(step.axes[1].trajectory.zmp(0.9 * step.T), step.start.feet.left.y());
  EXPECT_STREQ(plans.back().diagnostics.detail, "DCM, final stop settled (closed form)");
  EXPECT_STREQ(plans[plans.size() - 2].diagnostics.detail, "DCM (closed form)");  // only the final stop
  EXPECT_STREQ(plan_walk(test::forward_walk()).back().diagnostics.detail, "DCM (closed form)");
}

TEST(Dcm, RefusesBadLookAheadCommandsAndBadOptions) {
  const DcmPlanner planner(settings(), DcmOptions{});
  auto workspace = planner.make_workspace();
  IntervalPlan out;
  const auto refused_key = [&](const std::vector<StepCommand>& commands) -> std::string {
    try {
      planner.plan({test::standing_start(), commands}, *workspace, out);
    } catch (const InvalidCommand& e) {
      return e.key();
    }
    return "(accepted)";
  };
  std::vector<StepCommand> commands = test::forward_walk();
  commands[2].T = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(refused_key(commands), "T");
  commands = test::forward_walk();
  commands[3].target.y() = std::numeric_limits<double>::infinity();
  EXPECT_EQ(refused_key(commands), "target");
  commands = test::forward_walk();
  commands[1].com_height = -0.2;  // the third interval would start below the ground
  EXPECT_EQ(refused_key(commands), "com_height");
  EXPECT_EQ(refused_key(test::forward_walk()), "(accepted)");

  DcmOptions no_blend;
  no_blend.double_support_share = 0.0;
  EXPECT_THROW(DcmPlanner(settings(), no_blend), std::invalid_argument);
  EXPECT_THROW(default_registries().planners.create("dcm", settings(), OptionValues({{"switch_share", 1.5}})),
               OptionError);
}

}  // namespace
}  // namespace pedilab
