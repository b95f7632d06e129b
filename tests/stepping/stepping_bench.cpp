// Stepping/<layer>/adjust: one boundary's adjustment by each registered stepping layer (the drive
// calls it once per interval, in the tick that starts it), on UT-mu2's right step with the capture
// point 60 mm ahead and 40 mm outward of the plan's: beyond step-timing's ZMP room, so its QP
// (27 active sets of a 3 x 3 system) is solved, not skipped.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/stepping/stepping_layer.hpp"
#include "experiments/registry/default_registries.hpp"

namespace pedilab {
namespace {

SteppingSettings settings() {
  SteppingSettings s;
  s.sole = {0.096172, 0.069172};  // UT-mu2's
  s.leg_reach = 0.311;
  return s;
}

SteppingInput pushed_right_step() {
  SteppingInput in;
  in.commanded.foot = StepFoot::Right;
  in.commanded.target = {0.10, -0.047, 0.0};
  in.commanded.T = 0.5;
  in.nominal.position = {0.05, 0.0, 0.29};
  in.measured = in.nominal;
  in.measured.velocity.head<2>() = Eigen::Vector2d(0.06, -0.04) * std::sqrt(9.80665 / 0.29);
  in.feet.left = {0.05, 0.047, 0.0};
  in.feet.right = {0.0, -0.047, 0.0};
  return in;
}

void adjust(benchmark::State& state, const std::string& name) {
  const auto layer = default_registries().stepping.create(name, settings());
  const SteppingInput in = pushed_right_step();
  StepCommand out;
  SteppingSignals signals;
  for (auto _ : state) {
    benchmark::DoNotOptimize(layer->adjust(in, out, signals));
    benchmark::DoNotOptimize(out);
  }
}

const bool registered = [] {
  for (const std::string& name : default_registries().stepping.names()) {
    benchmark::RegisterBenchmark(("Stepping/" + name + "/adjust").c_str(),
                                 [name](benchmark::State& state) { adjust(state, name); });
  }
  return true;
}();

}  // namespace
}  // namespace pedilab
