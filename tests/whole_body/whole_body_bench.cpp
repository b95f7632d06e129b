// Benchmarks of the whole-body layer on the forward walk at 1 kHz:
//   WholeBody/ik_step   one control step of the IK, warm-started from the previous step, converged
//   WholeBody/id_sample one inverse-dynamics sample (wrench, ZMP, shared foot wrenches, torques)
#include <benchmark/benchmark.h>

#include "core/whole_body/inverse_dynamics.hpp"
#include "core/whole_body/whole_body_ik.hpp"
#include "core/whole_body/whole_body_pipeline.hpp"
#include "tests/whole_body/walk_scenarios.hpp"

namespace pedilab {
namespace {

const std::vector<WholeBodyTarget>& walk_at_one_kilohertz() {
  static const std::vector<WholeBodyTarget> targets = test::targets_of(test::forward_walk(), 0.001);
  return targets;
}

void ik_step(benchmark::State& state) {
  const auto model = test::robot();
  const WholeBodyIk ik(model);
  IkWorkspace ws(model);
  const auto& targets = walk_at_one_kilohertz();
  // Walk the series forward, each solve warm-started from the previous control step; at its end,
  // start over (untimed) from a cold solve of the first two steps.
  std::size_t k = targets.size();
  std::int64_t iterations = 0, failures = 0;
  for (auto _ : state) {
    if (++k >= targets.size()) {
      state.PauseTiming();
      ik.reset(ws);
      ik.solve(targets[0], ws);
      ik.solve(targets[1], ws);
      k = 2;
      state.ResumeTiming();
    }
    const IkResult r = ik.solve(targets[k], ws);
    iterations += r.iterations;
    failures += r.converged ? 0 : 1;
  }
  state.counters["iterations"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["failures"] = static_cast<double>(failures);
}
BENCHMARK(ik_step)->Name("WholeBody/ik_step");

void id_sample(benchmark::State& state) {
  const auto model = test::robot();
  const auto& targets = walk_at_one_kilohertz();
  static const WholeBodyResult run = run_whole_body(model, targets);
  const InverseDynamics id(model);
  InverseDynamicsWorkspace ws(model);
  Eigen::VectorXd tau(model->joints().size());
  std::size_t k = 0;
  for (auto _ : state) {
    const auto c = static_cast<Eigen::Index>(k);
    const InverseDynamicsSample s = id.evaluate(run.joints.qpos.col(c), run.joints.qvel.col(c), run.joints.qacc.col(c),
                                                targets[k].phase, targets[k].support, ws, tau);
    benchmark::DoNotOptimize(s.zmp);
    benchmark::DoNotOptimize(tau.data());
    k = k + 1 < targets.size() ? k + 1 : 0;
  }
}
BENCHMARK(id_sample)->Name("WholeBody/id_sample");

}  // namespace
}  // namespace pedilab
