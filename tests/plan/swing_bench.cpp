// Swing/retarget: one retarget of a swing in flight (SwingMotion::retarget), what a stepping layer
// with in_swing costs the tick besides its adjust(); Swing/position-retargeted: one evaluation of
// the retargeted path (the IK target's swing foot, every tick). Swing/retime and
// Swing/position-retimed: the same with a new touchdown (a timing layer in flight: the height and
// yaw quintics as well).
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

void BM_SwingRetime(benchmark::State& state) {
  SwingMotion s = test::right_swing();
  double t = 0.2;
  for (auto _ : state) {
    s.retarget(t, {0.15 + 1e-4 * t, -0.05}, (t < 0.3 ? 0.35 : 0.45) - 1e-4 * t);
    benchmark::DoNotOptimize(s.retime_path.data());
    if (t < 0.39) {
      t += 1e-3;
    } else {  // again from the planned swing
      t = 0.2;
      s = test::right_swing();
    }
  }
}
BENCHMARK(BM_SwingRetime)->Name("Swing/retime");

void BM_SwingPositionRetimed(benchmark::State& state) {
  SwingMotion s = test::right_swing();
  s.retarget(0.2, {0.2, -0.06}, 0.35);
  double t = 0.2;
  for (auto _ : state) {
    benchmark::DoNotOptimize(s.position(t));
    t = t < 0.35 ? t + 1e-3 : 0.2;
  }
}
BENCHMARK(BM_SwingPositionRetimed)->Name("Swing/position-retimed");

}  // namespace
}  // namespace pedilab
