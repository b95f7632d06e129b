// Stabilised drives on the simulated UT-mu2: `none` is the open-loop drive to the bit (against the
// drive with no stabiliser at all and against a drive stored from before stabilisers existed);
// every registered stabiliser drives the forward walk to its end; dcm-tracking at least halves
// the COM and ZMP tracking errors of walk-long (docs/stabilisers.md "Stabilisers"); a warm closed-loop drive
// allocates nothing.
#include <gtest/gtest.h>

#include <cmath>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/driver/stabiliser_settings_for.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/drive/allocation_check.hpp"
#include "tests/drive/drive_fixtures.hpp"
#include "tests/support/registry_cases.hpp"

namespace pedilab {
namespace {

std::unique_ptr<const Stabiliser> stabiliser(const std::string& name, const MujocoRobot& robot) {
  return default_registries().stabilisers.create(name, stabiliser_settings_for(robot));
}

TEST(StabilisedDrive, NoneIsTheOpenLoopDriveToTheBit) {
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive open_loop(test::shipped_robot()), with_none(test::shipped_robot());
  const auto none = stabiliser("none", with_none.robot);
  DriveSettings settings;
  const DriveResult& a = open_loop.drive.playback(walk.run.plans, settings);
  settings.stabiliser = none.get();
  const DriveResult& b = with_none.drive.playback(walk.run.plans, settings);
  ASSERT_EQ(a.samples.size(), b.samples.size());
  EXPECT_FALSE(b.closed_loop);
  for (std::size_t k = 0; k < a.samples.size(); ++k) {
    ASSERT_EQ(a.samples[k].com.position, b.samples[k].com.position) << k;
    ASSERT_EQ(a.samples[k].base_orientation.coeffs(), b.samples[k].base_orientation.coeffs()) << k;
    ASSERT_EQ(a.torques.col(static_cast<Eigen::Index>(k)), b.torques.col(static_cast<Eigen::Index>(k))) << k;
  }
  // The same drive from before orientation targets and stabilisers existed (commit c98520f, GCC 12
  // Release, sim.csv of `pedilab drive experiments/scenarios/walk-forward.yaml`): the COM at four
  // instants. Equal to the last printed digit on that build; 1e-12 m leaves room for another
  // compiler's rounding only.
  struct Stored {
    std::size_t sample;
    Eigen::Vector3d com;
  };
  const Stored stored[] = {
      {0, {-4.72212027425576e-05, -9.996303708166252e-06, 0.2899557785397782}},
      {999, {0.07294691066213753, 0.0005024305836912811, 0.2899477390628482}},
      {1999, {0.15115881085536487, -0.0005002169688125252, 0.28995296247677044}},
      {3099, {0.15055496857112258, -0.004421627986356289, 0.2899556629410358}},
  };
  ASSERT_EQ(b.samples.size(), 3100u);
  for (const Stored& s : stored) {
    EXPECT_LT((b.samples[s.sample].com.position - s.com).cwiseAbs().maxCoeff(), 1e-12) << "sample " << s.sample;
  }
}

class EveryStabiliser : public ::testing::TestWithParam<std::string> {};

TEST_P(EveryStabiliser, DrivesTheForwardWalkToItsEnd) {
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(test::shipped_robot());
  const auto st = stabiliser(GetParam(), sim.robot);
  DriveSettings settings;
  settings.stabiliser = st.get();
  for (const bool online : {false, true}) {
    const DriveResult& r = online ? sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial,
                                                     walk.scenario.steps, settings)
                                  : sim.drive.playback(walk.run.plans, settings);
    EXPECT_EQ(r.end, DriveEnd::Completed) << (online ? "online: " : "playback: ") << r.failure;
    EXPECT_EQ(r.closed_loop, !st->open_loop());
    for (const DriveSample& s : r.samples) {
      ASSERT_TRUE(s.com.position.allFinite() && s.stabiliser.desired_zmp.allFinite()) << s.planned.t;
    }
  }
}

std::string case_name(const ::testing::TestParamInfo<std::string>& c) { return test::test_name(c.param); }

INSTANTIATE_TEST_SUITE_P(Registered, EveryStabiliser,
                         ::testing::ValuesIn(default_registries().stabilisers.names()), case_name);

// docs/stabilisers.md "Stabilisers": on walk-long with bcr played back, dcm-tracking against none.
TEST(StabilisedDrive, DcmTrackingAtLeastHalvesTheTrackingErrorsOfTheLongWalk) {
  test::PlannedScenario walk = test::planned("walk-long");
  SimulatedDrive sim(test::shipped_robot());
  const auto model = test::shipped_robot();
  DriveSettings settings;
  const DriveMetrics none = measure_drive(*model, sim.drive.playback(walk.run.plans, settings), sim.robot.contact_threshold());
  const auto dcm = stabiliser("dcm-tracking", sim.robot);
  settings.stabiliser = dcm.get();
  const DriveResult& r = sim.drive.playback(walk.run.plans, settings);
  ASSERT_EQ(r.end, DriveEnd::Completed) << r.failure;
  const DriveMetrics stabilised = measure_drive(*model, r, sim.robot.contact_threshold());
  EXPECT_LT(stabilised.com_error_max, 0.5 * none.com_error_max);
  EXPECT_LT(stabilised.zmp_error_rms, 0.5 * none.zmp_error_rms);
  EXPECT_LT(stabilised.com_error_max, 0.005);  // the goal
}

TEST(StabilisedDrive, ASecondClosedLoopOnlineDriveAllocatesNothing) {
  if (!test::allocations_counted()) GTEST_SKIP() << "allocations are not counted under AddressSanitizer";
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(test::shipped_robot());
  const auto dcm = stabiliser("dcm-tracking", sim.robot);
  DriveSettings settings;
  settings.stabiliser = dcm.get();
  test::expect_second_online_drive_allocates_nothing(sim, walk, settings);
}

}  // namespace
}  // namespace pedilab
