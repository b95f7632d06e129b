// IntervalSolve/<solver>: one axis solve of the relaxed problem, inputs varied every iteration so
// the work cannot be hoisted out of the loop.
#include <benchmark/benchmark.h>

#include <vector>

#include "experiments/registry/default_registries.hpp"
#include "tests/support/random_problems.hpp"

namespace pedilab {
namespace {

std::vector<IntervalProblem> problems() {
  test::ProblemGenerator gen(123);
  std::vector<IntervalProblem> out;
  for (int i = 0; i < 1024; ++i) out.push_back(gen.next(gen.uniform(0.3, 1.5)));
  return out;
}

void interval_solve(benchmark::State& state, const std::string& name) {
  const auto solver = default_registries().solvers.create(name, SolverSettings{});
  auto workspace = solver->make_workspace();
  const auto inputs = problems();
  IntervalSolution solution;
  std::size_t i = 0;
  for (auto _ : state) {
    solver->solve(inputs[i++ & 1023], *workspace, solution);
    benchmark::DoNotOptimize(solution);
    benchmark::ClobberMemory();
  }
}

const bool registered = [] {
  for (const auto& name : default_registries().solvers.names()) {
    benchmark::RegisterBenchmark(("IntervalSolve/" + name).c_str(), interval_solve, name);
  }
  return true;
}();

}  // namespace
}  // namespace pedilab
