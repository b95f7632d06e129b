// Every registered planner over its declared option ranges: one option at a time at the minimum,
// the middle and the maximum of its range (the others at their defaults), on every shipped scenario
// (UT-mu2's, and each other robot's folder with that robot's planner settings), each interval
// either plans with its COM within the leg's reach of the support region at every millisecond or
// reports itself unsolved; a diverged report names a real excursion. Cases come from the registry
// (plugins included), never from a list of names. One CTest case per (planner, option).
//
// Representative values where a range has no admissible end: an open lower end is replaced by
// 1/1000 of the way from it to the default (three decades below a weight's default), an unbounded
// end by the default -/+ 1000 (max(1, |default|)). The middle is geometric for a log-scale range
// with a positive lower end, arithmetic otherwise; integers round it; flags take false and true.
// Under the sanitizers (PEDILAB_SANITIZED) the middle is left out: it runs the code the ends run,
// and the instrumented build's tests are the long pole of CI; the Release build tests all three.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "core/planning/com_reach.hpp"
#include "experiments/conformance/conformance_checks.hpp"
#include "experiments/plan/plan_runner.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/robot/robot_layer.hpp"
#include "tests/support/registry_cases.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

struct OptionCase {
  std::string planner;
  std::string option;  // "" for a planner without options: its defaults alone
};

void PrintTo(const OptionCase& c, std::ostream* os) { *os << c.planner << " " << c.option; }

std::vector<OptionCase> option_cases() {
  std::vector<OptionCase> cases;
  for (const auto& entry : default_registries().planners.entries()) {
    if (entry.options.all().empty()) cases.push_back({entry.name, ""});
    for (const OptionDescriptor& d : entry.options.all()) cases.push_back({entry.name, d.key});
  }
  return cases;
}

// The values an option is tested at (see the file comment), each admissible, without repeats.
std::vector<double> tested_values(const OptionDescriptor& d) {
  if (d.kind == OptionKind::Flag) return {0.0, 1.0};
  constexpr double kUnbounded = 1e299;
  const double reach = 1e3 * std::max(1.0, std::abs(d.default_value));
  double lo = d.range.lower <= -kUnbounded ? d.default_value - reach : d.range.lower;
  const double hi = d.range.upper >= kUnbounded ? d.default_value + reach : d.range.upper;
  if (d.range.lower_open) lo += 1e-3 * (d.default_value - lo);
  double mid = d.range.log_scale && lo > 0.0 ? std::sqrt(lo * hi) : 0.5 * (lo + hi);
  if (d.kind == OptionKind::Integer) mid = std::round(mid);
  std::vector<double> values;
  for (double v : {lo, mid, hi}) {
    if (std::find(values.begin(), values.end(), v) == values.end()) values.push_back(v);
  }
  return values;
}

// The values the registry's options are run at in this build (see the file comment).
std::vector<double> run_values(const OptionDescriptor& d) {
  std::vector<double> values = tested_values(d);
  if (PEDILAB_SANITIZED && values.size() == 3) values.erase(values.begin() + 1);
  return values;
}

// A shipped scenario and the planner settings of its robot (UT-mu2 for the top folder, the robot
// of models/<folder>/ for experiments/scenarios/<folder>/).
struct RobotScenario {
  Scenario scenario;
  PlannerSettings settings;
};

const std::vector<RobotScenario>& robot_scenarios() {
  static const std::vector<RobotScenario> all = [] {
    const std::filesystem::path models = std::filesystem::path(PEDILAB_SOURCE_DIR) / "models";
    std::vector<std::pair<std::filesystem::path, std::filesystem::path>> files;  // scenario, robot.yaml
    for (const auto& s : test::shipped_scenarios()) files.emplace_back(s, models / "ut-mu2" / "robot.yaml");
    for (const auto& folder : std::filesystem::directory_iterator(test::scenario_folder())) {
      if (!folder.is_directory()) continue;
      std::vector<std::filesystem::path> in_folder;
      for (const auto& e : std::filesystem::directory_iterator(folder.path())) {
        if (e.path().extension() == ".yaml") in_folder.push_back(e.path());
      }
      std::sort(in_folder.begin(), in_folder.end());
      for (const auto& s : in_folder) files.emplace_back(s, models / folder.path().filename() / "robot.yaml");
    }
    std::map<std::filesystem::path, PlannerSettings> robots;
    std::vector<RobotScenario> out;
    for (const auto& [scenario, robot] : files) {
      if (!robots.contains(robot)) robots.emplace(robot, load_robot(robot).planner);
      out.push_back({load_scenario(scenario), robots.at(robot)});
    }
    return out;
  }();
  return all;
}

// Every 1 ms and at T, independently of the planner's own check (core/planning/com_reach.hpp): a
// solved interval's COM within the reach of the support region of its time; a diverged one's
// reported excursion real.
std::vector<std::string> reach_failures(const PlanRun& run, const PlannerSettings& settings) {
  std::vector<std::string> failures;
  for (std::size_t k = 0; k < run.plans.size(); ++k) {
    const IntervalPlan& plan = run.plans[k];
    const double reach = com_reach_bound(settings, plan);
    const auto distance = [&](double t) {
      return -plan.support_region(t, settings.sole).signed_distance(plan.sample(t).com.head<2>());
    };
    if (plan.diagnostics.status == SolveStatus::Diverged) {
      const ComExcursion& e = plan.diagnostics.com_excursion;
      if (!(distance(e.time) > reach) || std::abs(distance(e.time) - e.distance) > 1e-9) {
        failures.push_back(fmt::format("interval {}: reported diverged ({}), but the COM is {:.6g} m from the support "
                                       "region there (reach {:.6g} m)", k, describe_outcome(plan.diagnostics),
                                       distance(e.time), reach));
      }
      continue;
    }
    if (plan.diagnostics.status != SolveStatus::Solved) continue;  // reported unsolved
    const int steps = static_cast<int>(std::ceil(plan.T / 1e-3));
    double farthest = -1.0, at = 0.0;
    for (int i = 0; i <= steps; ++i) {
      const double t = i == steps ? plan.T : 1e-3 * i;
      if (const double d = distance(t); d > farthest) farthest = d, at = t;
    }
    if (!(farthest <= reach)) {
      failures.push_back(fmt::format("interval {}: solved with the COM {:.6g} m from the support region at t = {:.4g} s, "
                                     "beyond the reach {:.6g} m", k, farthest, at, reach));
    }
  }
  return failures;
}

class OptionRange : public ::testing::TestWithParam<OptionCase> {};

TEST_P(OptionRange, PlansWithinTheLegsReachOrReportsUnsolved) {
  const OptionCase& c = GetParam();
  const PlannerRegistry::Entry& entry = default_registries().planners.at(c.planner);
  const OptionDescriptor* option = entry.options.find(c.option);
  const std::vector<double> values = option ? run_values(*option) : std::vector<double>{0.0};
  for (const double value : values) {
    OptionValues overrides;
    if (option) overrides.set(option->key, value);
    const std::string label = option ? fmt::format("{}={}", option->key, format_option_value(*option, value)) : "defaults";
    for (const RobotScenario& s : robot_scenarios()) {
      if (!entry.traits.turns && turns(s.scenario)) continue;  // refused naming yaw_deg (ConformanceTurning)
      const std::unique_ptr<const Planner> planner = entry.create(s.settings, overrides);
      const std::unique_ptr<PlannerWorkspace> workspace = planner->make_workspace();
      PlanRun run;
      try {
        run = run_plan(c.planner, *planner, *workspace, s.scenario);
      } catch (const NumericalError&) {
        continue;  // reported: a non-finite plan is refused, never passed on
      }
      for (const std::string& failure : reach_failures(run, s.settings)) {
        ADD_FAILURE() << c.planner << " " << label << " on " << s.scenario.name << ": " << failure;
      }
    }
  }
}

TEST(OptionRangeCoverage, EveryRegisteredPlannerHasACase) {
  std::vector<std::string> covered;
  for (const OptionCase& c : option_cases()) covered.push_back(c.planner);
  for (const std::string& name : default_registries().planners.names()) {
    EXPECT_NE(std::find(covered.begin(), covered.end(), name), covered.end()) << name;
  }
  EXPECT_GT(robot_scenarios().size(), test::shipped_scenarios().size()) << "no other robot's scenarios found";
}

// The rule for representative values, on the kinds of range the registry declares.
TEST(OptionRangeValues, MinimumMiddleAndMaximumOfEachKindOfRange) {
  OptionDescriptor margin{"margin", OptionKind::Real, 0.0, {.lower = 0.0, .upper = 0.03}};
  EXPECT_EQ(tested_values(margin), (std::vector<double>{0.0, 0.015, 0.03}));
  OptionDescriptor weight{"w", OptionKind::Real, 1.0, {.lower = 0.0, .upper = 1e6, .lower_open = true, .log_scale = true}};
  const std::vector<double> w = tested_values(weight);
  ASSERT_EQ(w.size(), 3u);
  EXPECT_DOUBLE_EQ(w[0], 1e-3);
  EXPECT_DOUBLE_EQ(w[1], std::sqrt(1e-3 * 1e6));
  EXPECT_DOUBLE_EQ(w[2], 1e6);
  OptionDescriptor steps{"n", OptionKind::Integer, 16.0, {.lower = 1.0, .upper = 64.0}};
  EXPECT_EQ(tested_values(steps), (std::vector<double>{1.0, 33.0, 64.0}));
  OptionDescriptor flag{"f", OptionKind::Flag, 0.0, {.lower = 0.0, .upper = 1.0}};
  EXPECT_EQ(tested_values(flag), (std::vector<double>{0.0, 1.0}));
  OptionDescriptor open{"o", OptionKind::Real, 2.0, {}};
  EXPECT_EQ(tested_values(open), (std::vector<double>{-1998.0, 2.0, 2002.0}));
}

std::string case_name(const ::testing::TestParamInfo<OptionCase>& info) {
  return test::test_name(info.param.planner + (info.param.option.empty() ? "" : "_" + info.param.option));
}

INSTANTIATE_TEST_SUITE_P(Registry, OptionRange, ::testing::ValuesIn(option_cases()), case_name);

}  // namespace
}  // namespace pedilab
