// Replanning within intervals (DriveSettings::replan_every) on the simulated UT-mu2, bcr online
// with dcm-tracking: every tick replans but an interval's first (its boundary plan) and those in
// its last kReplanGuard; the reference ZMP stays near continuous at each replan (the relaxed
// QP's q1 = kReplanZmpStartWeight on the ZMP in force); the rest starts from the estimated COM
// exactly; two drives are the same to the bit; playback never replans; bad settings are refused.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "core/driver/simulated_drive.hpp"
#include "core/driver/stabiliser_settings_for.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

// The replans a drive's intervals make at `every` seconds on its control grid, counted afresh.
int expected_replans(const DriveResult& r, double every) {
  const double dt = r.control_period;
  int n = 0;
  for (const IntervalRecord& interval : r.intervals) {
    const int steps = static_cast<int>(std::lround(interval.T / dt));
    int last = 0;
    for (int i = 1; i < steps; ++i) {
      if (interval.T - i * dt < kReplanGuard - 1e-9) break;
      if ((i - last) * dt >= every - 1e-9) {
        ++n;
        last = i;
      }
    }
  }
  return n;
}

struct Replanned {
  test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim{test::shipped_robot()};
  std::unique_ptr<const Stabiliser> dcm =
      default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  const DriveResult& online(std::optional<double> every) {
    DriveSettings settings;
    settings.stabiliser = dcm.get();
    settings.replan_every = every;
    return sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, settings);
  }
};

TEST(Replan, EveryTickReplansAllButTheBoundaryAndTheGuardAndKeepsTheZmpNearContinuous) {
  Replanned drive;
  const DriveResult& r = drive.online(0.0);
  ASSERT_EQ(r.end, DriveEnd::Completed) << r.failure;
  EXPECT_EQ(r.replans, expected_replans(r, 0.0));
  EXPECT_EQ(r.replans_refused, 0) << r.replan_refusal;
  std::cout << fmt::format("walk-forward, bcr, dcm-tracking, replanned every tick: {} replans, ZMP jump max {:.3f} mm\n",
                           r.replans, 1e3 * r.replan_zmp_jump_max);
  // Measured 1.9 mm: the ZMP start weighed with q1 = 0.1 against the relaxed goal.
  EXPECT_LT(r.replan_zmp_jump_max, 0.004) << "[m]";
  EXPECT_GT(r.replan_zmp_jump_max, 0.0) << "the start is relaxed, not held exactly";
}

// (Each piece is an exact LIPM solution by construction, and a splice keeps what came before:
// tests/lipm/axis_trajectory_test.cpp; across a replan the state jumps to the estimate.)
TEST(Replan, EachRestStartsExactlyFromTheEstimatedCom) {
  Replanned drive;
  const DriveResult& r = drive.online(0.05);
  ASSERT_EQ(r.end, DriveEnd::Completed) << r.failure;
  EXPECT_EQ(r.replans, expected_replans(r, 0.05));
  // Each spliced piece starts at a replan's tick from the state the drive estimated there (the
  // simulator's truth at the tick before the piece's command): exact initial continuity of the
  // rest, checked against the samples recorded at those ticks.
  for (std::size_t k = 0; k < r.plans.size(); ++k) {
    const IntervalPlan& plan = r.plans[k];
    const double start = r.intervals[k].start_time;
    for (std::size_t a = 0; a < 2; ++a) {
      const auto& pieces = plan.axes[a].trajectory.pieces();
      ASSERT_GT(pieces.size(), 1u) << "interval " << k << " was replanned";
      for (std::size_t p = 1; p < pieces.size(); ++p) {
        const double t = start + pieces[p].t0;
        // The sample whose time is the replan's: the measurement the estimate came from.
        const auto sample = std::find_if(r.samples.begin(), r.samples.end(),
                                         [&](const DriveSample& s) { return std::abs(s.planned.t - t) < 1e-9; });
        ASSERT_NE(sample, r.samples.end());
        const AxisSample x = plan.axes[a].trajectory.evaluate(pieces[p].t0);
        EXPECT_NEAR(x.position, sample->estimated_com.position(static_cast<Eigen::Index>(a)), 1e-12) << k << " " << p;
        EXPECT_NEAR(x.velocity, sample->estimated_com.velocity(static_cast<Eigen::Index>(a)), 1e-12) << k << " " << p;
      }
    }
  }
}

TEST(Replan, IsDeterministicAndPlaybackNeverReplans) {
  Replanned a, b;
  const DriveResult& ra = a.online(0.0);
  const DriveResult& rb = b.online(0.0);
  ASSERT_EQ(ra.samples.size(), rb.samples.size());
  for (std::size_t k = 0; k < ra.samples.size(); ++k) ASSERT_EQ(ra.samples[k].com.position, rb.samples[k].com.position) << k;
  DriveSettings settings;
  settings.stabiliser = a.dcm.get();
  settings.replan_every = 0.0;
  const DriveResult& played = a.sim.drive.playback(a.walk.run.plans, settings);
  EXPECT_EQ(played.replans, 0);
}

TEST(Replan, RefusesANegativeRateAndPlanningAhead) {
  DriveSettings settings;
  settings.replan_every = -0.01;
  EXPECT_THROW(check_drive_settings(settings), std::invalid_argument);
  settings.replan_every = 0.0;
  settings.plan_ahead = PlanAheadSettings{};
  EXPECT_THROW(check_drive_settings(settings), std::invalid_argument);
}

}  // namespace
}  // namespace pedilab
