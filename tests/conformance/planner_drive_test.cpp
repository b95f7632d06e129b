// Every registered planner can be driven (instantiated over the registry, so a planner is driven
// the moment it registers): the first three intervals of the forward walk, played back on the
// simulated robot, run to their end without a crash or a NaN; the run reports how it ended (a
// fall with its time and cause, or a posture the IK cannot reach, is a result) and every
// measurement is finite.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/robot/model_planner_settings.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/joint_servos.hpp"
#include "tests/support/shipped_robot.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

class PlannerDrive : public ::testing::TestWithParam<std::string> {};

TEST_P(PlannerDrive, AShortDriveRunsToItsEndAndReportsHowItEnded) {
  const auto model = test::shipped_robot();
  const Scenario scenario = test::shipped_scenario("walk-forward");
  const auto planner = default_registries().planners.create(GetParam(), planner_settings_for(*model));
  const auto workspace = planner->make_workspace();
  PlanRun run;
  try {
    run = run_plan(GetParam(), *planner, *workspace, scenario);
  } catch (const std::exception& e) {
    GTEST_SKIP() << "not planned (the planner conformance suite owns that): " << e.what();
  }
  ASSERT_GE(run.plans.size(), 3u);
  const std::span<const IntervalPlan> first_three(run.plans.data(), 3);
  DriveSettings settings;
  settings.settle_time = 0.2;
  settings.hold_time = 0.0;  // mid-walk: nothing to hold
  SimulatedDrive sim(model);
  const DriveResult& r = sim.drive.playback(first_three, settings);  // SimulationDiverged fails the test

  double duration = 0.0;
  for (const IntervalPlan& p : first_three) duration += p.T;
  EXPECT_LE(r.end_time, duration + 1e-9);
  switch (r.end) {
    case DriveEnd::Completed:
      EXPECT_NEAR(r.end_time, duration, 1e-9);
      break;
    case DriveEnd::Fell:
      ASSERT_TRUE(r.fall.has_value());
      EXPECT_FALSE(r.fall->detail.empty());
      EXPECT_NEAR(r.fall->time, r.end_time, 1e-9);
      break;
    case DriveEnd::IkFailed:
      EXPECT_NE(r.failure.find("IK"), std::string::npos) << r.failure;
      break;
    case DriveEnd::PlanFailed:
      ADD_FAILURE() << "playback has nothing to plan: " << r.failure;
      break;
  }
  const auto n = static_cast<Eigen::Index>(model->joints().size());
  for (std::size_t k = 0; k < r.samples.size(); ++k) {
    const DriveSample& s = r.samples[k];
    ASSERT_TRUE(s.com.position.allFinite() && s.com.velocity.allFinite() && s.base_position.allFinite() &&
                s.base_orientation.coeffs().allFinite() && s.left_sole.allFinite() && s.right_sole.allFinite())
        << "t = " << s.planned.t;
    ASSERT_TRUE(std::isfinite(s.left_force) && std::isfinite(s.right_force)) << "t = " << s.planned.t;
    if (s.zmp_defined) {
      ASSERT_TRUE(s.zmp.allFinite()) << "t = " << s.planned.t;
    }
    const auto tau = r.torques.col(static_cast<Eigen::Index>(k));
    ASSERT_TRUE(tau.head(n).allFinite());
    ASSERT_TRUE((tau.head(n).array() <= test::servo_field(sim.robot, &JointServo::tau_upper).array() + 1e-12).all());
    ASSERT_TRUE((tau.head(n).array() >= test::servo_field(sim.robot, &JointServo::tau_lower).array() - 1e-12).all());
  }
  const DriveMetrics m = measure_drive(*model, r, sim.robot.contact_threshold());
  for (double v : {m.zmp_error_max, m.zmp_error_rms, m.com_error_max, m.com_error_rms, m.foot_slip_max,
                   m.torque_ratio_max}) {
    EXPECT_TRUE(std::isfinite(v));
  }
  std::cout << fmt::format("{}: three intervals of walk-forward: {} at {:.3f} s{}{}; ZMP RMS {:.1f} mm, COM max {:.1f} mm\n",
                           GetParam(), to_string(r.end), r.end_time, r.fall ? " (" + r.fall->detail + ")" : "",
                           r.failure.empty() ? "" : " (" + r.failure + ")", 1e3 * m.zmp_error_rms,
                           1e3 * m.com_error_max);
}

// gtest names allow letters, digits and underscores only.
std::string planner_case_name(const ::testing::TestParamInfo<std::string>& param) {
  std::string name = param.param;
  for (char& c : name) c = std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
  return name;
}

INSTANTIATE_TEST_SUITE_P(Registered, PlannerDrive, ::testing::ValuesIn(default_registries().planners.names()),
                         planner_case_name);

}  // namespace
}  // namespace pedilab
