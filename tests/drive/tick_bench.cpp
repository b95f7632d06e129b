// Tick/<planner>/<stabiliser>/walk-long: the online control loop as the robot's computer runs it,
// for every registered planner with every registered stabiliser (made for the robot as a drive
// makes it, its default options): each 1 ms tick the estimate, at an interval boundary the plan
// of the next interval from the measured state, the stabiliser's correction, the warm-started IK
// step and the joint references, timed per tick (steady_clock) with the simulator's step left out
// (DriveResult::tick_seconds). The shipped 10.2 s walk is repeated until at least
// PEDILAB_BENCH_TICKS ticks (default 10^5; .ci/run sets 1: one walk). Counters: the tick time's
// p50, p99, p99.9 and max [us], the ticks over the 1 ms deadline (misses), the longest boundary
// tick, the number of ticks, and the drive's COM and ZMP tracking errors (RMS, mm) of the last walk.
// Tick/<planner>/<stabiliser>/walk-long/plan-ahead: the same with each next interval planned 50 ms
// ahead in a second thread from the predicted state (the plan's end); also the boundaries whose
// plan was not ready (late) and the largest prediction error at a boundary (mm, mm/s).
// Tick/<planner>/dcm-tracking/walk-long/replan-every-tick: with capture-point stepping, the rest of
// each interval replanned from the estimated state at every tick (DriveSettings::replan_every 0);
// also the replans made and refused. A walk that does not end standing is an error (the counters
// of a planner that cannot replan every tick stay absent).
// Tick/<planner>/dcm-tracking/turn-walk: the boundary loop through the shipped 90 degree turn, for
// every planner that turns (PlannerTraits::turns): the cost of turned soles and headings.
// Tick/bcr/dcm-tracking/walk-long/replan-blend: the boundary loop with bumpless replans
// (DriveSettings::replan_blend 0.2 s).
// Tick/bcr/dcm-tracking/walk-long/capture-point-in-swing: the boundary loop with capture-point's
// in_swing: the layer asked at every tick of every step and the swing retargeted in place.
// Tick/bcr/dcm-tracking/walk-long/step-timing-in-swing: the same with step-timing's in_swing (its
// QP every tick of every step; unpushed it moves no touchdown: Swing/retime times one).
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <string>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/driver/tick_statistics.hpp"
#include "core/robot/model_planner_settings.hpp"
#include "core/stepping/stepping_settings_for.hpp"
#include "experiments/drive/stabiliser_choice.hpp"
#include "experiments/registry/default_registries.hpp"
#include "tests/support/shipped_robot.hpp"
#include "tests/support/scenarios.hpp"

namespace pedilab {
namespace {

std::size_t ticks_wanted() {
  const char* text = std::getenv("PEDILAB_BENCH_TICKS");
  return text ? static_cast<std::size_t>(std::max(1L, std::atol(text))) : 100000;
}

enum class TickMode { Boundary, PlanAhead, ReplanEveryTick, Blended, SwingRetarget, SwingRetime };

void tick_walk(benchmark::State& state, const std::string& planner_name, const std::string& stabiliser_name,
               TickMode mode, const std::string& scenario) {
  const bool ahead = mode == TickMode::PlanAhead;
  const auto model = test::shipped_robot();
  const Scenario s = test::shipped_scenario(scenario);
  const auto planner = default_registries().planners.create(planner_name, test::robot_planner_settings());
  const auto workspace = planner->make_workspace();
  SimulatedDrive sim(model);
  const ConfiguredStabiliser stabiliser =
      configure_stabiliser(StabiliserChoice{.name = stabiliser_name}, sim.robot, default_registries());
  DriveSettings settings;
  settings.stabiliser = stabiliser.stabiliser.get();
  if (ahead) settings.plan_ahead = PlanAheadSettings{0.05};
  std::unique_ptr<const SteppingLayer> stepping;
  if (mode == TickMode::ReplanEveryTick) {
    stepping = default_registries().stepping.create("capture-point", stepping_settings_for(planner_settings_for(*model)));
    settings.stepping = stepping.get();
    settings.replan_every = 0.0;
  }
  if (mode == TickMode::Blended) settings.replan_blend = 0.2;
  if (mode == TickMode::SwingRetarget || mode == TickMode::SwingRetime) {
    // The layer asked every tick of every step, the swing retargeted.
    stepping = default_registries().stepping.create(mode == TickMode::SwingRetime ? "step-timing" : "capture-point",
                                                    stepping_settings_for(planner_settings_for(*model)),
                                                    OptionValues({{"in_swing", 1.0}}));
    settings.stepping = stepping.get();
  }
  const std::size_t wanted = ticks_wanted();
  std::vector<double> ticks;
  double boundary_max = 0.0;
  int late = 0, walks = 0, replans = 0, refused = 0;
  PredictionError prediction;
  for (auto _ : state) {
    ticks.clear();
    while (ticks.size() < wanted) {
      const DriveResult& r = sim.drive.online(*planner, *workspace, s.initial, s.steps, settings);
      if (!r.finished_standing()) {
        state.SkipWithError(("the walk ended: " + std::string(to_string(r.end)) + " " + r.failure).c_str());
        return;
      }
      ticks.insert(ticks.end(), r.tick_seconds.begin(), r.tick_seconds.end());
      boundary_max = std::max(boundary_max, boundary_tick_max(r));
      late += r.plan_ahead_late;
      replans += r.replans;
      refused += r.replans_refused;
      const PredictionError e = plan_ahead_prediction_error(r);
      prediction.position = std::max(prediction.position, e.position);
      prediction.velocity = std::max(prediction.velocity, e.velocity);
      ++walks;
    }
  }
  const DriveResult& last = sim.drive.result();
  const TickStatistics t = tick_statistics(ticks, last.control_period);
  const DriveMetrics m = measure_drive(*model, last, sim.robot.contact_threshold());
  state.counters["p50_us"] = 1e6 * t.p50;
  state.counters["p99_us"] = 1e6 * t.p99;
  state.counters["p999_us"] = 1e6 * t.p999;
  state.counters["max_us"] = 1e6 * t.max;
  state.counters["misses"] = static_cast<double>(t.over_deadline);
  state.counters["boundary_max_us"] = 1e6 * boundary_max;
  state.counters["ticks"] = static_cast<double>(t.count);
  state.counters["walks"] = walks;
  state.counters["com_rms_mm"] = 1e3 * m.com_error_rms;
  state.counters["zmp_rms_mm"] = 1e3 * m.zmp_error_rms;
  if (mode == TickMode::ReplanEveryTick) {
    state.counters["replans"] = replans;
    state.counters["refused"] = refused;
  }
  if (ahead) {
    state.counters["late"] = late;
    state.counters["prediction_mm"] = 1e3 * prediction.position;
    state.counters["prediction_mm_s"] = 1e3 * prediction.velocity;
  }
}

const bool registered = [] {
  for (const auto& name : default_registries().planners.names()) {
    for (const auto& stabiliser : default_registries().stabilisers.names()) {
      for (const TickMode mode : {TickMode::Boundary, TickMode::PlanAhead}) {
        const std::string label =
            "Tick/" + name + "/" + stabiliser + "/walk-long" + (mode == TickMode::PlanAhead ? "/plan-ahead" : "");
        benchmark::RegisterBenchmark(label.c_str(), tick_walk, name, stabiliser, mode, "walk-long")
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
      }
    }
    const std::string label = "Tick/" + name + "/dcm-tracking/walk-long/replan-every-tick";
    benchmark::RegisterBenchmark(label.c_str(), tick_walk, name, "dcm-tracking", TickMode::ReplanEveryTick, "walk-long")
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
    if (name == "bcr") {  // the blend is the driver's, the same for every planner
      benchmark::RegisterBenchmark("Tick/bcr/dcm-tracking/walk-long/replan-blend", tick_walk, name, "dcm-tracking",
                                   TickMode::Blended, "walk-long")
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark("Tick/bcr/dcm-tracking/walk-long/capture-point-in-swing", tick_walk, name,
                                   "dcm-tracking", TickMode::SwingRetarget, "walk-long")
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
      benchmark::RegisterBenchmark("Tick/bcr/dcm-tracking/walk-long/step-timing-in-swing", tick_walk, name,
                                   "dcm-tracking", TickMode::SwingRetime, "walk-long")
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    }
    if (default_registries().planners.at(name).traits.turns) {
      const std::string turn = "Tick/" + name + "/dcm-tracking/turn-walk";
      benchmark::RegisterBenchmark(turn.c_str(), tick_walk, name, "dcm-tracking", TickMode::Boundary, "turn-walk")
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    }
  }
  return true;
}();

}  // namespace
}  // namespace pedilab
