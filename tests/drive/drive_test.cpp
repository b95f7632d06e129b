// The drive loop on the simulated robot: the paper's forward walk played back with bcr (no fall,
// the measured ZMP and COM near the planned ones), online replanning from the measured COM state
// under a push, falls and unreachable plans reported as results, determinism.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/planning/plan_sequence.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

void print(const std::string& what, const DriveResult& r, const DriveMetrics& m) {
  std::cout << fmt::format(
      "{}: {} at {:.3f} s{}; ZMP error max {:.1f} mm (t = {:.3f} s), RMS {:.1f} mm; COM error max {:.1f} mm, RMS "
      "{:.2f} mm; slip max {:.2f} mm; peak torque {:.0f} % ({})\n",
      what, to_string(r.end), r.end_time, r.fall ? " (" + r.fall->detail + ")" : std::string(),
      1e3 * m.zmp_error_max, m.zmp_error_max_time, 1e3 * m.zmp_error_rms, 1e3 * m.com_error_max, 1e3 * m.com_error_rms,
      1e3 * m.foot_slip_max, 100 * m.torque_ratio_max, m.torque_ratio_max_joint);
}

TEST(Drive, PlaybackOfTheForwardWalkWithBcrCompletesAndTracksThePlan) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  SimulatedDrive sim(model);
  const DriveSettings settings;
  const DriveResult& r = sim.drive.playback(walk.run.plans, settings);
  const DriveMetrics m = measure_drive(*model, r, sim.robot.contact_threshold());
  print("walk-forward / bcr playback", r, m);
  ASSERT_EQ(r.end, DriveEnd::Completed) << (r.fall ? r.fall->detail : r.failure);
  EXPECT_FALSE(r.fell());
  double duration = 0.0;
  for (const IntervalPlan& p : walk.run.plans) duration += p.T;
  EXPECT_NEAR(m.duration, duration, 1e-9);
  EXPECT_NEAR(r.end_time, duration + settings.hold_time, 1e-9);
  // Reached on this model (2-core CI machine, deterministic): ZMP RMS 29.1 mm, max 130 mm at a
  // landing; COM max 5.3 mm. The bounds leave some room; the planned ZMP jumps at every seam (the
  // paper's kick) and the measured one cannot, and the LIPM ignores the legs' dynamics.
  EXPECT_LT(m.zmp_error_rms, 0.035) << "measured ZMP against the planned ZMP, RMS [m]";
  EXPECT_LT(m.com_error_max, 0.008) << "measured COM against the planned COM [m]";
  EXPECT_LT(m.foot_slip_max, 0.004) << "[m]";
  EXPECT_LE(m.torque_ratio_max, 1.0 + 1e-12) << "torques never exceed the rating: they saturate";
  // The feet landed where the plan put them.
  const DriveSample& last = r.samples.back();
  const Feet& planned_feet = walk.run.plans.back().feet_end;
  EXPECT_LT((last.left_sole - planned_feet.left).head<2>().norm(), 0.006);
  EXPECT_LT((last.right_sole - planned_feet.right).head<2>().norm(), 0.006);
}

TEST(Drive, OnlineReplansEachIntervalFromTheMeasuredStateUnderAPush) {
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward");
  DriveSettings settings;
  // A moderate lateral push during the second step: 10 N for 0.1 s (1 N s on a 6.7 kg robot).
  settings.pushes.push_back({0.6, 0.1, {0.0, 10.0}});
  SimulatedDrive sim(model);
  const DriveResult& online = sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial,
                                               walk.scenario.steps, settings);
  const DriveMetrics online_metrics = measure_drive(*model, online, sim.robot.contact_threshold());
  print("walk-forward / bcr online, 10 N push", online, online_metrics);
  ASSERT_FALSE(online.samples.empty());
  // The push was applied when asked, and only then.
  for (const DriveSample& s : online.samples) {
    const bool pushed = s.planned.t > 0.6 + 1e-9 && s.planned.t <= 0.7 + 1e-9;
    EXPECT_EQ(s.push.y(), pushed ? 10.0 : 0.0) << "t = " << s.planned.t;
  }
  // Stepwise: every interval started from the measured COM state; bcr meets it exactly.
  for (std::size_t k = 0; k < online.intervals.size() && k < online.plans.size(); ++k) {
    const IntervalRecord& rec = online.intervals[k];
    if (rec.T <= 0.0) break;
    EXPECT_EQ(rec.planned_start.position, rec.measured_start.position) << "interval " << k;
    EXPECT_EQ(rec.planned_start.velocity, rec.measured_start.velocity) << "interval " << k;
    for (std::size_t a = 0; a < 2; ++a) {
      const AxisSample s = online.plans[k].axes[a].trajectory.evaluate(0.0);
      EXPECT_NEAR(s.position, rec.measured_start.position(static_cast<Eigen::Index>(a)), 1e-12);
      EXPECT_NEAR(s.velocity, rec.measured_start.velocity(static_cast<Eigen::Index>(a)), 1e-11);
    }
  }
  // The same push in playback, for the comparison (reported, whatever it shows).
  const DriveResult& playback = sim.drive.playback(walk.run.plans, settings);
  const DriveMetrics playback_metrics = measure_drive(*model, playback, sim.robot.contact_threshold());
  print("walk-forward / bcr playback, 10 N push", playback, playback_metrics);
  for (const DriveSample& s : playback.samples) ASSERT_TRUE(s.com.position.allFinite());
}

TEST(Drive, AHardPushIsAFallReportedWithItsTimeAndCause) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("walk-forward");
  DriveSettings settings;
  settings.pushes.push_back({0.3, 0.2, {0.0, 60.0}});  // 12 N s sideways
  SimulatedDrive sim(model);
  const DriveResult& r = sim.drive.playback(walk.run.plans, settings);
  ASSERT_EQ(r.end, DriveEnd::Fell);
  ASSERT_TRUE(r.fall.has_value());
  EXPECT_GT(r.fall->time, 0.3);
  EXPECT_NEAR(r.end_time, r.fall->time, 1e-12) << "the run ends at the fall";
  EXPECT_FALSE(r.fall->detail.empty());
  std::cout << "60 N push for 0.2 s at t = 0.3 s: fell at " << r.fall->time << " s: " << to_string(r.fall->cause)
            << " (" << r.fall->detail << ")\n";
  for (const DriveSample& s : r.samples) ASSERT_TRUE(s.com.position.allFinite() && s.base_position.allFinite());
}

TEST(Drive, APostureTheIkCannotReachEndsTheRunAsAResult) {
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward");
  // Raise the COM beyond the straight-leg height in the second interval.
  std::vector<StepCommand> commands = walk.scenario.steps;
  commands[1].com_height = 0.40;
  std::vector<IntervalPlan> plans;
  plan_sequence(*walk.planner, *walk.workspace, walk.scenario.initial, commands, plans);
  SimulatedDrive sim(model);
  const DriveResult& r = sim.drive.playback(plans, DriveSettings{});
  ASSERT_EQ(r.end, DriveEnd::IkFailed);
  EXPECT_NE(r.failure.find("IK did not reach"), std::string::npos) << r.failure;
  EXPECT_GT(r.end_time, plans[0].T) << "it ran until the IK gave up in the second interval";
  EXPECT_LT(r.end_time, plans[0].T + plans[1].T);
  EXPECT_FALSE(r.intervals[1].finished);
  std::cout << "unreachable COM height: " << r.failure << "\n";
}

// bcr, except that from the third interval on it holds the ZMP 5 cm behind the COM and says it
// solved: the COM runs 0.41 m away in 0.5 s.
struct RunawayWorkspace final : PlannerWorkspace {
  std::unique_ptr<PlannerWorkspace> bcr;
};

class RunawayFromThirdInterval final : public PlannerWith<RunawayWorkspace> {
 public:
  RunawayFromThirdInterval(const PlannerSettings& settings, std::size_t commands)
      : PlannerWith(settings), bcr_(default_registries().planners.create("bcr", settings)), commands_(commands) {}

 protected:
  std::unique_ptr<RunawayWorkspace> create_workspace() const override {
    auto w = std::make_unique<RunawayWorkspace>();
    w->bcr = bcr_->make_workspace();
    return w;
  }
  void plan_axes(const PlanRequest& request, RunawayWorkspace& w, IntervalPlan& out) const override {
    if (request.commands.size() + 2 > commands_) {
      bcr_->plan(request, *w.bcr, out);
      return;
    }
    for (AxisPlan& axis : out.axes) {
      const double x0 = axis.problem.initial.position;
      axis.trajectory.reset(out.omega, out.T);
      axis.trajectory.add_piece(AxisTrajectory::piece_from_state(out.omega, 0.0, x0, axis.problem.initial.velocity,
                                                                 {x0 - 0.05, 0.0, 0.0, 0.0}));
      axis.planned = trajectory_boundary(axis.trajectory);
    }
  }

 private:
  std::unique_ptr<const Planner> bcr_;
  std::size_t commands_;
};

// Online, a plan of the measured state that diverged is never tracked: the drive stops at its
// interval, saying why, having driven the two before it.
TEST(Drive, OnlineStopsAtAPlanThatDiverged) {
  const auto model = test::shipped_robot();
  const Scenario scenario = test::shipped_scenario("walk-forward");
  const RunawayFromThirdInterval planner(test::robot_planner_settings(), scenario.steps.size());
  auto workspace = planner.make_workspace();
  SimulatedDrive sim(model);
  const DriveResult& r = sim.drive.online(planner, *workspace, scenario.initial, scenario.steps, DriveSettings{});
  ASSERT_EQ(r.end, DriveEnd::PlanFailed) << r.failure;
  EXPECT_NE(r.failure.find("steps[2]: the plan is unsolved (diverged: the COM "), std::string::npos) << r.failure;
  ASSERT_GE(r.intervals.size(), 2u);
  EXPECT_TRUE(r.intervals[0].finished && r.intervals[1].finished);
  EXPECT_NEAR(r.end_time, r.intervals[1].start_time + r.intervals[1].T, 2e-3) << "nothing of the third driven";
  std::cout << "online, diverging from the third interval: " << r.failure << "\n";
}

TEST(Drive, IsDeterministic) {
  const auto model = test::shipped_robot();
  const test::PlannedScenario walk = test::planned("side-step");
  SimulatedDrive a(model), b(model);
  DriveSettings settings;
  settings.pushes.push_back({0.5, 0.05, {3.0, 2.0}});
  const DriveResult& first = a.drive.playback(walk.run.plans, settings);
  b.drive.playback(walk.run.plans, DriveSettings{});  // a used workspace must not matter
  const DriveResult& second = b.drive.playback(walk.run.plans, settings);
  ASSERT_EQ(first.samples.size(), second.samples.size());
  for (std::size_t k = 0; k < first.samples.size(); ++k) {
    ASSERT_EQ(first.samples[k].com.position, second.samples[k].com.position) << k;
    ASSERT_EQ(first.samples[k].zmp, second.samples[k].zmp) << k;
    ASSERT_EQ(first.torques.col(static_cast<Eigen::Index>(k)), second.torques.col(static_cast<Eigen::Index>(k))) << k;
  }
}

TEST(Drive, APerturbedTrialIsDeterministic) {
  // A trial as the experiment runner runs one: perturbation, pushes, COM noise, the kinematic
  // estimator; twice on one drive with another trial in between, and on a fresh one.
  const auto model = test::shipped_robot();
  test::PlannedScenario walk = test::planned("walk-forward");
  ModelPerturbation perturbation;
  for (int b = 0; b < perturbed_link_count(*model); ++b) perturbation.mass_scale.push_back(1.0 + 0.01 * (b % 7 - 3));
  perturbation.trunk_com_offset = {-0.002, 0.003};
  perturbation.friction = 0.8;
  perturbation.servo_gain_scale = 1.1;
  perturbation.latency = 0.002;
  DriveSettings settings;
  settings.pushes.push_back({0.9, 0.1, {4.0, -6.0}});
  settings.estimator.kind = ComEstimatorKind::Kinematic;
  settings.com_noise = {0.001, 11};
  SimulatedDrive a(model), b(model);
  const auto trial = [&](SimulatedDrive& sim, const ModelPerturbation& p, const DriveSettings& s) -> const DriveResult& {
    sim.robot.perturb(p);
    return sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, s);
  };
  const std::vector<DriveSample> first = trial(a, perturbation, settings).samples;
  ModelPerturbation other = perturbation;
  other.servo_gain_scale = 0.8;
  other.latency = 0.0;
  trial(a, other, DriveSettings{});
  const DriveResult& again = trial(a, perturbation, settings);
  const DriveResult& fresh = trial(b, perturbation, settings);
  EXPECT_EQ(again.end, DriveEnd::Completed) << (again.fall ? again.fall->detail : again.failure);
  for (const DriveResult* r : {&again, &fresh}) {
    ASSERT_EQ(r->samples.size(), first.size());
    for (std::size_t k = 0; k < first.size(); ++k) {
      ASSERT_EQ(first[k].com.position, r->samples[k].com.position) << k;
      ASSERT_EQ(first[k].com.velocity, r->samples[k].com.velocity) << k;
      ASSERT_EQ(first[k].estimated_com.velocity, r->samples[k].estimated_com.velocity) << k;
      ASSERT_EQ(first[k].zmp, r->samples[k].zmp) << k;
    }
  }
}

}  // namespace
}  // namespace pedilab
