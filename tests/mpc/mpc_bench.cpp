// Mpc/qp_solve: one horizon QP of the mpc planner as it solves it along a walk: H factorised once,
// warm-started from the previous QP's active rows (as the planner passed them). The QPs are those
// of the forward walk (every period of every interval, recorded through the planner's observer),
// solved in turn, one per iteration. Variants:
//   Mpc/qp_solve_cold          the same QPs, no warm start
//   Mpc/qp_solve_refactorised  no warm start and H factorised every time (no factor reuse)
//   .../binding                the QPs of the walk planned with Herdt et al.'s velocity tracking
//                              and no ZMP reference (weights.zmp 0, weights.velocity 1), whose
//                              support polygons bind: with the defaults no row is ever active.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "tests/mpc/horizon_recorder.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

enum class Start { Warm, Cold, Refactorised };

MpcOptions binding_options() {
  MpcOptions o;
  o.weights = {.jerk = 1e-6, .zmp = 0.0, .velocity = 1.0};
  return o;
}

const std::vector<test::RecordedQp>& walk_qps(bool binding) {
  static std::map<bool, std::vector<test::RecordedQp>> cache;
  auto [it, inserted] = cache.try_emplace(binding);
  if (inserted) {
    const Scenario scenario = test::shipped_scenario("walk-forward");
    it->second = test::plan_recorded(binding ? binding_options() : MpcOptions{}, scenario.initial, scenario.steps).qps;
  }
  return it->second;
}

void qp_solve(benchmark::State& state, Start start, bool binding) {
  const std::vector<test::RecordedQp>& qps = walk_qps(binding);
  const MpcOptions options;
  DenseQpSolver solver({2 * options.horizon_steps, 0, SupportRegion::kMaxVertices * options.horizon_steps},
                       {.max_iterations = options.max_iterations});
  solver.set_hessian(qps.front().qp.H);  // one H along the walk (one period, one COM height)
  std::size_t i = 0;
  long iterations = 0, active = 0, solves = 0, failures = 0;
  for (auto _ : state) {
    const test::RecordedQp& r = qps[i];
    i = i + 1 == qps.size() ? 0 : i + 1;
    if (start == Start::Refactorised) solver.set_hessian(r.qp.H);
    const std::span<const int> warm = start == Start::Warm ? std::span<const int>(r.warm_rows) : std::span<const int>();
    failures += solver.solve(r.qp.g, r.qp.A_in, r.qp.b_in, warm) != SolveStatus::Solved;
    iterations += solver.iterations();
    active += static_cast<long>(solver.active_inequalities().size());
    ++solves;
    benchmark::DoNotOptimize(solver.solution().data());
    benchmark::ClobberMemory();
  }
  state.counters["qps"] = static_cast<double>(qps.size());
  state.counters["iterations_per_qp"] = static_cast<double>(iterations) / static_cast<double>(solves);
  state.counters["active_per_qp"] = static_cast<double>(active) / static_cast<double>(solves);
  if (failures > 0) state.SkipWithError("a horizon QP was not solved");
}

const bool registered = [] {
  for (const bool binding : {false, true}) {
    const std::string suffix = binding ? "/binding" : "";
    benchmark::RegisterBenchmark(("Mpc/qp_solve" + suffix).c_str(), qp_solve, Start::Warm, binding);
    benchmark::RegisterBenchmark(("Mpc/qp_solve_cold" + suffix).c_str(), qp_solve, Start::Cold, binding);
    benchmark::RegisterBenchmark(("Mpc/qp_solve_refactorised" + suffix).c_str(), qp_solve, Start::Refactorised,
                                 binding);
  }
  return true;
}();

}  // namespace
}  // namespace pedilab
