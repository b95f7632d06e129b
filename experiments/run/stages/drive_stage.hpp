#pragma once
// The drive stages: `drive`, the point's plan (the lipm stage's, reused) played back on the
// simulated robot (MuJoCo, joint servos tracking the whole-body IK), and `drive-online`, each
// interval replanned at its boundary from the measured state by the point's planner; with the
// experiment's robot (StageSettings; the default robot.yaml if none is given), the point's
// stabiliser (PointState::stabiliser) and otherwise the default drive settings. Columns (prefix
// drive. and drive_online.): how the run ended, the measured-vs-planned ZMP and COM errors, the
// measured ZMP's margin to the planned support region, balance against the soles loaded, foot
// slip, torques, landings, heading and wall times (_us); its rows in drive_stage.cpp declare every
// column. With the experiment's ensemble (StageSettings::ensemble) a point's drive is that many
// trials, trial i disturbed by the ensemble's draw i, and the columns their statistics
// (ensemble_columns.hpp). Deterministic apart from the _us columns; the robot model is shared,
// each thread's workspace holds its own simulation.

#include <memory>
#include <optional>

#include "core/robot/robot_model.hpp"
#include "experiments/drive/drive_mode.hpp"
#include "experiments/run/column_table.hpp"
#include "experiments/run/stage.hpp"
#include "experiments/run/trials/ensemble_spec.hpp"

namespace pedilab {

class EnsembleColumns;
struct SimulatedDrive;
struct TrialDraw;

class DriveStage final : public Stage {
 public:
  // Without settings.robot, loads the default robot; throws ConfigError if it cannot.
  DriveStage(const StageSettings& settings, DriveMode mode);
  ~DriveStage() override;
  void run(PointState& point, StageWorkspace& workspace, std::span<Cell> cells) const override;

  struct Measurement;  // what one drive measured: the rows' source

 protected:
  std::unique_ptr<StageWorkspace> new_workspace() const override;

 private:
  std::shared_ptr<const RobotModel> model_;
  DriveMode mode_;
  std::unique_ptr<const ColumnTable<Measurement>> table_;
  std::optional<EnsembleSpec> ensemble_;
  std::unique_ptr<const EnsembleColumns> ensemble_columns_;  // with an ensemble

  // One drive into `cells` (the table's); `draw` null: undisturbed. True if it ended standing.
  bool drive_once(PointState& point, SimulatedDrive& sim, const TrialDraw* draw, std::span<Cell> cells) const;
};

}  // namespace pedilab
