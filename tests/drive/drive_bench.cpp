// Benchmarks of a whole drive on the simulated robot, planning and IK included (playback: the
// scenario planned with bcr, then IK at 1 kHz and the MuJoCo simulation at 2 kHz, with the 0.5 s
// settling before and the 0.5 s hold after the motion):
//   Drive/bcr/walk-forward  the paper's forward walk (2.6 s of motion)
//   Drive/bcr/walk-long     the shipped 10.2 s forward walk: the ">= 10x real time" figure
//   Trial/bcr/walk-long/online  one experiment trial of that walk as the runner runs it: the model
//                           perturbed (every link's mass, the trunk COM, friction, servo gains, a
//                           1.5 ms reference latency), a push, bcr replanning every interval from
//                           the kinematic estimator's COM with 1 mm of noise (goal: <= 1 s)
// Counters: simulated seconds per wall second (real_time_factor) and the motion's duration.
#include <benchmark/benchmark.h>

#include <cmath>

#include "core/driver/simulated_drive.hpp"
#include "core/planning/plan_sequence.hpp"
#include "tests/drive/drive_fixtures.hpp"
#include "tests/support/shipped_robot.hpp"

namespace pedilab {
namespace {

void drive_scenario(benchmark::State& state, const char* scenario) {
  const auto model = test::shipped_robot();
  const Scenario s = test::shipped_scenario(scenario);
  const auto planner = default_registries().planners.create("bcr", test::robot_planner_settings());
  const auto workspace = planner->make_workspace();
  SimulatedDrive sim(model);
  const DriveSettings settings;
  std::vector<IntervalPlan> plans;
  double simulated = 0.0, motion = 0.0;
  for (auto _ : state) {
    plan_sequence(*planner, *workspace, s.initial, s.steps, plans);
    const DriveResult& r = sim.drive.playback(plans, settings);
    if (r.end != DriveEnd::Completed) state.SkipWithError(to_string(r.end));
    simulated += static_cast<double>(r.samples.size()) * r.control_period + settings.settle_time;
    motion = r.end_time - settings.hold_time;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["motion_s"] = motion;
}

void perturbed_online_trial(benchmark::State& state, const char* scenario) {
  const auto model = test::shipped_robot();
  const Scenario s = test::shipped_scenario(scenario);
  const auto planner = default_registries().planners.create("bcr", test::robot_planner_settings());
  const auto workspace = planner->make_workspace();
  SimulatedDrive sim(model);
  ModelPerturbation perturbation;  // values a runner might draw
  for (int b = 0; b < perturbed_link_count(*model); ++b) {
    perturbation.mass_scale.push_back(1.0 + 0.08 * std::sin(2.3 * b));
  }
  perturbation.trunk_com_offset = {0.003, -0.002};
  perturbation.friction = 0.75;
  perturbation.servo_gain_scale = 0.9;
  perturbation.latency = 0.0015;
  DriveSettings settings;
  settings.pushes.push_back({3.1, 0.1, {0.0, 8.0}});  // 0.8 N s sideways
  settings.estimator.kind = ComEstimatorKind::Kinematic;
  settings.com_noise = {0.001, 1};
  double simulated = 0.0, motion = 0.0;
  for (auto _ : state) {
    sim.robot.perturb(perturbation);
    const DriveResult& r = sim.drive.online(*planner, *workspace, s.initial, s.steps, settings);
    if (r.end != DriveEnd::Completed) state.SkipWithError(to_string(r.end));
    simulated += static_cast<double>(r.samples.size()) * r.control_period + settings.settle_time;
    motion = r.end_time - settings.hold_time;
  }
  state.counters["real_time_factor"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["motion_s"] = motion;
}

void walk_forward(benchmark::State& state) { drive_scenario(state, "walk-forward"); }
void walk_long(benchmark::State& state) { drive_scenario(state, "walk-long"); }
BENCHMARK(walk_forward)->Name("Drive/bcr/walk-forward")->Unit(benchmark::kMillisecond);
BENCHMARK(walk_long)->Name("Drive/bcr/walk-long")->Unit(benchmark::kMillisecond);
void walk_long_trial(benchmark::State& state) { perturbed_online_trial(state, "walk-long"); }
BENCHMARK(walk_long_trial)->Name("Trial/bcr/walk-long/online")->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace pedilab
