// The tick stage: the point's motion driven online twice (planning at the boundary, planning
// ahead), with the point's stabiliser, with the drive's own per-tick timing.
#include "experiments/run/stages/tick_stage.hpp"

#include <optional>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "core/driver/tick_statistics.hpp"
#include "experiments/robot/default_robot.hpp"

namespace pedilab {

struct TickStage::Measurement {
  // One drive's timing and tracking (copied: the second drive reuses the first one's result).
  struct Mode {
    TickStatistics ticks;
    double com_error_rms = 0.0;
    double zmp_error_rms = 0.0;
  };
  std::string status;  // the boundary-planning drive's end
  Mode boundary;
  double boundary_tick_max = 0.0;
  std::optional<Mode> ahead;  // empty if planning ahead diverged
  int ahead_late = 0;
  double ahead_prediction_error = 0.0;
};

namespace {

using Measurement = TickStage::Measurement;

struct TickWorkspace final : StageWorkspace {
  explicit TickWorkspace(std::shared_ptr<const RobotModel> model) : sim(std::move(model)) {}
  SimulatedDrive sim;
};

using Mode = Measurement::Mode;
using Getter = ColumnTable<Measurement>::Getter;
using ModeValue = double (*)(const Mode&);

// A cell of the boundary-planning drive, or of the planning-ahead one (empty where it diverged).
Getter boundary(ModeValue value) {
  return [value](const Measurement& m) -> Cell { return value(m.boundary); };
}
Getter ahead(ModeValue value) {
  return [value](const Measurement& m) -> Cell { return m.ahead ? Cell(value(*m.ahead)) : Cell(); };
}

double p50_us(const Mode& d) { return 1e6 * d.ticks.p50; }
double p99_us(const Mode& d) { return 1e6 * d.ticks.p99; }
double p999_us(const Mode& d) { return 1e6 * d.ticks.p999; }
double max_us(const Mode& d) { return 1e6 * d.ticks.max; }
double misses(const Mode& d) { return static_cast<double>(d.ticks.over_deadline); }
double com_error_rms(const Mode& d) { return d.com_error_rms; }
double zmp_error_rms(const Mode& d) { return d.zmp_error_rms; }

ColumnTable<Measurement> tick_columns() {
  using M = Measurement;
  ColumnTable<M> t("tick.");
  const std::string at_boundary = ", planning each interval at its boundary";
  const std::string planned_ahead = ", planning each interval ahead from the predicted state";
  t.add("status", "", "how the boundary-planning drive ended (or error: ...)", [](const M& m) -> Cell { return m.status; });
  t.add("ticks", "count", "control ticks timed", [](const M& m) -> Cell {
    return static_cast<double>(m.boundary.ticks.count);
  });
  t.add("p50_us", "us", "median control tick time" + at_boundary, boundary(p50_us));
  t.add("p99_us", "us", "99th percentile of the tick time" + at_boundary, boundary(p99_us));
  t.add("p999_us", "us", "99.9th percentile of the tick time" + at_boundary, boundary(p999_us));
  t.add("max_us", "us", "longest tick" + at_boundary, boundary(max_us));
  t.add("boundary_max_us", "us", "longest tick at an interval boundary (the one that plans)",
        [](const M& m) -> Cell { return 1e6 * m.boundary_tick_max; });
  t.add("deadline_misses", "count", "ticks longer than the control period" + at_boundary, boundary(misses));
  t.add("com_error_rms", "m", "RMS of the measured COM's distance from the planned one" + at_boundary,
        boundary(com_error_rms));
  t.add("zmp_error_rms", "m", "RMS of the measured ZMP's distance from the planned one" + at_boundary,
        boundary(zmp_error_rms));
  t.add("ahead_p50_us", "us", "median control tick time" + planned_ahead, ahead(p50_us));
  t.add("ahead_p99_us", "us", "99th percentile of the tick time" + planned_ahead, ahead(p99_us));
  t.add("ahead_p999_us", "us", "99.9th percentile of the tick time" + planned_ahead, ahead(p999_us));
  t.add("ahead_max_us", "us", "longest tick" + planned_ahead, ahead(max_us));
  t.add("ahead_deadline_misses", "count", "ticks longer than the control period" + planned_ahead, ahead(misses));
  t.add("ahead_late", "count", "plans made ahead that were not ready at their boundary",
        [](const M& m) -> Cell { return m.ahead ? Cell(static_cast<double>(m.ahead_late)) : Cell(); });
  t.add("ahead_prediction_error", "m", "largest distance of the predicted COM from the measured one at a boundary",
        [](const M& m) -> Cell { return m.ahead ? Cell(m.ahead_prediction_error) : Cell(); });
  t.add("ahead_com_error_rms", "m", "RMS of the measured COM's distance from the planned one" + planned_ahead,
        ahead(com_error_rms));
  t.add("ahead_zmp_error_rms", "m", "RMS of the measured ZMP's distance from the planned one" + planned_ahead,
        ahead(zmp_error_rms));
  return t;
}

}  // namespace

TickStage::TickStage(const StageSettings& settings)
    : model_(settings.robot ? settings.robot : RobotModel::load(default_robot_settings_path())),
      table_(std::make_unique<const ColumnTable<Measurement>>(tick_columns())) {
  declare_columns(table_->specs());
}

TickStage::~TickStage() = default;

std::unique_ptr<StageWorkspace> TickStage::new_workspace() const { return std::make_unique<TickWorkspace>(model_); }

void TickStage::run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const {
  SimulatedDrive& sim = own<TickWorkspace>(workspace).sim;
  Measurement m;
  for (const bool plan_ahead : {false, true}) {
    DriveSettings settings;
    settings.stabiliser = point.stabiliser;
    settings.stepping = point.stepping;
    if (plan_ahead) {
      settings.plan_ahead = PlanAheadSettings{};  // plans made ahead cannot replan within intervals
    } else {
      settings.replan_every = point.replan_every;
    }
    const DriveResult* result = nullptr;
    try {
      result = &sim.drive.online(*point.planner, *point.planner_workspace, point.scenario.initial,
                                 point.scenario.steps, settings);
    } catch (const SimulationDiverged& e) {
      if (!plan_ahead) {
        cells[table_->index("status")] = std::string("error: ") + e.what();
        return;
      }
      break;  // the boundary drive's columns stand, the ahead ones stay empty
    }
    const DriveResult& r = *result;
    const DriveMetrics metrics = measure_drive(*model_, r, sim.robot.contact_threshold());
    const Measurement::Mode mode{tick_statistics(r.tick_seconds, r.control_period), metrics.com_error_rms,
                                 metrics.zmp_error_rms};
    if (plan_ahead) {
      m.ahead = mode;
      m.ahead_late = r.plan_ahead_late;
      m.ahead_prediction_error = plan_ahead_prediction_error(r).position;
    } else {
      m.status = std::string(to_string(r.end));
      m.boundary = mode;
      m.boundary_tick_max = boundary_tick_max(r);
    }
  }
  table_->fill(m, cells);
}

}  // namespace pedilab
