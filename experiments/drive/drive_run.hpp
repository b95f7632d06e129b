#pragma once
// What `pedilab drive` computes before it writes anything, shared with the Python module: the
// planned scenario driven on the simulated robot in both modes (the other mode first, for the
// comparison; then the chosen one), the chosen mode's metrics and metrics.json.

#include <memory>
#include <string>

#include <nlohmann/json.hpp>

#include "core/driver/drive_metrics.hpp"
#include "core/driver/simulated_drive.hpp"
#include "experiments/drive/drive_mode.hpp"
#include "experiments/drive/stabiliser_choice.hpp"
#include "experiments/plan/scenario_plan.hpp"
#include "experiments/registry/stepping_options.hpp"

namespace pedilab {

struct DrivenScenario {
  std::unique_ptr<SimulatedDrive> sim;
  ConfiguredStabiliser stabiliser;
  ResolvedStepping stepping;
  std::unique_ptr<const SteppingLayer> stepping_layer;
  bool stepping_applies = true;  // false for a planner that chooses its footsteps (stepping_applies())
  const DriveResult* result = nullptr;  // the chosen mode's, owned by sim
  DriveMetrics metrics;
  nlohmann::json document;  // metrics.json
};

// The stepping layer runs in the online drive only: a layer other than `none` with mode playback
// is refused (ConfigError; the plans were made beforehand), and the online mode's comparison drive
// in playback records it inactive. Throws std::runtime_error when the plan has an
// unsolved interval (nothing is driven: a plan whose solver did not converge is never played back
// as if it were valid), ConfigError for a bad stepping choice, SimulationDiverged.
DrivenScenario drive_scenario(ScenarioPlan& planned, const std::string& planner_name, DriveMode mode,
                              const DriveSettings& settings, const StabiliserChoice& stabiliser = {},
                              const SteppingChoice& stepping = {});

}  // namespace pedilab
