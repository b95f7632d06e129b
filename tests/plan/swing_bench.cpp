// Swing/retarget: one retarget of a swing in flight (SwingMotion::retarget), what a stepping layer
// with in_swing costs the tick besides its adjust(); Swing/position-retargeted: one evaluation of
// the retargeted path (the IK target's swing foot, every tick).
#include <benchmark/benchmark.h>

#include "core/planning/interval_plan.hpp"
#include "tests/plan/right_swing.hpp"

namespace pedilab {
namespace {

void BM_SwingRetarget(benchmark::State& state) {
  SwingMotion s = test::right_swing();
  double t = 0.2;
  for (auto _ : state) {
    s.retarget(t, {0.15 + 1e-4 * t, -0.05});
    benchmark::DoNotOptimize(s.retarget_path.data());
    t = t < 0.44 ? t + 1e-3 : 0.2;  // tick by tick through the swing, then again
  }
}
BENCHMARK(BM_SwingRetarget)->Name("Swing/retarget");

void BM_SwingPositionRetargeted(benchmark::State& state) {
  SwingMotion s = test::right_swing();
  s.retarget(0.2, {0.2, -0.06});
  double t = 0.2;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.position(t));
    t = t < 0.5 ? t + 1e-3 : 0.2;
  }
}
BENCHMARK(BM_SwingPositionRetargeted)->Name("Swing/position-retargeted");

}  // namespace
}  // namespace pedilab
