#include "experiments/run/default_stages.hpp"

#include "experiments/run/stages/drive_stage.hpp"
#include "experiments/run/stages/lipm_stage.hpp"
#include "experiments/run/stages/tick_stage.hpp"
#include "experiments/run/stages/whole_body_stage.hpp"

namespace pedilab {

namespace {

StageRegistry build() {
  StageRegistry r("stage");
  r.add("lipm", "the plan and its checks on the mass-concentrated model",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> { return std::make_unique<LipmStage>(s); });
  r.add("whole-body", "IK of the plan on the robot and the inverse-dynamics ZMP and torque check",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> { return std::make_unique<WholeBodyStage>(s); });
  r.add("drive", "the plan played back on the simulated robot (MuJoCo): fall, measured ZMP and COM errors",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> {
          return std::make_unique<DriveStage>(s, DriveMode::Playback);
        });
  r.add("drive-online", "each interval replanned on the simulated robot from the measured state (drive_online.*)",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> {
          return std::make_unique<DriveStage>(s, DriveMode::Online);
        });
  r.add("tick", "the online control loop's latency per 1 ms tick, planning at the boundary and ahead (tick.*)",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> { return std::make_unique<TickStage>(s); });
  return r;
}

}  // namespace

const StageRegistry& default_stages() {
  static const StageRegistry registry = build();
  return registry;
}

}  // namespace pedilab
