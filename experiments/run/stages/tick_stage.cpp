// The tick stage: the point's motion driven online twice (planning at the boundary, planning
// ahead), with the point's stabiliser, with the drive's own per-tick timing.
#include "experiments/run/stages/tick_stage.hpp"

#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/driver/tick_statistics.hpp"
#include "experiments/robot/default_robot.hpp"

namespace pedilab {

namespace {

struct TickWorkspace final : StageWorkspace {
  explicit TickWorkspace(std::shared_ptr<const RobotModel> model) : sim(std::move(model)) {}
  SimulatedDrive sim;
};

}  // namespace

TickStage::TickStage(const StageSettings& settings)
    : model_(settings.robot ? settings.robot : RobotModel::load(default_robot_settings_path())) {
  for (const char* c : {"status", "ticks", "p50_us", "p99_us", "p999_us", "max_us", "boundary_max_us",
                        "deadline_misses", "com_error_rms", "zmp_error_rms", "ahead_p50_us", "ahead_p99_us",
                        "ahead_p999_us", "ahead_max_us", "ahead_deadline_misses", "ahead_late",
                        "ahead_prediction_error", "ahead_com_error_rms", "ahead_zmp_error_rms"}) {
    columns_.push_back(std::string("tick.") + c);
  }
}

std::unique_ptr<StageWorkspace> TickStage::new_workspace() const { return std::make_unique<TickWorkspace>(model_); }

void TickStage::run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const {
  SimulatedDrive& sim = own<TickWorkspace>(workspace).sim;
  std::size_t i = 0;
  auto put = [&](Cell c) { cells[i++] = std::move(c); };
  for (const bool ahead : {false, true}) {
    DriveSettings settings;
    settings.stabiliser = point.stabiliser;
    settings.stepping = point.stepping;
    if (ahead) {
      settings.plan_ahead = PlanAheadSettings{};  // plans made ahead cannot replan within intervals
    } else {
      settings.replan_every = point.replan_every;
    }
    const DriveResult* result = nullptr;
    try {
      result = &sim.drive.online(*point.planner, *point.planner_workspace, point.scenario.initial,
                                 point.scenario.steps, settings);
    } catch (const SimulationDiverged& e) {
      if (!ahead) cells[0] = std::string("error: ") + e.what();
      return;
    }
    const DriveResult& r = *result;
    const TickStatistics t = tick_statistics(r.tick_seconds, r.control_period);
    const DriveMetrics m = measure_drive(*model_, r, sim.robot.contact_threshold());
    if (!ahead) {
      put(std::string(to_string(r.end)));
      put(static_cast<double>(t.count));
    }
    put(1e6 * t.p50);
    put(1e6 * t.p99);
    put(1e6 * t.p999);
    put(1e6 * t.max);
    if (!ahead) put(1e6 * boundary_tick_max(r));
    put(static_cast<double>(t.over_deadline));
    if (ahead) {
      put(static_cast<double>(r.plan_ahead_late));
      put(plan_ahead_prediction_error(r).position);
    }
    put(m.com_error_rms);
    put(m.zmp_error_rms);
  }
}

}  // namespace pedilab
