#pragma once
// The lipm stage: plans the point's scenario with its planner and measures the plan on the
// mass-concentrated model (core/metrics/plan_metrics.hpp): goal, capture-point and ZMP-end gaps
// on the trajectories and of the relaxed boundary values, seam jumps, jerk, the planned ZMP's
// margin to the support region and its violation (exact on the closed forms; the integral in
// mm s), touchdown speed, solver status and plan time. Its rows in lipm_stage.cpp declare every
// column; docs/metrics.md "Metrics" says how each is computed.

#include <memory>

#include "experiments/run/column_table.hpp"
#include "experiments/run/stage.hpp"

namespace pedilab {

class LipmStage final : public Stage {
 public:
  explicit LipmStage(const StageSettings& settings);
  ~LipmStage() override;
  void run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const override;

  struct Measurement;  // what one point's plan measured: the rows' source

 private:
  StageSettings settings_;
  std::unique_ptr<const ColumnTable<Measurement>> table_;
};

}  // namespace pedilab
