// A build without MuJoCo (PEDILAB_WITH_MUJOCO=OFF): no robot layer. Its stages are known by name
// and unavailable; `pedilab drive` and the robot options of `pedilab plan` are refused; the
// experiment loader skips what needs the layer, so the runner never reaches the parts defined
// last here.
#include <stdexcept>

#include <fmt/format.h>

#include "core/config/planner_settings.hpp"
#include "core/config/yaml_reader.hpp"
#include "experiments/cli/drive_command.hpp"
#include "experiments/cli/plan_whole_body.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/registry/stabiliser_options.hpp"
#include "experiments/robot/robot_layer.hpp"
#include "experiments/run/robustness/robustness_run.hpp"

namespace pedilab {

namespace {

constexpr const char* kReason = "built with PEDILAB_WITH_MUJOCO=OFF (needs MuJoCo, Debian package libmujoco-dev)";

std::string not_built() { return fmt::format("not in this build: {}", kReason); }

[[noreturn]] void unreachable(const char* what) {
  throw std::logic_error(fmt::format("{} needs the robot layer: {}", what, kReason));
}

}  // namespace

const char* robot_layer_unbuilt_reason() { return kReason; }

void require_robot_layer(const std::string& what) { throw ConfigError(what + ": " + not_built()); }

const char* mujoco_version() { return nullptr; }

LoadedRobot load_robot(const std::filesystem::path& robot_yaml, const std::vector<std::filesystem::path>&) {
  LoadedRobot robot;
  robot.settings = load_robot_settings(robot_yaml);
  check_robot_stabiliser(robot.settings, default_registries());
  robot.planner = planner_settings_for(robot.settings);
  return robot;
}

void add_robot_stages(StageRegistry& stages) {
  for (const char* name : {"whole-body", "drive", "drive-online", "tick"}) stages.add_unavailable(name, kReason);
}

int run_drive_command(const DriveOptions&, std::ostream&, std::ostream&) { throw ConfigError(not_built()); }

// load_experiment skipped what reaches these, and `pedilab plan` refused --whole-body.
WholeBodyPlanStep prepare_whole_body_plan(const ScenarioPlan&, const PlanOptions&, const std::string&, std::ostream&,
                                          std::ostream&) {
  unreachable("plan --whole-body");
}
RobustnessTables run_robustness(const ExperimentSpec&, const EvaluationContext&, std::shared_ptr<const RobotModel>,
                                const std::filesystem::path&, int, const MpiSession&, const std::string&) {
  unreachable("robustness");
}
std::unique_ptr<const Stabiliser> build_stabiliser(const ResolvedStabiliser&, const std::shared_ptr<const RobotModel>&) {
  unreachable("a stabiliser");
}
FigureSection make_strips(const std::vector<StripCase>&, const FigureContext&) { unreachable("report.strips"); }
void check_strips_renderable() { unreachable("report.strips"); }

}  // namespace pedilab
