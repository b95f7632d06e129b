#pragma once
// The lipm stage: plans the point's scenario with its planner and measures the plan on the
// mass-concentrated model (core/metrics/plan_metrics.hpp): goal, capture-point and ZMP-end gaps
// on the trajectories and of the relaxed boundary values, seam jumps, jerk, the planned ZMP's
// margin to the support region and its violation (exact on the closed forms; the integral in
// mm s), touchdown speed, solver status and plan time. README "Metrics" defines every column.

#include "experiments/run/stage.hpp"

namespace pedilab {

class LipmStage final : public Stage {
 public:
  explicit LipmStage(const StageSettings& settings);
  const std::vector<std::string>& columns() const override { return columns_; }
  void run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const override;

 private:
  StageSettings settings_;
  std::vector<std::string> columns_;
};

}  // namespace pedilab
