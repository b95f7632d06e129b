// Plan/<planner>/walk-forward: plan every interval of the forward walk (no sampling), for every
// registered planner, with the plans' storage reused across iterations.
#include <benchmark/benchmark.h>

#include "core/planning/plan_sequence.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/robot_settings.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

void plan_walk(benchmark::State& state, const std::string& name) {
  const Scenario scenario = test::shipped_scenario("walk-forward");
  const auto planner = default_registries().planners.create(name, test::robot_planner_settings());
  auto workspace = planner->make_workspace();
  std::vector<IntervalPlan> plans;
  plan_sequence(*planner, *workspace, scenario.initial, scenario.steps, plans);  // warm storage
  for (auto _ : state) {
    plan_sequence(*planner, *workspace, scenario.initial, scenario.steps, plans);
    benchmark::DoNotOptimize(plans.data());
    benchmark::ClobberMemory();
  }
  state.counters["intervals"] = static_cast<double>(scenario.steps.size());
}

const bool registered = [] {
  for (const auto& name : default_registries().planners.names()) {
    benchmark::RegisterBenchmark(("Plan/" + name + "/walk-forward").c_str(), plan_walk, name);
  }
  return true;
}();

}  // namespace
}  // namespace pedilab
