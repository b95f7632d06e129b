// Adaptive/predicted_support_margin: what bcr-adaptive spends per candidate pair on the margin
// (four signed distances, one exponential), over the ZMP paths of bcr's forward walk.
// Adaptive/interval_support: the regions it builds once per interval (the hull of both soles).
#include <benchmark/benchmark.h>

#include <vector>

#include "planners/adaptive/support_margin.hpp"
#include "tests/adaptive/adaptive_cases.hpp"

namespace pedilab {
namespace {

struct MarginCase {
  PlanarExponentialZmp zmp;
  IntervalSupport support;
  LiftOff lift_off;
};

std::vector<MarginCase> forward_walk_cases() {
  const Scenario s = test::shipped_scenario("walk-forward");
  const auto plans = test::plan_case(*test::make_planner("bcr"), {s.name, s.initial, s.steps});
  std::vector<MarginCase> out;
  for (const IntervalPlan& p : plans) {
    const IntervalSupport support = interval_support(p, test::robot_planner_settings());
    std::array<std::optional<double>, 2> entries;
    for (std::size_t a = 0; a < 2 && support.stepping; ++a) {
      entries[a] = p.axes[a].trajectory.first_entry(support.sole_ranges[a]);
    }
    out.push_back({{{p.axes[0].planned.zmp_start, p.axes[1].planned.zmp_start},
                    {p.axes[0].planned.zmp_end, p.axes[1].planned.zmp_end},
                    p.command.beta * p.omega},
                   support, lift_off_from_entries(support, entries)});
  }
  return out;
}

void predicted_margin(benchmark::State& state) {
  const auto cases = forward_walk_cases();
  std::size_t i = 0;
  for (auto _ : state) {
    const MarginCase& c = cases[i++ % cases.size()];
    benchmark::DoNotOptimize(predicted_support_margin(c.zmp, c.support, c.lift_off));
  }
}
BENCHMARK(predicted_margin)->Name("Adaptive/predicted_support_margin");

void support_of_interval(benchmark::State& state) {
  const Scenario s = test::shipped_scenario("walk-forward");
  const auto plans = test::plan_case(*test::make_planner("bcr"), {s.name, s.initial, s.steps});
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(interval_support(plans[i++ % plans.size()], test::robot_planner_settings()));
  }
}
BENCHMARK(support_of_interval)->Name("Adaptive/interval_support");

}  // namespace
}  // namespace pedilab
