#pragma once
// The whole-body stage: IK of the planned motion on the robot model and the inverse-dynamics check
// (core/whole_body), sampled stretch by stretch every kWholeBodySamplePeriod (both limits at each
// seam and lift-off): ZMP error against the plan, margin to the support region and its violation
// (time and integral, in mm s), the ZMP's jump at seams, fz, peak torques against each joint's
// limit, IK failures. Its rows in whole_body_stage.cpp declare every column; docs/metrics.md
// "Metrics" says how each is computed.

#include <memory>

#include "experiments/run/column_table.hpp"
#include "experiments/run/stage.hpp"

namespace pedilab {

class WholeBodyStage final : public Stage {
 public:
  explicit WholeBodyStage(const StageSettings& settings);
  ~WholeBodyStage() override;
  // The thread's IK and inverse-dynamics data and result storage, reused from point to point.
  void run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const override;

  struct Measurement;  // what one point's check measured: the rows' source

 protected:
  std::unique_ptr<StageWorkspace> new_workspace() const override;

 private:
  StageSettings settings_;
  std::unique_ptr<const ColumnTable<Measurement>> table_;
};

}  // namespace pedilab
