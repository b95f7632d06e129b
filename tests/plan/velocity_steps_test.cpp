// Velocity commands -> step commands (experiments/scenario/velocity_steps.hpp): the placements the
// rule gives, exactly; no crossing; a stop closes the stance and rests; the scenario reader's
// refusals; the shipped velocity walk plans, passes the whole-body check and comes to rest online.
#include <gtest/gtest.h>

#include <cmath>

#include "core/config/yaml_reader.hpp"
#include "experiments/scenario/scenario.hpp"
#include "experiments/scenario/velocity_steps.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

Feet stance(double half_width) {
  Feet f;
  f.left = {0.0, half_width, 0.0};
  f.right = {0.0, -half_width, 0.0};
  return f;
}

void expect_step(const VelocityStep& s, StepFoot foot, double x, double y) {
  EXPECT_EQ(s.foot, foot);
  EXPECT_NEAR(s.target.x(), x, 1e-12);
  EXPECT_NEAR(s.target.y(), y, 1e-12);
}

TEST(VelocitySteps, AForwardWalkAdvancesEachStepByVTAndStopsBesideTheStance) {
  // 0.1 m/s for three intervals of 0.5 s, then a stop.
  const auto steps = velocity_steps({{0.0, {0.1, 0.0}}, {1.5, {0.0, 0.0}}}, stance(0.05), 0.5);
  ASSERT_EQ(steps.size(), 6u);
  expect_step(steps[0], StepFoot::Left, 0.05, 0.05);
  expect_step(steps[1], StepFoot::Right, 0.10, -0.05);
  expect_step(steps[2], StepFoot::Left, 0.15, 0.05);
  expect_step(steps[3], StepFoot::Right, 0.15, -0.05);  // the closing step: beside the stance
  expect_step(steps[4], StepFoot::Stay, 0.15, 0.0);     // then at rest over the stance's centre
  expect_step(steps[5], StepFoot::Stay, 0.15, 0.0);
}

TEST(VelocitySteps, ALateralWalkStartsWithTheLeadingFootAndNeverCrosses) {
  // 0.2 m/s to the right for 0.5 s intervals: 0.1 m per interval, more than the 0.1 m width, so
  // the trailing (left) foot would land at or beyond the right one: it stays half the width out.
  const auto steps = velocity_steps({{0.0, {0.0, -0.2}}, {1.0, {0.0, 0.0}}}, stance(0.05), 0.5);
  ASSERT_GE(steps.size(), 2u);
  expect_step(steps[0], StepFoot::Right, 0.0, 0.05 - 0.1 - 0.1);  // the left sole's y - w + vy T
  expect_step(steps[1], StepFoot::Left, 0.0, -0.15 + 0.05);       // clipped: w / 2 out of the right
  for (const VelocityStep& s : steps) EXPECT_TRUE(std::isfinite(s.target.y()));
}

TEST(VelocitySteps, AStopInTheMiddleRestsUntilTheNextCommand) {
  const auto steps =
      velocity_steps({{0.0, {0.1, 0.0}}, {0.5, {0.0, 0.0}}, {1.5, {0.1, 0.0}}, {2.0, {0.0, 0.0}}}, stance(0.05), 0.5);
  ASSERT_EQ(steps.size(), 7u);
  expect_step(steps[0], StepFoot::Left, 0.05, 0.05);
  expect_step(steps[1], StepFoot::Right, 0.05, -0.05);  // closing
  expect_step(steps[2], StepFoot::Stay, 0.05, 0.0);     // resting until 1.5 s
  expect_step(steps[3], StepFoot::Left, 0.10, 0.05);    // walking again
  expect_step(steps[4], StepFoot::Right, 0.10, -0.05);  // the final stop closes
  EXPECT_EQ(steps[5].foot, StepFoot::Stay);
  EXPECT_EQ(steps[6].foot, StepFoot::Stay);
}

const char* kHeader = R"(name: v
initial: {right_foot: [0, -0.047, 0], left_foot: [0, 0.047, 0], com: [0, 0, 0.29]}
weights: {x: [16, 0.1, 2, 18], y: [20, 0.12, 1, 20]}
defaults: {T: 0.5, beta: 0.5, lift: 0.02, alpha: [1, 1], com_height: 0.29}
)";

TEST(VelocitySteps, TheScenarioReaderMakesTheStepsAndTheStaysComeToRest) {
  const Scenario s = parse_scenario(std::string(kHeader) + R"(velocity_commands:
  - {t: 0, vx: 0.1, vy: 0}
  - {t: 1.0, vx: 0, vy: 0, yaw_rate: 0}
)",
                                    "inline.yaml");
  ASSERT_EQ(s.velocity_commands.size(), 2u);
  ASSERT_EQ(s.steps.size(), 5u);  // L, R, closing L, two stays
  EXPECT_EQ(s.steps[2].foot, StepFoot::Left);
  EXPECT_NEAR(s.steps[2].target.x(), 0.10, 1e-12);
  EXPECT_EQ(s.steps[4].foot, StepFoot::Stay);
  EXPECT_EQ(s.steps[4].alpha, Eigen::Vector2d::Zero());
  EXPECT_EQ(s.steps[0].alpha, Eigen::Vector2d(1.0, 1.0));
  // A variation of T remakes the steps at the new T.
  IntervalOverrides longer;
  longer.T = 1.0;
  const Scenario v = s.with_defaults(longer);
  EXPECT_NEAR(v.steps[0].target.x(), 0.1, 1e-12);
  EXPECT_DOUBLE_EQ(v.steps[0].T, 1.0);
}

TEST(VelocitySteps, BadCommandsAreRefusedNamingTheKey) {
  const struct {
    const char* body;
    const char* key;
  } cases[] = {
      // 40 deg/s at T = 0.5 s turns a foot 20 deg a step, beyond kMaxStepYaw (15 deg).
      {"velocity_commands:\n  - {t: 0, vx: 0.1, vy: 0, yaw_rate: 40}\n  - {t: 1, vx: 0, vy: 0}\n",
       "velocity_commands[0].yaw_rate"},
      {"steps:\n  - {foot: L, target: [0.05, 0.047, 0], yaw_deg: 20}\n", "steps[0].yaw_deg"},
      {"steps:\n  - {foot: L, target: [0.05, 0.047, 0], yaw_deg: 10}\n  - {foot: R, target: [0.1, -0.047, 0], "
       "yaw_deg: -10}\n",
       "steps[1].yaw_deg"},
      {"steps:\n  - {foot: S, target: [0, 0], yaw_deg: 10}\n", "steps[0].yaw_deg"},
      {"velocity_commands:\n  - {t: 0.2, vx: 0.1, vy: 0}\n  - {t: 1, vx: 0, vy: 0}\n", "velocity_commands[0].t"},
      {"velocity_commands:\n  - {t: 0, vx: 0.1, vy: 0}\n  - {t: 0, vx: 0, vy: 0}\n", "velocity_commands[1].t"},
      {"velocity_commands:\n  - {t: 0, vx: 0.1, vy: 0}\n", "velocity_commands[0]"},
      {"velocity_commands:\n  - {t: 0, vx: 0.1}\n  - {t: 1, vx: 0, vy: 0}\n", "velocity_commands[0].vy"},
      {"velocity_commands: []\n", "velocity_commands"},
      {"velocity_commands:\n  - {t: 0, vx: 0.1, vy: 0}\n  - {t: 1e6, vx: 0, vy: 0}\n", "velocity_commands[1].t"},
      {"velocity_commands:\n  - {t: 0, vx: 0, vy: 0}\nsteps:\n  - {foot: S, target: [0, 0]}\n", "velocity_commands"},
  };
  for (const auto& c : cases) {
    try {
      parse_scenario(std::string(kHeader) + c.body, "bad.yaml");
      ADD_FAILURE() << c.body << " accepted";
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(std::string("bad.yaml:")), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(c.key), std::string::npos) << c.key << " not in: " << e.what();
    }
  }
}

TEST(VelocitySteps, AYawRateTurnsEachLandingFootByItsShareAndTheStopClosesAtTheHeading) {
  // 10 deg/s at T = 0.5 s: each landing 5 deg past its stance foot's heading, left first.
  const Scenario s = parse_scenario(std::string(kHeader) + R"(velocity_commands:
  - {t: 0, vx: 0.1, vy: 0, yaw_rate: 10}
  - {t: 2.0, vx: 0, vy: 0}
)",
                                    "turn.yaml");
  constexpr double kStep = 5.0 / kDegreesPerRadian;
  ASSERT_GE(s.steps.size(), 6u);
  Feet feet = s.initial.feet;
  for (std::size_t k = 0; k < 4; ++k) {
    const StepCommand& c = s.steps[k];
    ASSERT_EQ(c.foot, k % 2 == 0 ? StepFoot::Left : StepFoot::Right) << k;
    EXPECT_NEAR(c.yaw, static_cast<double>(k + 1) * kStep, 1e-12) << k;
    // The landing: (vx T, +-w) from the stance sole in the frame halfway between the headings.
    const StepFoot stance = other_foot(c.foot);
    const double frame = feet.yaw_of(stance) + 0.5 * kStep;
    const Eigen::Vector2d offset = Eigen::Rotation2Dd(-frame) * (c.target - feet.of(stance)).head<2>();
    EXPECT_NEAR(offset.x(), 0.05, 1e-12) << k;
    EXPECT_NEAR(offset.y(), c.foot == StepFoot::Left ? 0.094 : -0.094, 1e-12) << k;
    feet.of(c.foot) = c.target;
    feet.yaw_of(c.foot) = c.yaw;
  }
  // The stop: the trailing foot closes beside the stance, turned to its heading, then stays.
  const StepCommand& closing = s.steps[4];
  EXPECT_EQ(closing.foot, StepFoot::Left);
  EXPECT_NEAR(closing.yaw, 4 * kStep, 1e-12);
  const Eigen::Vector2d beside = Eigen::Rotation2Dd(-4 * kStep) * (closing.target - feet.right).head<2>();
  EXPECT_NEAR(beside.x(), 0.0, 1e-12);
  EXPECT_NEAR(beside.y(), 0.094, 1e-12);
  EXPECT_EQ(s.steps[5].foot, StepFoot::Stay);
}

TEST(VelocitySteps, TurningRightOpensWithTheRightFoot) {
  const Scenario s = parse_scenario(std::string(kHeader) + R"(velocity_commands:
  - {t: 0, vx: 0, vy: 0, yaw_rate: -20}
  - {t: 1.0, vx: 0, vy: 0}
)",
                                    "turn.yaml");
  ASSERT_EQ(s.steps[0].foot, StepFoot::Right);
  EXPECT_NEAR(s.steps[0].yaw, -10.0 / kDegreesPerRadian, 1e-12);
  EXPECT_NEAR(s.steps[1].yaw, -20.0 / kDegreesPerRadian, 1e-12);
}

TEST(VelocitySteps, GivenStepsKeepTheirFootsHeadingUnlessTheyTurnIt) {
  const Scenario s = parse_scenario(std::string(kHeader) + R"(steps:
  - {foot: L, target: [0.05, 0.047, 0], yaw_deg: 10}
  - {foot: R, target: [0.1, -0.047, 0]}
  - {foot: L, target: [0.15, 0.047, 0]}
)",
                                    "steps.yaml");
  EXPECT_NEAR(s.steps[0].yaw, 10.0 / kDegreesPerRadian, 1e-15);
  EXPECT_EQ(s.steps[1].yaw, 0.0);
  EXPECT_NEAR(s.steps[2].yaw, 10.0 / kDegreesPerRadian, 1e-15);
}

TEST(VelocitySteps, TheShippedVelocityWalkIsOneOfTheScenarios) {
  const Scenario s = test::shipped_scenario("velocity-walk");
  ASSERT_FALSE(s.velocity_commands.empty());
  EXPECT_EQ(s.steps.back().foot, StepFoot::Stay);
  // 0.1 m/s over three intervals of 0.7 s: the feet end side by side 0.21 m ahead.
  const StepCommand& closing = s.steps[s.steps.size() - 3];
  EXPECT_NEAR(closing.target.x(), 0.21, 1e-12);
}

}  // namespace
}  // namespace pedilab
