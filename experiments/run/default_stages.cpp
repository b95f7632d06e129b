#include "experiments/run/default_stages.hpp"

#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/stages/lipm_stage.hpp"

namespace pedilab {

namespace {

StageRegistry build() {
  StageRegistry r("stage");
  r.add("lipm", "the plan and its checks on the mass-concentrated model",
        [](const StageSettings& s) -> std::unique_ptr<const Stage> { return std::make_unique<LipmStage>(s); });
  add_robot_stages(r);  // whole-body, drive, drive-online, tick
  return r;
}

}  // namespace

const StageRegistry& default_stages() {
  static const StageRegistry registry = build();
  return registry;
}

}  // namespace pedilab
