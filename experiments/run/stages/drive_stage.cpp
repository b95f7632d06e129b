// The drive stage: playback of the lipm stage's plan on this thread's simulated robot.
#include "experiments/run/stages/drive_stage.hpp"

#include "core/driver/drive_metrics.hpp"
#include "core/metrics/margin_profile.hpp"
#include "core/driver/simulated_drive.hpp"
#include "experiments/whole_body/whole_body_output.hpp"

namespace pedilab {

namespace {

struct DriveWorkspace final : StageWorkspace {
  explicit DriveWorkspace(std::shared_ptr<const RobotModel> model) : sim(std::move(model)) {}
  SimulatedDrive sim;
};

}  // namespace

DriveStage::DriveStage(const StageSettings& settings)
    : model_(settings.robot ? settings.robot : RobotModel::load(default_robot_settings_path())) {
  columns_ = {"drive.status",
              "drive.fell",
              "drive.fall_time",
              "drive.fall_cause",
              "drive.end_time",
              "drive.zmp_error_max",
              "drive.zmp_error_rms",
              "drive.zmp_margin_min",
              "drive.zmp_margin_p5",
              "drive.zmp_violation_time",
              "drive.zmp_violation_integral",
              "drive.com_error_max",
              "drive.com_error_rms",
              "drive.foot_slip_max",
              "drive.torque_ratio_max",
              "drive.wall_us",
              "drive.simulation_us",
              "drive.ik_us"};
}

std::unique_ptr<StageWorkspace> DriveStage::make_workspace() const { return std::make_unique<DriveWorkspace>(model_); }

void DriveStage::run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const {
  SimulatedDrive& sim = static_cast<DriveWorkspace&>(workspace).sim;
  const DriveResult* result = nullptr;
  try {
    result = &sim.drive.playback(point.run.plans, DriveSettings{});
  } catch (const SimulationDiverged& e) {
    cells[0] = std::string("error: ") + e.what();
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
  put(m.zmp_margin_min);
  put(m.zmp_margin_p5);
  put(m.zmp_violation_time);
  put(kMillimetreSecondsPerMetreSecond * m.zmp_violation_integral);
  put(m.com_error_max);
  put(m.com_error_rms);
  put(m.foot_slip_max);
  put(m.torque_ratio_max);
  put(r.timing.total * 1e6);
  put(r.timing.simulation * 1e6);
  put(r.timing.ik * 1e6);
}

}  // namespace pedilab
