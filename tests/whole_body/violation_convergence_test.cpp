// The inverse-dynamics ZMP's support violation converges in the sampling period: on every shipped
// scenario planned by bcr, halving kWholeBodySamplePeriod, and halving it again, moves the
// integrated violation by less than 10 %. (With the joint trajectory differenced across seams it
// grew as the period shrank: the seam's acceleration spike is 1/dt high and dt wide.)
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <fmt/format.h>

#include "core/whole_body/whole_body_pipeline.hpp"
#include "tests/support/scenarios.hpp"
#include "tests/whole_body/walk_scenarios.hpp"

namespace pedilab {
namespace {

struct Violation {
  double time = 0.0;      // [s]
  double integral = 0.0;  // [m s]
};

Violation violation_at(const test::PlannedMotion& motion, double period, WholeBodyWorkspace& workspace,
                       WholeBodyResult& result) {
  std::vector<WholeBodyTarget> targets;
  sample_plan_targets(motion.plans, period, targets);
  run_whole_body(test::robot(), targets, {}, workspace, result);
  EXPECT_TRUE(result.ik_ok()) << motion.name;
  return {result.metrics.zmp_margin.violation_time, result.metrics.zmp_margin.violation_integral};
}

TEST(WholeBodyViolation, HalvingTheSamplePeriodMovesTheIntegralByLessThanTenPercent) {
  WholeBodyWorkspace workspace(test::robot());
  WholeBodyResult result;
  int measured = 0;
  for (const auto& file : test::shipped_scenarios()) {
    const Scenario scenario = load_scenario(file);
    test::PlannedMotion motion{scenario.name + " / bcr", scenario.initial, scenario.steps, {}};
    test::plan(motion);
    const double period = kWholeBodySamplePeriod;
    const Violation coarse = violation_at(motion, period, workspace, result);
    const Violation half = violation_at(motion, period / 2, workspace, result);
    const Violation quarter = violation_at(motion, period / 4, workspace, result);
    const std::string figures =
        fmt::format("{}: {:.6f} / {:.6f} / {:.6f} mm s, {:.5f} / {:.5f} / {:.5f} s at dt = {} / {} / {} ms",
                    motion.name, 1e3 * coarse.integral, 1e3 * half.integral, 1e3 * quarter.integral, coarse.time,
                    half.time, quarter.time, 1e3 * period, 1e3 * period / 2, 1e3 * period / 4);
    RecordProperty(scenario.name, figures);
    std::cout << figures << '\n';
    if (quarter.integral == 0.0) {
      EXPECT_EQ(coarse.integral, 0.0) << figures;
      continue;
    }
    EXPECT_LT(std::abs(half.integral - coarse.integral), 0.1 * half.integral) << figures;
    EXPECT_LT(std::abs(quarter.integral - half.integral), 0.1 * quarter.integral) << figures;
    ++measured;
  }
  EXPECT_GE(measured, 1) << "no shipped scenario leaves the support region: the test would be vacuous";
}

}  // namespace
}  // namespace pedilab
