// Every registered stabiliser (instantiated over the registry: a stabiliser is tested the moment it
// registers) keeps the contract on synthetic inputs, with no robot model: its workspace is its
// own; a non-finite input is refused and never passed on; standing exactly as planned it corrects
// nothing; a feedback stabiliser moves its desired ZMP the stabilising way (the DCM ahead of the
// plan: the ZMP ahead too, on both axes); the same inputs give the same outputs; its outputs stay
// finite and bounded under random inputs; a step allocates nothing once warm.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "core/stabiliser/stabiliser.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/allocation_counter.hpp"
#include "tests/support/registry_cases.hpp"

namespace pedilab {
namespace {

// A robot like UT-mu2: 6.7 kg, COM 0.29 m high, a 96 x 69 mm sole, ankles 4.8 N m, kp 2000.
StabiliserSettings settings() {
  StabiliserSettings s;
  s.mass = 6.7;
  s.control_period = 0.001;
  s.com_height = 0.29;
  s.sole = {0.096, 0.069};
  for (std::size_t f = 0; f < 2; ++f) {
    s.ankle_from_sole[f] = {-0.0065, 0.0, 0.04};
    s.ankle_limits[f] = {4.8, 4.8};
    s.ankle_stiffness[f] = {1200.0, 2200.0};
  }
  return s;
}

// Standing in double support, the COM over the middle of the feet, the plan at rest there.
struct Standing {
  BalanceReference reference;
  BalanceMeasurement measured;
  Standing() {
    reference.com = {0.0, 0.0, 0.29};
    reference.zmp = {0.0, 0.0};
    reference.feet.left = {0.0, 0.047, 0.0};
    reference.feet.right = {0.0, -0.047, 0.0};
    measured.com.position = reference.com;
    measured.omega = std::sqrt(9.80665 / 0.29);
    const double weight = 6.7 * 9.80665;
    for (std::size_t f = 0; f < 2; ++f) {
      SensedFoot& foot = measured.feet[f];
      foot.sole_centre = f == 0 ? reference.feet.left : reference.feet.right;
      foot.sensor_position = foot.sole_centre + Eigen::Vector3d(-0.0065, 0.0, 0.04);
      foot.force = {0.0, 0.0, 0.5 * weight};
      // The CoP at the sole centre: the torque about the sensor of a vertical force there.
      foot.torque = (foot.sole_centre - foot.sensor_position).cross(foot.force);
      foot.contact = true;
    }
    measured.zmp = {0.0, 0.0};
    measured.zmp_defined = true;
  }
};

class StabiliserContract : public ::testing::TestWithParam<std::string> {
 protected:
  const StabiliserRegistry::Entry& entry() const { return default_registries().stabilisers.at(GetParam()); }
  std::unique_ptr<const Stabiliser> make() const { return entry().create(settings()); }
};

TEST_P(StabiliserContract, RefusesAnotherStabilisersWorkspace) {
  const auto a = make();
  const auto b = make();
  const auto foreign = b->make_workspace();
  Standing s;
  BalanceCommand out;
  EXPECT_THROW(a->reset(s.reference, s.measured, *foreign), ForeignWorkspace);
  EXPECT_THROW(a->step(s.reference, s.measured, *foreign, out), ForeignWorkspace);
}

TEST_P(StabiliserContract, RefusesANonFiniteInput) {
  const auto st = make();
  const auto ws = st->make_workspace();
  BalanceCommand out;
  Standing s;
  st->reset(s.reference, s.measured, *ws);
  Standing bad_com;
  bad_com.measured.com.velocity.x() = std::nan("");
  EXPECT_THROW(st->step(bad_com.reference, bad_com.measured, *ws, out), StabiliserError);
  Standing bad_sensor;
  bad_sensor.measured.feet[1].torque.y() = HUGE_VAL;
  EXPECT_THROW(st->step(bad_sensor.reference, bad_sensor.measured, *ws, out), StabiliserError);
  Standing bad_plan;
  bad_plan.reference.zmp.y() = std::nan("");
  EXPECT_THROW(st->step(bad_plan.reference, bad_plan.measured, *ws, out), StabiliserError);
}

TEST_P(StabiliserContract, StandingExactlyAsPlannedCorrectsNothing) {
  const auto st = make();
  const auto ws = st->make_workspace();
  Standing s;
  st->reset(s.reference, s.measured, *ws);
  BalanceCommand out;
  for (int k = 0; k < 2000; ++k) st->step(s.reference, s.measured, *ws, out);
  EXPECT_LT((out.com - s.reference.com).norm(), 1e-9);
  EXPECT_LT((out.feet.left - s.reference.feet.left).norm(), 1e-9);
  EXPECT_LT((out.feet.right - s.reference.feet.right).norm(), 1e-9);
  for (const Eigen::Quaterniond& q : out.foot_orientation) EXPECT_LT(q.angularDistance(Eigen::Quaterniond::Identity()), 1e-9);
  EXPECT_LT(out.dcm_error.norm(), 1e-12);
  EXPECT_FALSE(out.single_support);
}

TEST_P(StabiliserContract, AFeedbackStabiliserMovesItsZmpTheStabilisingWay) {
  if (!entry().traits.feedback) GTEST_SKIP() << GetParam() << " declares no feedback";
  const auto st = make();
  for (int axis = 0; axis < 2; ++axis) {
    for (double sign : {1.0, -1.0}) {
      const auto ws = st->make_workspace();
      Standing s;
      st->reset(s.reference, s.measured, *ws);
      // The COM moving away from the plan: its DCM 5 mm ahead along the axis.
      s.measured.com.velocity(axis) = sign * 0.005 * s.measured.omega;
      BalanceCommand out;
      st->step(s.reference, s.measured, *ws, out);
      EXPECT_GT(sign * (out.desired_zmp(axis) - s.reference.zmp(axis)), 0.0) << "axis " << axis << " sign " << sign;
      EXPECT_NEAR(out.dcm_error(axis), sign * 0.005, 1e-12);
    }
  }
}

// A sole the contact detector still counts as in contact (its lift-off dwell) but whose sensor
// carries nothing is not in the support: a feedback stabiliser pushed towards it keeps its desired
// ZMP in the other, loaded sole, and switches to single support on it.
TEST_P(StabiliserContract, AnUnloadedSoleIsNotInTheSupportWhateverTheDetectorSays) {
  if (!entry().traits.feedback) GTEST_SKIP() << GetParam() << " declares no feedback";
  const auto st = make();
  const auto ws = st->make_workspace();
  Standing s;
  st->reset(s.reference, s.measured, *ws);
  SensedFoot& lifted = s.measured.feet[0];  // left: in the air, the detector not yet told
  lifted.force.setZero();
  lifted.torque.setZero();
  SensedFoot& stance = s.measured.feet[1];
  stance.force.z() = 6.7 * 9.80665;
  stance.torque = (stance.sole_centre - stance.sensor_position).cross(stance.force);
  s.measured.com.velocity.y() = 0.05 * s.measured.omega;  // the DCM 5 cm towards the lifted foot
  BalanceCommand out;
  for (int k = 0; k < 50; ++k) st->step(s.reference, s.measured, *ws, out);
  EXPECT_TRUE(out.single_support);
  EXPECT_EQ(out.support, StepFoot::Right);
  EXPECT_LE(out.desired_zmp.y(), stance.sole_centre.y() + 0.5 * 0.069 + 1e-12) << "inside the right sole";
  EXPECT_TRUE(out.zmp_saturated);
}

// With touchdown_dwell_ms, a foot the detector has just declared in contact is not in the support
// until its contact has held that long (a ringing swing sensor is no touchdown): the same
// lifted-left stance as above, then the left sensor loaded and declared for 5 ms, then for 7.
TEST_P(StabiliserContract, AContactCountsOnceItHasHeldTheTouchdownDwell) {
  if (!entry().traits.feedback) GTEST_SKIP() << GetParam() << " declares no feedback";
  const auto st = entry().create(settings(), OptionValues({{"touchdown_dwell_ms", 6.0}}));
  const auto ws = st->make_workspace();
  Standing s;
  st->reset(s.reference, s.measured, *ws);
  BalanceCommand out;
  SensedFoot& left = s.measured.feet[0];
  const Eigen::Vector3d loaded = left.force;
  const Eigen::Vector3d loaded_torque = left.torque;
  left.force.setZero();
  left.torque.setZero();
  left.contact = false;
  for (int k = 0; k < 20; ++k) st->step(s.reference, s.measured, *ws, out);
  ASSERT_TRUE(out.single_support);
  left.force = loaded;
  left.torque = loaded_torque;
  left.contact = true;
  for (int k = 0; k < 5; ++k) {  // 5 ms at the 1 ms period
    st->step(s.reference, s.measured, *ws, out);
    EXPECT_TRUE(out.single_support) << k << " ms: not yet a touchdown";
  }
  for (int k = 0; k < 2; ++k) st->step(s.reference, s.measured, *ws, out);
  EXPECT_FALSE(out.single_support) << "held 7 ms: both feet support";
}

TEST_P(StabiliserContract, TheSameInputsGiveTheSameOutputs) {
  const auto st = make();
  std::mt19937_64 rng(7);
  std::normal_distribution<double> noise(0.0, 1.0);
  std::vector<Standing> inputs(300);
  for (Standing& s : inputs) {
    s.measured.com.position.head<2>() += 0.003 * Eigen::Vector2d(noise(rng), noise(rng));
    s.measured.com.velocity.head<2>() += 0.02 * Eigen::Vector2d(noise(rng), noise(rng));
    for (SensedFoot& f : s.measured.feet) f.torque.head<2>() += 0.2 * Eigen::Vector2d(noise(rng), noise(rng));
  }
  std::vector<BalanceCommand> first(inputs.size()), second(inputs.size());
  for (auto* run : {&first, &second}) {
    const auto ws = st->make_workspace();
    st->reset(inputs[0].reference, inputs[0].measured, *ws);
    for (std::size_t k = 0; k < inputs.size(); ++k) st->step(inputs[k].reference, inputs[k].measured, *ws, (*run)[k]);
  }
  for (std::size_t k = 0; k < inputs.size(); ++k) {
    ASSERT_EQ(first[k].com, second[k].com) << k;
    ASSERT_EQ(first[k].feet.left, second[k].feet.left) << k;
    ASSERT_EQ(first[k].desired_zmp, second[k].desired_zmp) << k;
    ASSERT_EQ(first[k].foot_orientation[0].coeffs(), second[k].foot_orientation[0].coeffs()) << k;
  }
}

TEST_P(StabiliserContract, OutputsStayFiniteAndBoundedUnderRandomInputs) {
  const auto st = make();
  const auto ws = st->make_workspace();
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Standing base;
  st->reset(base.reference, base.measured, *ws);
  BalanceCommand out;
  for (int k = 0; k < 5000; ++k) {
    Standing s;
    s.reference.single_support = k % 700 > 400;
    s.reference.support = (k / 700) % 2 ? StepFoot::Left : StepFoot::Right;
    s.measured.com.position.head<2>() += 0.05 * Eigen::Vector2d(u(rng), u(rng));
    s.measured.com.velocity.head<2>() += 0.5 * Eigen::Vector2d(u(rng), u(rng));
    for (SensedFoot& f : s.measured.feet) {
      f.force = {10.0 * u(rng), 10.0 * u(rng), 40.0 * (1.0 + u(rng))};
      f.torque = {2.0 * u(rng), 2.0 * u(rng), 0.2 * u(rng)};
      f.contact = u(rng) > -0.5;
    }
    st->step(s.reference, s.measured, *ws, out);
    ASSERT_TRUE(out.com.allFinite() && out.feet.left.allFinite() && out.feet.right.allFinite()) << k;
    // Corrections stay bounded: within 10 cm of the plan and 0.5 rad of level.
    ASSERT_LT((out.com - s.reference.com).norm(), 0.1) << k;
    ASSERT_LT((out.feet.left - s.reference.feet.left).norm(), 0.1) << k;
    ASSERT_LT((out.feet.right - s.reference.feet.right).norm(), 0.1) << k;
    for (const Eigen::Quaterniond& q : out.foot_orientation) {
      ASSERT_LT(q.angularDistance(Eigen::Quaterniond::Identity()), 0.5) << k;
    }
  }
}

TEST_P(StabiliserContract, AWarmStepAllocatesNothing) {
  const auto st = make();
  const auto ws = st->make_workspace();
  Standing s;
  st->reset(s.reference, s.measured, *ws);
  BalanceCommand out;
  st->step(s.reference, s.measured, *ws, out);
  s.measured.com.velocity.x() = 0.01;
  const long before = test::allocations();
  Eigen::internal::set_is_malloc_allowed(false);
  for (int k = 0; k < 100; ++k) st->step(s.reference, s.measured, *ws, out);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(test::allocations() - before, 0);
}

std::vector<std::string> stabilisers() { return default_registries().stabilisers.names(); }

std::string case_name(const ::testing::TestParamInfo<std::string>& c) { return test::test_name(c.param); }

INSTANTIATE_TEST_SUITE_P(Registered, StabiliserContract, ::testing::ValuesIn(stabilisers()), case_name);

}  // namespace
}  // namespace pedilab
