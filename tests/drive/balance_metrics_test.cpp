// The driven balance figures against the soles actually loaded (core/driver/balance_metrics.hpp),
// on hand-made samples of UT-mu2 (sole 0.096 x 0.069 m): the DCM's signed distance to the loaded
// soles' hull, the CoP against every touching sole (a light touch included), the edge time, the
// time in the air; and on the paper's walk driven with and without the stabiliser.
#include <gtest/gtest.h>

#include <cmath>

#include "core/driver/balance_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/driver/stabiliser_settings_for.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/drive/drive_fixtures.hpp"

namespace pedilab {
namespace {

constexpr double kThreshold = 1.0;  // [N]

DriveSample standing(double left_force, double right_force) {
  DriveSample s;
  s.left_sole = {0.0, 0.047, 0.0};
  s.right_sole = {0.0, -0.047, 0.0};
  s.left_force = left_force;
  s.right_force = right_force;
  s.com.position = {0.0, 0.0, 0.29};
  s.zmp_defined = true;
  return s;
}

TEST(BalanceMetrics, TheDcmsDistanceToTheLoadedSolesAndTheCopsToTheTouchingOnes) {
  const auto model = test::shipped_robot();
  const SoleGeometry sole = model->sole_geometry();
  DriveResult r;
  r.control_period = 0.001;
  // 1: both loaded, the DCM at the centre: half the sole length from the front and back edges.
  r.samples.push_back(standing(30.0, 30.0));
  // 2: the right sole alone, the DCM moving 0.1 m/s to +y: outside it by (omega^-1 0.1 - half width).
  DriveSample right = standing(0.0, 60.0);
  right.com.position.y() = -0.047;
  right.com.velocity.y() = 0.1;
  right.zmp = {0.0, -0.047 + 0.5 * sole.width - 0.001};  // 1 mm inside its edge: the foot rolling
  r.samples.push_back(right);
  // 3: the left sole touching lightly (below the threshold): the CoP pulled towards it counts
  // against both touching soles, the DCM against the right one alone.
  DriveSample light = standing(0.5, 59.5);
  light.com.position.y() = -0.047;
  light.zmp = {0.0, -0.047 + 0.5 / 60.0 * 0.094};
  r.samples.push_back(light);
  // 4: in the air; 5: holding after the motion (not counted).
  r.samples.push_back(standing(0.0, 0.0));
  DriveSample hold = standing(30.0, 30.0);
  hold.holding = true;
  hold.com.velocity.x() = 5.0;
  r.samples.push_back(hold);
  for (std::size_t k = 0; k < r.samples.size(); ++k) r.samples[k].planned.t = 0.001 * static_cast<double>(k + 1);

  const BalanceMetrics m = measure_balance(*model, r, kThreshold);
  const double omega = std::sqrt(model->gravity() / 0.29);
  const double outside = 0.1 / omega - 0.5 * sole.width;
  EXPECT_NEAR(m.capture_margin_min, -outside, 1e-12);
  EXPECT_NEAR(m.capture_margin_min_time, 0.002, 1e-12);
  EXPECT_NEAR(m.unsupported_time, 0.001, 1e-12);
  // The CoP 1 mm inside the right sole's edge (sample 2) is the least; the light touch's is inside
  // the hull of both soles (sample 3), sample 1's at the centre of the hull.
  EXPECT_NEAR(m.cop_margin_min, 0.001, 1e-12);
  EXPECT_NEAR(m.cop_edge_time, 0.001, 1e-12) << "sample 2 alone is within 2 mm of an edge";
  // Nearest-rank 5th percentile of three margins: the least.
  EXPECT_NEAR(m.capture_margin_p5, -outside, 1e-12);
}

// Driven: the CoP never leaves the touching soles beyond a tilted sole's edge, and the stabiliser
// keeps it off the edges (walk-long online: `none` 0.88 s at an edge, dcm-tracking 0.18 s).
TEST(BalanceMetrics, DrivenTheCopStaysInTheTouchingSolesAndTheStabiliserKeepsItOffTheEdges) {
  test::PlannedScenario walk = test::planned("walk-long");
  SimulatedDrive sim(test::shipped_robot());
  const auto dcm = default_registries().stabilisers.create("dcm-tracking", stabiliser_settings_for(sim.robot));
  double edge_time[2] = {0.0, 0.0};
  for (int with : {0, 1}) {
    DriveSettings settings;
    settings.stabiliser = with ? dcm.get() : nullptr;
    const DriveResult& r = sim.drive.online(*walk.planner, *walk.workspace, walk.scenario.initial, walk.scenario.steps, settings);
    ASSERT_EQ(r.end, DriveEnd::Completed) << r.failure;
    const BalanceMetrics m = measure_balance(*test::shipped_robot(), r, sim.robot.contact_threshold());
    EXPECT_GT(m.cop_margin_min, -0.001) << "[m]";
    EXPECT_LT(m.capture_margin_p5, 0.0) << "walking: the DCM heads for the next foot";
    edge_time[with] = m.cop_edge_time;
  }
  EXPECT_LT(edge_time[1], 0.5 * edge_time[0]);
}

}  // namespace
}  // namespace pedilab
