// Every registered stepping layer (instantiated over the registry: a layer is tested the moment it
// registers) keeps the contract on synthetic boundaries, with no robot model: its default options
// are in their ranges; a non-finite input is refused; a stay command is never moved; on the plan
// (measured = nominal) it moves nothing; a feedback layer moves the step with the capture point's
// offset (ahead: the step ahead; to the side: the step to that side), `none` never moves it; its
// outputs stay finite under random inputs; adjust() allocates nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/stepping/stepping_layer.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/registry_cases.hpp"

namespace pedilab {
namespace {

// UT-mu2's: a 96 x 69 mm sole, the leg 0.311 m from hip to sole (core/robot/model_planner_settings.hpp).
SteppingSettings settings() {
  SteppingSettings s;
  s.sole = {0.096172, 0.069172};
  s.leg_reach = 0.311;
  return s;
}

// walk-forward's first boundary: standing on both feet, a left step of 5 cm commanded.
SteppingInput boundary() {
  SteppingInput in;
  in.commanded.foot = StepFoot::Left;
  in.commanded.target = {0.05, 0.047, 0.0};
  in.commanded.T = 0.5;
  in.nominal.position = {0.0, 0.0, 0.29};
  in.measured = in.nominal;
  in.feet.left = {0.0, 0.047, 0.0};
  in.feet.right = {0.0, -0.047, 0.0};
  return in;
}

class SteppingContract : public ::testing::TestWithParam<std::string> {
 protected:
  const SteppingRegistry::Entry& entry() const { return default_registries().stepping.at(GetParam()); }
  std::unique_ptr<const SteppingLayer> make() const { return entry().create(settings()); }
};

TEST_P(SteppingContract, DefaultOptionsAreInTheirRanges) {
  for (const OptionDescriptor& d : entry().options.all()) {
    OptionValues values;
    values.set(d.key, d.default_value);
    EXPECT_NO_THROW(entry().options.resolve(values)) << d.key;
  }
  EXPECT_FALSE(entry().traits.reference.empty());
  EXPECT_EQ(make()->identity(), !entry().traits.feedback) << "only `none`-like layers are open loop";
}

TEST_P(SteppingContract, RefusesANonFiniteInput) {
  const auto layer = make();
  StepCommand out;
  SteppingSignals signals;
  for (int field = 0; field < 3; ++field) {
    SteppingInput in = boundary();
    if (field == 0) in.measured.velocity.y() = NAN;
    if (field == 1) in.nominal.position.x() = INFINITY;
    if (field == 2) in.feet.right.x() = NAN;
    EXPECT_THROW(layer->adjust(in, out, signals), SteppingError) << field;
  }
}

TEST_P(SteppingContract, NeverMovesAStayCommand) {
  const auto layer = make();
  SteppingInput in = boundary();
  in.commanded.foot = StepFoot::Stay;
  in.commanded.target = {0.02, 0.0, 0.0};
  in.measured.velocity = {0.3, -0.2, 0.0};
  StepCommand out;
  SteppingSignals signals;
  EXPECT_FALSE(layer->adjust(in, out, signals));
  EXPECT_EQ(out.target, in.commanded.target);
  EXPECT_EQ(out.foot, StepFoot::Stay);
}

TEST_P(SteppingContract, OnThePlanItMovesNothing) {
  const auto layer = make();
  const SteppingInput in = boundary();
  StepCommand out;
  SteppingSignals signals;
  EXPECT_FALSE(layer->adjust(in, out, signals));
  EXPECT_EQ(out.target, in.commanded.target);
  EXPECT_EQ(out.T, in.commanded.T);
}

// The capture point 2 cm ahead of and 1 cm left of the plan's (a push forward-left): a feedback
// layer steps forward and to the left of the commanded place; `none` keeps it.
TEST_P(SteppingContract, AFeedbackLayerStepsWithTheCapturePointOffset) {
  const auto layer = make();
  SteppingInput in = boundary();
  const double omega = std::sqrt(settings().gravity / 0.29);
  // An offset beyond what a layer leaves to the stance sole's ZMP (step-timing's ankle_share).
  in.measured.velocity = {0.06 * omega, 0.04 * omega, 0.0};
  StepCommand out;
  SteppingSignals signals;
  const bool moved = layer->adjust(in, out, signals);
  if (!entry().traits.feedback) {
    EXPECT_FALSE(moved);
    EXPECT_EQ(out.target, in.commanded.target);
    return;
  }
  EXPECT_TRUE(moved);
  EXPECT_GT(out.target.x(), in.commanded.target.x());
  EXPECT_GT(out.target.y(), in.commanded.target.y());
  EXPECT_EQ(out.target.z(), in.commanded.target.z()) << "the foot lands on the floor";
}

TEST_P(SteppingContract, OutputsStayFiniteAndWithinReachUnderRandomInputs) {
  const auto layer = make();
  std::mt19937 rng(25);
  std::uniform_real_distribution<double> offset(-0.3, 0.3);
  std::uniform_real_distribution<double> speed(-2.0, 2.0);
  StepCommand out;
  SteppingSignals signals;
  for (int k = 0; k < 2000; ++k) {
    SteppingInput in = boundary();
    in.commanded.foot = k % 2 == 0 ? StepFoot::Left : StepFoot::Right;
    in.commanded.target.y() = k % 2 == 0 ? 0.047 : -0.047;
    in.measured.position.head<2>() += Eigen::Vector2d(offset(rng), offset(rng));
    in.measured.velocity.head<2>() = Eigen::Vector2d(speed(rng), speed(rng));
    ASSERT_NO_THROW(layer->adjust(in, out, signals)) << k;
    ASSERT_TRUE(out.target.allFinite()) << k;
    if (!entry().traits.feedback) continue;
    // Within a straight-legged step of the stance foot: 2 sqrt(0.311^2 - 0.29^2) = 0.2247 m.
    const Eigen::Vector3d& stance = in.feet.of(other_foot(in.commanded.foot));
    ASSERT_LE((out.target - stance).head<2>().norm(), 0.22469 + 1e-9) << k;
  }
}

TEST_P(SteppingContract, AdjustAllocatesNothing) {
  const auto layer = make();
  SteppingInput in = boundary();
  in.measured.velocity = {0.1, -0.2, 0.0};
  StepCommand out;
  SteppingSignals signals;
  layer->adjust(in, out, signals);
  const long before = test::allocations();
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 100; ++k) layer->adjust(in, out, signals);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(test::allocations() - before, 0);
}

std::vector<std::string> layers() { return default_registries().stepping.names(); }

std::string case_name(const ::testing::TestParamInfo<std::string>& c) { return test::test_name(c.param); }

INSTANTIATE_TEST_SUITE_P(Registered, SteppingContract, ::testing::ValuesIn(layers()), case_name);

}  // namespace
}  // namespace pedilab
