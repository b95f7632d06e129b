// The drive stages: the lipm stage's plan played back, or replanned online, on this thread's
// simulated robot.
#include "experiments/run/stages/drive_stage.hpp"

#include <cmath>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/model_perturbation.hpp"
#include "core/metrics/margin_profile.hpp"
#include "core/driver/simulated_drive.hpp"
#include "experiments/robot/default_robot.hpp"
#include "experiments/run/stages/ensemble_columns.hpp"
#include "experiments/run/stages/margin_columns.hpp"
#include "experiments/run/trials/trial_conditions.hpp"

namespace pedilab {

struct DriveStage::Measurement {
  const DriveResult* result = nullptr;
  DriveMetrics metrics;
};

namespace {

using Measurement = DriveStage::Measurement;

struct DriveWorkspace final : StageWorkspace {
  explicit DriveWorkspace(std::shared_ptr<const RobotModel> model) : sim(std::move(model)) {}
  SimulatedDrive sim;
};

const char* column_prefix(DriveMode mode) { return mode == DriveMode::Playback ? "drive." : "drive_online."; }

ColumnTable<Measurement> drive_columns(const std::string& prefix) {
  using M = Measurement;
  ColumnTable<M> t(prefix);
  t.add_word("status", "how the run ended (or error: ... if the simulation diverged)",
             [](const M& m) -> Cell { return std::string(to_string(m.result->end)); });
  t.add_outcome("fell", "count", "1 if the robot fell", [](const M& m) -> Cell { return m.result->fell() ? 1.0 : 0.0; });
  t.add_outcome("fall_time", "s", "when it fell (empty: it did not)",
                [](const M& m) -> Cell { return m.result->fall ? Cell(m.result->fall->time) : Cell(); });
  t.add_word("fall_cause", "what counted as the fall", [](const M& m) -> Cell {
    return m.result->fall ? Cell(std::string(to_string(m.result->fall->cause))) : Cell();
  });
  t.add("end_time", "s", "when the run ended", [](const M& m) -> Cell { return m.result->end_time; });
  t.add("zmp_error_max", "m", "largest distance of the measured ZMP (centre of pressure) from the planned one",
        [](const M& m) -> Cell { return m.metrics.zmp_error_max; });
  t.add("zmp_error_rms", "m", "RMS of that distance", [](const M& m) -> Cell { return m.metrics.zmp_error_rms; });
  add_margin_columns(t, "the measured ZMP", [](const M& m) -> const MarginFigures& { return m.metrics.zmp_margin; });
  t.add("com_error_max", "m", "largest distance of the measured COM from the planned one (3-D)",
        [](const M& m) -> Cell { return m.metrics.com_error_max; });
  t.add("com_error_rms", "m", "RMS of that distance", [](const M& m) -> Cell { return m.metrics.com_error_rms; });
  t.add("foot_slip_max", "m", "a loaded sole's largest horizontal drift",
        [](const M& m) -> Cell { return m.metrics.foot_slip_max; });
  t.add("torque_ratio_max", "1", "largest applied |tau| / the joint's own limit",
        [](const M& m) -> Cell { return m.metrics.torque_ratio_max; });
  t.add("landing_time_error_max", "s", "the touchdown timing error largest in magnitude, signed (negative: early); "
        "empty if no foot landed", [](const M& m) -> Cell {
          return m.metrics.landings.landed > 0 ? Cell(m.metrics.landings.timing_error_max) : Cell();
        });
  t.add("impact_total_force_max", "m g", "the floor's largest vertical force within 50 ms after a touchdown, in "
        "multiples of the weight", [](const M& m) -> Cell {
          return m.metrics.landings.landed > 0 ? Cell(m.metrics.landings.peak_total_force_max) : Cell();
        });
  t.add("capture_margin_min", "m", "least signed distance of the measured DCM to the hull of the soles loaded",
        [](const M& m) -> Cell { return m.metrics.balance.capture_margin_min; });
  t.add("capture_margin_p5", "m", "5th percentile of that capture margin",
        [](const M& m) -> Cell { return m.metrics.balance.capture_margin_p5; });
  t.add("cop_edge_time", "s", "time the measured CoP spends within 2 mm of the edge of the soles touching",
        [](const M& m) -> Cell { return m.metrics.balance.cop_edge_time; });
  const auto number_or_empty = [](double v) { return std::isnan(v) ? Cell() : Cell(v); };
  t.add("touchdown_error_max", "m", "the task error: largest horizontal distance of a landed foot (50 ms after its "
        "touchdown) from the commanded foot placement; empty if no foot landed",
        [=](const M& m) -> Cell { return number_or_empty(m.metrics.task.touchdown_error_max); });
  t.add("touchdown_error_mean", "m", "mean of that distance over the landed steps",
        [=](const M& m) -> Cell { return number_or_empty(m.metrics.task.touchdown_error_mean); });
  t.add("rest_error", "m", "the measured DCM at the end of the hold from the midpoint of the commanded final "
        "footholds; empty unless the whole motion was driven",
        [=](const M& m) -> Cell { return number_or_empty(m.metrics.task.rest_error); });
  t.add("time_to_rest", "s", "from the motion's end until the COM's horizontal speed stays below 0.02 m/s; empty "
        "if not at rest by the end of the hold",
        [=](const M& m) -> Cell { return number_or_empty(m.metrics.task.time_to_rest); });
  t.add("heading_error_max", "deg", "largest difference between the trunk's measured heading and the plan's",
        [](const M& m) -> Cell { return kDegreesPerRadian * m.metrics.heading_error_max; });
  t.add("wall_us", "us", "wall time of the drive", [](const M& m) -> Cell { return m.result->timing.total * 1e6; });
  t.add("simulation_us", "us", "of it, the simulator's steps",
        [](const M& m) -> Cell { return m.result->timing.simulation * 1e6; });
  t.add("ik_us", "us", "of it, the IK", [](const M& m) -> Cell { return m.result->timing.ik * 1e6; });
  t.add_outcome("unfinished", "count", "1 unless the whole motion was driven and the robot stands (a fall or a stop)",
                [](const M& m) -> Cell { return m.result->finished_standing() ? 0.0 : 1.0; });
  return t;
}

}  // namespace

DriveStage::DriveStage(const StageSettings& settings, DriveMode mode)
    : model_(settings.robot ? settings.robot : RobotModel::load(default_robot_settings_path())),
      mode_(mode),
      table_(std::make_unique<const ColumnTable<Measurement>>(drive_columns(column_prefix(mode)))),
      ensemble_(settings.ensemble) {
  if (ensemble_) {
    ensemble_columns_ = std::make_unique<const EnsembleColumns>(column_prefix(mode), table_->specs(), table_->kinds());
    declare_columns(ensemble_columns_->specs());
  } else {
    declare_columns(table_->specs());
  }
}

DriveStage::~DriveStage() = default;

std::unique_ptr<StageWorkspace> DriveStage::new_workspace() const { return std::make_unique<DriveWorkspace>(model_); }

void DriveStage::run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const {
  SimulatedDrive& sim = own<DriveWorkspace>(workspace).sim;
  if (!ensemble_) {
    drive_once(point, sim, nullptr, cells);
    return;
  }
  // Trial i meets draw i whatever the point: the planners' trials are paired.
  const int links = perturbed_link_count(*model_);
  std::vector<std::vector<Cell>> trials(static_cast<std::size_t>(ensemble_->trials),
                                        std::vector<Cell>(table_->specs().size()));
  std::vector<bool> standing(trials.size());
  for (int i = 0; i < ensemble_->trials; ++i) {
    const TrialDraw draw = draw_trial(*ensemble_, i, links);
    standing[static_cast<std::size_t>(i)] = drive_once(point, sim, &draw, trials[static_cast<std::size_t>(i)]);
  }
  ensemble_columns_->fill(trials, standing, cells);
}

bool DriveStage::drive_once(PointState& point, SimulatedDrive& sim, const TrialDraw* draw, std::span<Cell> cells) const {
  DriveSettings settings;
  settings.stabiliser = point.stabiliser;
  settings.stepping = point.stepping;  // online only: the drive never moves a playback plan's footsteps
  if (draw) {
    settings.pushes = {trial_push(*draw, point.scenario)};
    apply_trial_conditions(draw, ensemble_->estimator, point.scenario, sim, settings);
  }
  Measurement m;
  try {
    if (mode_ == DriveMode::Playback) {
      m.result = &sim.drive.playback(point.run.plans, settings);
    } else {  // each interval replanned from the measured state by the point's own planner
      settings.replan_every = point.replan_every;
      m.result = &sim.drive.online(*point.planner, *point.planner_workspace, point.scenario.initial,
                                   point.scenario.steps, settings);
    }
  } catch (const SimulationDiverged& e) {
    cells[table_->index("status")] = std::string("error: ") + e.what();
    cells[table_->index("unfinished")] = 1.0;
    return false;
  }
  m.metrics = measure_drive(*model_, *m.result, sim.robot.contact_threshold());
  table_->fill(m, cells);
  return m.result->finished_standing();
}

}  // namespace pedilab
