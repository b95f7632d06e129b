// The drive stages: the lipm stage's plan played back, or replanned online, on this thread's
// simulated robot.
#include "experiments/run/stages/drive_stage.hpp"

#include "core/driver/drive_metrics.hpp"
#include "core/metrics/margin_profile.hpp"
#include "core/driver/simulated_drive.hpp"
#include "experiments/robot/default_robot.hpp"
#include "experiments/run/stages/margin_columns.hpp"

namespace pedilab {

namespace {

struct DriveWorkspace final : StageWorkspace {
  explicit DriveWorkspace(std::shared_ptr<const RobotModel> model) : sim(std::move(model)) {}
  SimulatedDrive sim;
};

}  // namespace

DriveStage::DriveStage(const StageSettings& settings, DriveMode mode)
    : model_(settings.robot ? settings.robot : RobotModel::load(default_robot_settings_path())), mode_(mode) {
  const std::string prefix = mode == DriveMode::Playback ? "drive." : "drive_online.";
  for (const char* c : {"status", "fell", "fall_time", "fall_cause", "end_time", "zmp_error_max", "zmp_error_rms"}) {
    columns_.push_back(prefix + c);
  }
  append_margin_columns(columns_, prefix);
  for (const char* c : {"com_error_max", "com_error_rms", "foot_slip_max", "torque_ratio_max",
                        "landing_time_error_max", "impact_total_force_max", "capture_margin_min",
                        "capture_margin_p5", "cop_edge_time", "heading_error_max", "wall_us", "simulation_us", "ik_us",
                        "unfinished"}) {
    columns_.push_back(prefix + c);
  }
}

std::unique_ptr<StageWorkspace> DriveStage::new_workspace() const { return std::make_unique<DriveWorkspace>(model_); }

void DriveStage::run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const {
  SimulatedDrive& sim = own<DriveWorkspace>(workspace).sim;
  DriveSettings settings;
  settings.stabiliser = point.stabiliser;
  settings.stepping = point.stepping;  // online only: the drive never moves a playback plan's footsteps
  const DriveResult* result = nullptr;
  try {
    if (mode_ == DriveMode::Playback) {
      result = &sim.drive.playback(point.run.plans, settings);
    } else {  // each interval replanned from the measured state by the point's own planner
      settings.replan_every = point.replan_every;
      result = &sim.drive.online(*point.planner, *point.planner_workspace, point.scenario.initial, point.scenario.steps,
                                 settings);
    }
  } catch (const SimulationDiverged& e) {
    cells[0] = std::string("error: ") + e.what();
    cells[cells.size() - 1] = 1.0;
    return;
  }
  const DriveResult& r = *result;
  const DriveMetrics m = measure_drive(*model_, r, sim.robot.contact_threshold());
  std::size_t i = 0;
  auto put = [&](Cell c) { cells[i++] = std::move(c); };
  put(std::string(to_string(r.end)));
  put(r.fell() ? 1.0 : 0.0);
  put(r.fall ? Cell(r.fall->time) : Cell());
  put(r.fall ? Cell(std::string(to_string(r.fall->cause))) : Cell());
  put(r.end_time);
  put(m.zmp_error_max);
  put(m.zmp_error_rms);
  for (double v : margin_cells(m.zmp_margin)) put(v);
  put(m.com_error_max);
  put(m.com_error_rms);
  put(m.foot_slip_max);
  put(m.torque_ratio_max);
  put(m.landings.landed > 0 ? Cell(m.landings.timing_error_max) : Cell());
  put(m.landings.landed > 0 ? Cell(m.landings.peak_total_force_max) : Cell());
  put(m.balance.capture_margin_min);
  put(m.balance.capture_margin_p5);
  put(m.balance.cop_edge_time);
  put(kDegreesPerRadian * m.heading_error_max);
  put(r.timing.total * 1e6);
  put(r.timing.simulation * 1e6);
  put(r.timing.ik * 1e6);
  put(r.finished_standing() ? 0.0 : 1.0);
}

}  // namespace pedilab
