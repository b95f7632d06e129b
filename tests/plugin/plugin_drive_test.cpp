// A plugin's stabiliser in the drive (the robot layer's test): its correction reaches the robot
// through the whole-body IK and the servos.
#include <gtest/gtest.h>

#include <string>

#include <fmt/format.h>

#include "experiments/drive/drive_run.hpp"
#include "experiments/plan/scenario_plan.hpp"
#include "experiments/registry/default_registries.hpp"

namespace pedilab {
namespace {

const std::string kScenario = std::string(PEDILAB_SOURCE_DIR) + "/experiments/scenarios/walk-forward.yaml";

// The mean over the last standing second of the measured COM from the midpoint of the measured
// soles (y), driven with the COM target shifted by `shift`.
double standing_com_offset(double shift) {
  ScenarioPlan planned = plan_scenario_file(kScenario, {}, PlannerChoice{});
  const StabiliserChoice choice{"com-shift", {fmt::format("shift_y={}", shift)}, {}};
  const DrivenScenario driven = drive_scenario(planned, "bcr", DriveMode::Playback, DriveSettings{}, choice);
  const DriveResult& r = *driven.result;
  EXPECT_TRUE(r.finished_standing()) << r.failure;
  double sum = 0.0;
  int n = 0;
  for (const DriveSample& s : r.samples) {
    if (!s.holding || s.planned.t <= 0.0) continue;  // the hold after the motion, closed loop
    sum += s.com.position.y() - 0.5 * (s.left_sole.y() + s.right_sole.y());
    ++n;
  }
  EXPECT_GT(n, 100);
  return sum / n;
}

TEST(PluginDrive, AStabilisersCorrectionReachesTheRobot) {
  load_plugin(STABILISER_PLUGIN);
  // Standing after the walk, the measured COM moves from the feet by the COM target's shift: the
  // stabiliser's reference goes through the IK and the servos.
  EXPECT_NEAR(standing_com_offset(0.002) - standing_com_offset(0.0), 0.002, 2e-4);
}

}  // namespace
}  // namespace pedilab
