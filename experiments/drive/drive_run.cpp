#include "experiments/drive/drive_run.hpp"

#include <numbers>
#include <stdexcept>

#include <fmt/format.h>

#include "core/config/yaml_reader.hpp"
#include "experiments/drive/drive_output.hpp"
#include "experiments/output/options_json.hpp"
#include "experiments/registry/default_registries.hpp"
#include "experiments/run/replan_every.hpp"
#include "experiments/run/version.hpp"

namespace pedilab {

namespace {

const DriveResult& drive_in(DriveMode mode, SimulatedDrive& sim, ScenarioPlan& planned, const DriveSettings& settings) {
  if (mode == DriveMode::Playback) return sim.drive.playback(planned.run.plans, settings);
  return sim.drive.online(*planned.configured.planner, *planned.workspace, planned.scenario.initial,
                          planned.scenario.steps, settings);
}

// metrics.json: the drive's metrics, what was driven (scenario, planner, mode, layers and their
// options, estimator, replanning, pushes) and the settings it was driven with.
nlohmann::json drive_document(const ScenarioPlan& planned, const std::string& name, DriveMode mode,
                              const DrivenScenario& out, const DriveSettings& settings) {
  const DriveResult& r = *out.result;
  const ConfiguredPlanner& configured = planned.configured;
  nlohmann::json json = drive_metrics_json(*planned.robot, r, out.metrics);
  json["scenario"] = planned.scenario.name;
  json["planner"] = name;
  json["planner_options"] = options_json(configured.entry->options, configured.options);
  json["mode"] = to_string(mode);
  json["stabiliser"] = out.stabiliser.entry->name;
  json["stabiliser_options"] = options_json(out.stabiliser.entry->options, out.stabiliser.options);
  json["stepping"] = out.stepping.entry->name;
  json["stepping_options"] = options_json(out.stepping.entry->options, out.stepping.options);
  json["stepping_applies"] = out.stepping_applies;
  json["stepping_active"] = r.stepping_active;
  json["pedilab_version"] = pedilab_version();
  json["pedilab_commit"] = pedilab_commit();
  json["schema_version"] = kMetricsSchemaVersion;
  json["estimator"] = to_string(r.estimator);
  json["replan_every"] = replan_every_label(settings.replan_every);
  json["replan_blend"] = settings.replan_blend;
  if (r.estimator == ComEstimatorKind::Kinematic) json["estimator_velocity_cutoff_hz"] = settings.estimator.velocity_cutoff;
  nlohmann::json pushes = nlohmann::json::array();
  for (const Push& p : settings.pushes) {
    pushes.push_back({{"start", p.start}, {"duration", p.duration}, {"force", {p.force.x(), p.force.y()}}});
  }
  json["pushes"] = pushes;
  json["settle_time"] = settings.settle_time;
  json["hold_time"] = settings.hold_time;
  json["fall_criteria"] = {{"max_tilt_deg", settings.fall.max_tilt * 180.0 / std::numbers::pi},
                           {"min_com_height_share", settings.fall.min_com_height_share},
                           {"off_sole_contact", settings.fall.off_sole_contact}};
  json["driver"] = driver_settings_json(out.sim->robot);
  return json;
}

}  // namespace

DrivenScenario drive_scenario(ScenarioPlan& planned, const std::string& name, DriveMode mode,
                              const DriveSettings& given, const StabiliserChoice& stabiliser,
                              const SteppingChoice& stepping) {
  const PlanRun& run = planned.run;
  if (const auto unsolved = run.unsolved(); !unsolved.empty()) {
    // Both modes are driven (for the comparison), and a plan whose solver did not converge or
    // that diverged is never played back as if it were valid.
    const PlanDiagnostics& d = run.plans[static_cast<std::size_t>(unsolved.front())].diagnostics;
    throw std::runtime_error(fmt::format("{} did not solve steps[{}] ({}): nothing driven", name, unsolved.front(),
                                         describe_outcome(d)));
  }
  const RobotModel& model = *planned.robot;
  DrivenScenario out;
  out.sim = std::make_unique<SimulatedDrive>(planned.robot);
  out.stabiliser = configure_stabiliser(stabiliser, out.sim->robot, default_registries());
  out.stepping = resolve_stepping(stepping, default_registries());
  if (mode == DriveMode::Playback && out.stepping.entry->traits.feedback) {
    throw ConfigError(fmt::format("stepping {}: playback drives plans made beforehand, their footsteps cannot be moved; "
                                  "drive online",
                                  out.stepping.entry->name));
  }
  out.stepping_layer = make_stepping(out.stepping, planned.settings);
  out.stepping_applies = stepping_applies(planned.configured.entry->traits);
  DriveSettings settings = given;
  settings.stabiliser = out.stabiliser.stabiliser.get();
  settings.stepping = out.stepping_applies ? out.stepping_layer.get() : nullptr;
  nlohmann::json comparison;
  const DriveMode other = mode == DriveMode::Playback ? DriveMode::Online : DriveMode::Playback;
  for (DriveMode m : {other, mode}) {
    out.result = &drive_in(m, *out.sim, planned, settings);
    out.metrics = measure_drive(model, *out.result, out.sim->robot.contact_threshold());
    comparison[to_string(m)] = drive_summary_json(*out.result, out.metrics);
    comparison[to_string(m)]["stepping_active"] = out.result->stepping_active;
  }
  out.document = drive_document(planned, name, mode, out, settings);
  out.document["comparison"] = comparison;
  return out;
}

}  // namespace pedilab
