#pragma once
// The `tick` stage: the control loop's latency, tick by tick, against the 1 ms control period.
// The point's motion driven online on this thread's simulated robot by the point's planner, with
// the point's stabiliser (its cost is inside every tick: the stabiliser runs in the controller), once
// planning each interval at its boundary from the measured state and once planning it ahead
// (PlanAheadSettings' default lead) from the predicted state; every control tick timed without
// the simulator's step (DriveResult::tick_seconds). Columns (prefix tick.): status (the
// boundary-planning drive's end), ticks; the tick time's p50, p99, p99.9 and max and the longest
// boundary tick (_us); deadline_misses (ticks over the control period); the same quantiles,
// misses and the late plans (ahead_late) planning ahead; what planning ahead costs: the largest
// prediction error at a boundary (ahead_prediction_error) and the COM and ZMP tracking errors
// (RMS) of both modes. Every tick.* column measures this machine's timing or follows from it (a
// late plan), so none is expected to repeat between runs (is_timing_column).

#include <memory>

#include "core/robot/robot_model.hpp"
#include "experiments/run/column_table.hpp"
#include "experiments/run/stage.hpp"

namespace pedilab {

class TickStage final : public Stage {
 public:
  // Without settings.robot, loads the default robot; throws ConfigError if it cannot.
  explicit TickStage(const StageSettings& settings);
  ~TickStage() override;
  void run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const override;

  struct Measurement;  // what the two drives measured: the rows' source

 protected:
  std::unique_ptr<StageWorkspace> new_workspace() const override;

 private:
  std::shared_ptr<const RobotModel> model_;
  std::unique_ptr<const ColumnTable<Measurement>> table_;
};

}  // namespace pedilab
